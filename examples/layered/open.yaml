# The layered world's arena with nothing in it: where the goal-seeking layer learns its job.
world: layered-open
arena: [4.0, 3.0]
obstacles: []
starts:
  - [0.40, 1.50, 0.0]
  - [0.40, 0.50, 1.2]
  - [0.40, 2.50, -1.2]
  - [2.00, 2.50, 3.14]
  - [1.00, 0.40, -2.0]
goal: {at: [3.60, 1.50], tolerance: 0.15}
