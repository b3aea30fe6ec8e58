# The starting point of step 1 (the GA replaces it): stand still until evolved.
layer: seek
states: 2
inputs: [GL, GR]
table:
  0: {any: {next: 0, dir: forward, mag: 0}}
  1: {any: {next: 0, dir: forward, mag: 0}}
