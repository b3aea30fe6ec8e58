# The avoid layer before evolution: it never speaks, so seek keeps the motors.
layer: avoid
states: 1
inputs: [LS, RS]
valid: stored
table:
  0: {any: {next: 0, dir: forward, mag: 0, valid: false}}
