# Stop at the goal: a valid "no movement" command whenever the goal is reached.
layer: arrive
states: 1
inputs: [AT]              # 1 = within the goal tolerance
valid: stored
table:
  0:
    "0": {next: 0, dir: forward, mag: 0, valid: false}
    "1": {next: 0, dir: forward, mag: 0}
