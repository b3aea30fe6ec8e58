# Level 0 alone: goal seeking. Step 1 evolves it (see README.md).
# layer seek: evolved, see layers/seek_evolved.yaml
stack: navigate-seek
notes: 'Layer seek is evolved: layers/seek_evolved.yaml (seek: 2 states (N_b=1), inputs GL, GR (N_i=2),
  outputs dir[2] mag[4]; memory 8 words x 7 bits = 56 bits), run navigate-seek-seek-seed1.'
robot: nav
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
