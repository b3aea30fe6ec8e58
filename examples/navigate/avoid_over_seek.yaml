# avoid.yaml with layer avoid evolved by `subsume evolve` (run navigate-avoid-avoid-seed1).
# layer avoid: evolved, see layers/avoid_evolved.yaml
stack: navigate-avoid
notes: 'navigate-avoid with layer avoid evolved: Evolved by `subsume evolve` (seed 1, config navigate-avoid):
  vasconcelos GA, population 40, stages families x12. This table is the validation champion (generation
  8, validation score 56.2640, reached 75% of the validation scenarios). Training fitness 61.857957; reached
  the goal in 92% of its last training scenarios.'
robot: nav
sensors:
  F: 1
  L: 1
  R: 1
  GL: 1
  GR: 1
actuators:
  motors: motor
layers:
  seek:
    file: layers/seek_evolved.yaml
  avoid:
    file: layers/avoid_evolved.yaml
nodes:
  s_avoid:
    type: suppress
    hold: 0
wires:
- GL -> seek.GL
- GR -> seek.GR
- F -> avoid.F
- L -> avoid.L
- R -> avoid.R
- seek -> s_avoid.in
- avoid -> s_avoid.by
- s_avoid -> motors
