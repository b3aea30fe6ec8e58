# stack.yaml with layer follow evolved by `subsume evolve` (run navigate-follow-follow-seed1).
# layer follow: evolved, see layers/follow_evolved.yaml
stack: navigate
notes: 'navigate with layer follow evolved: Evolved by `subsume evolve` (seed 1, config navigate-follow):
  vasconcelos GA, population 40, stages families x12. This table is the validation champion (generation
  12, validation score 61.3554, reached 90% of the validation scenarios). Training fitness 63.381539;
  reached the goal in 100% of its last training scenarios.'
robot: nav
sensors:
  F: 1
  L: 1
  R: 1
  GL: 1
  GR: 1
  FC: 1
  LS: 1
  RS: 1
  P: 1
  LB: 1
  RB: 1
actuators:
  motors: motor
layers:
  seek:
    file: layers/seek_evolved.yaml
  avoid:
    file: layers/avoid_evolved.yaml
  follow:
    file: layers/follow_evolved.yaml
nodes:
  s_avoid:
    type: suppress
    hold: 0
  s_follow:
    type: suppress
    hold: 0
wires:
- GL -> seek.GL
- GR -> seek.GR
- F -> avoid.F
- L -> avoid.L
- R -> avoid.R
- F -> follow.F
- FC -> follow.FC
- RS -> follow.RS
- LS -> follow.LS
- P -> follow.P
- GL -> follow.GL
- GR -> follow.GR
- LB -> follow.LB
- RB -> follow.RB
- seek -> s_avoid.in
- avoid -> s_avoid.by
- s_avoid -> s_follow.in
- follow -> s_follow.by
- s_follow -> motors
