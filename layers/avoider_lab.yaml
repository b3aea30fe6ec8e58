# The lab's orientation of the 12-state avoider: every turn away from the obstacle.
layer: avoider
states: 12
inputs: [LS, RS]          # 1 = obstacle in front of that sensor; LS is the high address bit
notes: |
  The same machine as avoider_paper.yaml with the turns of the lab's public code
  (mnegretev/StochasticRobotBehaviorsHMM_IO): obstacle on the right -> back up, turn
  left; on the left -> back up, turn right; ahead -> back up, turn left twice, two steps
  forward, turn right twice. The paper's Table I mirrors these turns.
table:
  0:
    "00": {next: 0, dir: forward, mag: 15}
    "01": {next: 1, dir: forward, mag: 0}
    "10": {next: 3, dir: forward, mag: 0}
    "11": {next: 5, dir: forward, mag: 0}
  1: {any: {next: 2, dir: backward, mag: 15}}
  2: {any: {next: 0, dir: left, mag: 3}}
  3: {any: {next: 4, dir: backward, mag: 15}}
  4: {any: {next: 0, dir: right, mag: 3}}
  5: {any: {next: 6, dir: backward, mag: 15}}
  6: {any: {next: 7, dir: left, mag: 3}}
  7: {any: {next: 8, dir: left, mag: 3}}
  8: {any: {next: 9, dir: forward, mag: 15}}
  9: {any: {next: 10, dir: forward, mag: 15}}
  10: {any: {next: 11, dir: right, mag: 3}}
  11: {any: {next: 0, dir: right, mag: 3}}
