# The navigator: level 2 (follow) over level 1 (avoid) over level 0 (seek). Each level
# suppresses the one below on the motor wire whenever its stored valid bit says it speaks.
# Evolve level 0 first, then 1, then 2, each with the levels below frozen (see README.md).
stack: navigate
robot: nav
sensors: {F: 1, L: 1, R: 1, GL: 1, GR: 1, FC: 1, LS: 1, RS: 1, P: 1, LB: 1, RB: 1}
actuators: {motors: motor}
layers:
  seek: {file: layers/seek_evolved.yaml, frozen: true}
  avoid: {file: layers/avoid_evolved.yaml, frozen: true}
  follow: {file: layers/follow.yaml}
nodes:
  s_avoid: {type: suppress, hold: 0}
  s_follow: {type: suppress, hold: 0}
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
