# The paper world's arena and obstacle, with the trials of the GA experiment (section VI).
world: paper-evolve
notes: |
  Same 3.0 x 2.0 m arena and 1.0 x 0.5 m obstacle as world.yaml (x = 1.25 .. 1.75,
  y = 0.5 .. 1.5, its 1.0 m face toward the starts). The evolved layer senses only FL, FR,
  L and R: no goal bearing and no heading. So the trials are the paper's: the robot faces
  the obstacle (heading 0) from different positions in front of it, and the goal is
  where "go straight, get around the obstacle, continue" leads - the far end of the
  upper passage (between the obstacle's top face, y = 1.5, and the wall, y = 2.0).
  The first curriculum stage starts in that passage, with nothing in the way.
arena: [3.0, 2.0]
obstacles:
  - {name: box, rect: [1.25, 0.5, 1.75, 1.5]}
starts:
  - [0.40, 1.00, 0.0]      # head-on, dead centre
  - [0.40, 0.80, 0.0]
  - [0.40, 1.20, 0.0]
  - [0.40, 0.60, 0.0]      # toward the lower corner
  - [0.40, 1.40, 0.0]      # toward the upper corner
goal: {at: [2.60, 1.75], tolerance: 0.20}
