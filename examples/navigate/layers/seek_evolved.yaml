layer: seek
states: 2
inputs:
- GL
- GR
notes: 'Evolved by `subsume evolve` (seed 1, config navigate-seek): vasconcelos GA, population 40, stages
  open x8. This table is the validation champion (generation 5, validation score 38.9405, reached 100%
  of the validation scenarios). Training fitness 39.165637; reached the goal in 100% of its last training
  scenarios.'
table:
  0:
    '00': {next: 0, dir: forward, mag: 13}
    '01': {next: 0, dir: right, mag: 12}
    '10': {next: 1, dir: left, mag: 10}
    '11': {next: 0, dir: left, mag: 12}
  1:
    '00': {next: 0, dir: forward, mag: 6}
    '01': {next: 1, dir: right, mag: 4}
    '10': {next: 0, dir: left, mag: 12}
    '11': {next: 0, dir: forward, mag: 10}
