# stack.yaml with layer avoider evolved by `subsume evolve` (run paper-avoider-seed1).
# layer avoider: evolved, see ../../layers/avoider_evolved.yaml
stack: paper-avoider
notes: 'paper-avoider with layer avoider evolved: Evolved by `subsume evolve` (seed 1, config paper):
  vasconcelos GA, population 100, stages straight x5, obstacle x15. Best fitness 19.254238; reached the
  goal in 100% of its last stage''s scenarios.'
robot: paper
sensors:
  FL: 1
  FR: 1
  L: 1
  R: 1
actuators:
  motors: motor
layers:
  avoider:
    file: ../../layers/avoider_evolved.yaml
wires:
- FL -> avoider.FL
- FR -> avoider.FR
- L -> avoider.L
- R -> avoider.R
- avoider -> motors
