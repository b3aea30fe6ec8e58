# Goal seeking: turn toward the goal's side, step ahead when it is in front.
layer: seek
states: 1
inputs: [GL, GR]          # goal bearing: GL = goal to the left, GR = goal to the right
notes: |
  A one-state reflex layer. GL GR = 11 means the goal is behind the robot: turn left hard.
table:
  0:
    "00": {next: 0, dir: forward, mag: 15}
    "10": {next: 0, dir: left, mag: 3}
    "01": {next: 0, dir: right, mag: 3}
    "11": {next: 0, dir: left, mag: 15}
