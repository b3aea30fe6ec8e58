# Level 1 over level 0: avoid suppresses seek on the motor wire. Evolve avoid with seek frozen:
#   subsume evolve examples/layered/seek_avoid.yaml --layer avoid --config examples/layered/evolve_avoid.yaml --write
# layer avoid: evolved, see layers/avoid_evolved.yaml
stack: layered-seek-avoid
robot: paper
sensors:
  GL: 1
  GR: 1
  LS: 1
  RS: 1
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
- LS -> avoid.LS
- RS -> avoid.RS
- seek -> s_avoid.in
- avoid -> s_avoid.by
- s_avoid -> motors
