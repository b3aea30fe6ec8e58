layer: avoid
states: 1
inputs:
- F
- L
- R
valid: stored
notes: 'Evolved by `subsume evolve` (seed 1, config navigate-avoid): vasconcelos GA, population 40, stages
  families x12. This table is the validation champion (generation 8, validation score 56.2640, reached
  75% of the validation scenarios). Training fitness 61.857957; reached the goal in 92% of its last training
  scenarios.'
table:
  0:
    '000': {next: 0, dir: forward, mag: 2, valid: false}
    '001': {next: 0, dir: forward, mag: 10, valid: true}
    '010': {next: 0, dir: forward, mag: 10, valid: true}
    '011': {next: 0, dir: forward, mag: 8, valid: true}
    '100': {next: 0, dir: left, mag: 4, valid: true}
    '101': {next: 0, dir: left, mag: 8, valid: true}
    '110': {next: 0, dir: right, mag: 4, valid: true}
    '111': {next: 0, dir: right, mag: 10, valid: true}
