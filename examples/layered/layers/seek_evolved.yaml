layer: seek
states: 2
inputs:
- GL
- GR
notes: 'Evolved by `subsume evolve` (seed 1, config layered-seek): vasconcelos GA, population 40, stages
  open x10. Best fitness 19.157952; reached the goal in 100% of its last stage''s scenarios.'
table:
  0:
    '00': {next: 0, dir: forward, mag: 13}
    '01': {next: 1, dir: left, mag: 6}
    '10': {next: 1, dir: left, mag: 0}
    '11': {next: 1, dir: left, mag: 12}
  1:
    '00': {next: 0, dir: forward, mag: 14}
    '01': {next: 0, dir: right, mag: 15}
    '10': {next: 1, dir: left, mag: 4}
    '11': {next: 0, dir: right, mag: 2}
