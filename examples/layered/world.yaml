# Several obstacles between the starts and the goal: seeking alone gets stuck, avoid + seek gets through.
world: layered
notes: |
  A 4.0 x 3.0 m arena. A block stands across every straight line from the starts to the
  goal; behind it two boxes leave a 0.8 m gate in front of the goal. A robot that only
  turns toward the goal drives into the block's face and stays there (the local minimum
  of potential fields, paper Fig. 7). The seek layer senses the goal bearing, so the
  starts may have any heading.
arena: [4.0, 3.0]
obstacles:
  - {name: block, rect: [1.30, 1.00, 1.60, 2.00]}
  - {name: lower, rect: [2.40, 0.20, 2.70, 1.10]}
  - {name: upper, rect: [2.40, 1.90, 2.70, 2.80]}
starts:
  - [0.40, 1.50, 0.0]
  - [0.40, 1.20, 0.3]
  - [0.40, 1.80, -0.3]
  - [0.40, 1.10, 0.6]
  - [0.40, 1.90, -0.6]
  - [0.60, 1.50, 1.57]
goal: {at: [3.50, 1.50], tolerance: 0.15}
