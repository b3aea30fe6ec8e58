layer: avoid
states: 4
inputs:
- LS
- RS
valid: stored
notes: 'Evolved by `subsume evolve` (seed 1, config layered-avoid): vasconcelos GA, population 100, stages
  clutter x20. Best fitness 13.741185; reached the goal in 75% of its last stage''s scenarios.'
table:
  0:
    '00': {next: 3, dir: right, mag: 12, valid: false}
    '01': {next: 2, dir: left, mag: 14, valid: false}
    '10': {next: 2, dir: left, mag: 13, valid: true}
    '11': {next: 2, dir: right, mag: 9, valid: true}
  1:
    '00': {next: 0, dir: forward, mag: 10, valid: true}
    '01': {next: 3, dir: left, mag: 12, valid: true}
    '10': {next: 3, dir: left, mag: 10, valid: true}
    '11': {next: 2, dir: right, mag: 13, valid: true}
  2:
    '00': {next: 0, dir: forward, mag: 8, valid: true}
    '01': {next: 1, dir: forward, mag: 10, valid: false}
    '10': {next: 2, dir: right, mag: 11, valid: true}
    '11': {next: 1, dir: left, mag: 14, valid: true}
  3:
    '00': {next: 1, dir: forward, mag: 14, valid: true}
    '01': {next: 0, dir: left, mag: 9, valid: false}
    '10': {next: 2, dir: right, mag: 11, valid: true}
    '11': {next: 1, dir: forward, mag: 14, valid: true}
