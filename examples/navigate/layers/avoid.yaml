# The starting point of step 2 (evolve_avoid.yaml, init: stack): individual 0 of the GA's first
# population is this table, the hand-designed avoider of layers/avoid_hand.yaml; the other 39
# are random. The GA keeps it only while nothing it finds validates better.
layer: avoid
states: 1
inputs: [F, L, R]        # F is the high address bit
valid: stored
table:
  0:
    "000": {next: 0, dir: forward, mag: 2, valid: false}
    "001": {next: 0, dir: forward, mag: 10}
    "010": {next: 0, dir: forward, mag: 10}
    "011": {next: 0, dir: forward, mag: 6}
    "100": {next: 0, dir: left, mag: 4}
    "101": {next: 0, dir: left, mag: 4}
    "110": {next: 0, dir: right, mag: 4}
    "111": {next: 0, dir: left, mag: 8}
