# A hand-designed avoider for the nav robot, the baseline the evolved avoid layer is measured
# against (benchmarks/generalise.py): it speaks only when a region sees something.
layer: avoid_hand
states: 1
inputs: [F, L, R]        # F is the high address bit
valid: stored
notes: |
  Something ahead: turn away from the side that also sees something (left when both or
  neither do). Only a side sees something: drive on along it, so seek does not turn into it.
table:
  0:
    "000": {next: 0, dir: forward, mag: 0, valid: false}
    "001": {next: 0, dir: forward, mag: 10}
    "010": {next: 0, dir: forward, mag: 10}
    "011": {next: 0, dir: forward, mag: 6}
    "100": {next: 0, dir: left, mag: 4}
    "101": {next: 0, dir: left, mag: 4}
    "110": {next: 0, dir: right, mag: 4}
    "111": {next: 0, dir: left, mag: 8}
