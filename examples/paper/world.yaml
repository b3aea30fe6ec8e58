# The paper's world (section VI, Fig. 9): one 1.0 x 0.5 m obstacle between start and goal.
world: paper
notes: |
  A 3.0 x 2.0 m walled arena. The obstacle stands in the middle, its 1.0 m face toward
  the starts (x = 1.25 .. 1.75, y = 0.5 .. 1.5), leaving 0.5 m corridors above and below
  it: room for the 0.10 m robot to get around on either side. Starts are on the left,
  in different positions in front of the obstacle (the paper's curriculum); the goal is
  straight across on the right. Angles in radians.
arena: [3.0, 2.0]
obstacles:
  - {name: box, rect: [1.25, 0.5, 1.75, 1.5]}
starts:
  - [0.40, 1.00, 0.0]      # dead centre: head-on
  - [0.40, 0.80, 0.0]
  - [0.40, 1.20, 0.0]
  - [0.40, 0.60, 0.0]      # toward the lower corner
  - [0.40, 1.40, 0.0]      # toward the upper corner
  - [0.30, 1.00, 0.3]
  - [0.30, 1.00, -0.3]
goal: {at: [2.60, 1.00], tolerance: 0.15}
