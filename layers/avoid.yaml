# The lab's avoider as a layer that speaks only when it has to (stored valid bit).
layer: avoid
states: 12
inputs: [LS, RS]
valid: stored
notes: |
  The 12-state machine of avoider_lab.yaml with a stored valid bit: in state 0 with no
  obstacle it sends no message, so a layer below it (seek, wander) keeps the motors.
  Word = next state (4) + dir (2) + mag (4) + valid (1) = 11 bits.
table:
  0:
    "00": {next: 0, dir: forward, mag: 0, valid: false}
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
