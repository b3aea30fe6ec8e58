# The starting point of step 2 (the GA replaces it): never speaks, so seek drives alone.
layer: avoid
states: 1
inputs: [F, L, R]
valid: stored
table:
  0: {any: {next: 0, dir: forward, mag: 0, valid: false}}
