# Level 1 over level 0: avoid over the frozen seek. Step 2 evolves avoid here (see README.md).
stack: navigate-avoid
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
