# Level 0: goal seeking alone. Evolve it first:
#   subsume evolve examples/layered/seek.yaml --layer seek --config examples/layered/evolve_seek.yaml --write
# layer seek: evolved, see layers/seek_evolved.yaml
stack: layered-seek
robot: paper
sensors:
  GL: 1
  GR: 1
actuators:
  motors: motor
layers:
  seek:
    file: layers/seek_evolved.yaml
wires:
- GL -> seek.GL
- GR -> seek.GR
- seek -> motors
