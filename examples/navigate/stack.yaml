# The navigator: level 1 (avoid) over level 0 (seek). When avoid's stored valid bit says it
# speaks, it suppresses seek on the motor wire. Evolve level 0 first, then level 1 with
# level 0 frozen (see README.md).
stack: navigate
robot: nav
sensors: {F: 1, L: 1, R: 1, GL: 1, GR: 1}
actuators: {motors: motor}
layers:
  seek: {file: layers/seek_evolved.yaml, frozen: true}
  avoid: {file: layers/avoid.yaml}
nodes:
  s_avoid: {type: suppress, hold: 0}
wires:
- GL -> seek.GL
- GR -> seek.GR
- F -> avoid.F
- L -> avoid.L
- R -> avoid.R
- seek -> s_avoid.in
- avoid -> s_avoid.by
- s_avoid -> motors
