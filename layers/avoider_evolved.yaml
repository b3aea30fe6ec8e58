layer: avoider
states: 8
inputs:
- FL
- FR
- L
- R
notes: 'Evolved by `subsume evolve` (seed 1, config paper): vasconcelos GA, population 100, stages straight
  x5, obstacle x15. Best fitness 19.254238; reached the goal in 100% of its last stage''s scenarios.'
table:
  0:
    '0000': {next: 7, dir: forward, mag: 15}
    '0001': {next: 3, dir: right, mag: 15}
    '0010': {next: 7, dir: forward, mag: 15}
    '0011': {next: 1, dir: right, mag: 15}
    '0100': {next: 5, dir: left, mag: 15}
    '0101': {next: 7, dir: left, mag: 15}
    '0110': {next: 5, dir: right, mag: 15}
    '0111': {next: 7, dir: forward, mag: 15}
    '1000': {next: 2, dir: right, mag: 15}
    '1001': {next: 7, dir: forward, mag: 15}
    '1010': {next: 5, dir: forward, mag: 15}
    '1011': {next: 5, dir: forward, mag: 15}
    '1100': {next: 7, dir: forward, mag: 15}
    '1101': {next: 3, dir: left, mag: 15}
    '1110': {next: 5, dir: left, mag: 15}
    '1111': {next: 1, dir: right, mag: 15}
  1:
    '0000': {next: 5, dir: right, mag: 15}
    '0001': {next: 6, dir: forward, mag: 15}
    '0010': {next: 2, dir: right, mag: 15}
    '0011': {next: 6, dir: forward, mag: 15}
    '0100': {next: 7, dir: left, mag: 15}
    '0101': {next: 4, dir: left, mag: 15}
    '0110': {next: 5, dir: forward, mag: 15}
    '0111': {next: 3, dir: left, mag: 15}
    '1000': {next: 6, dir: left, mag: 15}
    '1001': {next: 0, dir: forward, mag: 15}
    '1010': {next: 5, dir: left, mag: 15}
    '1011': {next: 2, dir: left, mag: 15}
    '1100': {next: 3, dir: left, mag: 15}
    '1101': {next: 4, dir: left, mag: 15}
    '1110': {next: 2, dir: left, mag: 15}
    '1111': {next: 5, dir: left, mag: 15}
  2:
    '0000': {next: 2, dir: forward, mag: 15}
    '0001': {next: 7, dir: forward, mag: 15}
    '0010': {next: 5, dir: forward, mag: 15}
    '0011': {next: 5, dir: forward, mag: 15}
    '0100': {next: 0, dir: left, mag: 15}
    '0101': {next: 2, dir: left, mag: 15}
    '0110': {next: 6, dir: right, mag: 15}
    '0111': {next: 0, dir: forward, mag: 15}
    '1000': {next: 7, dir: forward, mag: 15}
    '1001': {next: 0, dir: left, mag: 15}
    '1010': {next: 3, dir: left, mag: 15}
    '1011': {next: 4, dir: forward, mag: 15}
    '1100': {next: 6, dir: right, mag: 15}
    '1101': {next: 1, dir: left, mag: 15}
    '1110': {next: 6, dir: forward, mag: 15}
    '1111': {next: 2, dir: forward, mag: 15}
  3:
    '0000': {next: 6, dir: forward, mag: 15}
    '0001': {next: 5, dir: right, mag: 15}
    '0010': {next: 3, dir: forward, mag: 15}
    '0011': {next: 0, dir: forward, mag: 15}
    '0100': {next: 1, dir: left, mag: 15}
    '0101': {next: 3, dir: left, mag: 15}
    '0110': {next: 1, dir: forward, mag: 15}
    '0111': {next: 1, dir: right, mag: 15}
    '1000': {next: 0, dir: left, mag: 15}
    '1001': {next: 0, dir: right, mag: 15}
    '1010': {next: 6, dir: left, mag: 15}
    '1011': {next: 0, dir: right, mag: 15}
    '1100': {next: 7, dir: right, mag: 15}
    '1101': {next: 2, dir: forward, mag: 15}
    '1110': {next: 2, dir: right, mag: 15}
    '1111': {next: 6, dir: left, mag: 15}
  4:
    '0000': {next: 2, dir: left, mag: 15}
    '0001': {next: 4, dir: left, mag: 15}
    '0010': {next: 3, dir: forward, mag: 15}
    '0011': {next: 3, dir: right, mag: 15}
    '0100': {next: 1, dir: left, mag: 15}
    '0101': {next: 5, dir: forward, mag: 15}
    '0110': {next: 7, dir: left, mag: 15}
    '0111': {next: 7, dir: right, mag: 15}
    '1000': {next: 7, dir: right, mag: 15}
    '1001': {next: 0, dir: left, mag: 15}
    '1010': {next: 2, dir: forward, mag: 15}
    '1011': {next: 6, dir: right, mag: 15}
    '1100': {next: 3, dir: forward, mag: 15}
    '1101': {next: 5, dir: forward, mag: 15}
    '1110': {next: 1, dir: forward, mag: 15}
    '1111': {next: 6, dir: right, mag: 15}
  5:
    '0000': {next: 0, dir: forward, mag: 15}
    '0001': {next: 3, dir: right, mag: 15}
    '0010': {next: 5, dir: left, mag: 15}
    '0011': {next: 3, dir: left, mag: 15}
    '0100': {next: 0, dir: left, mag: 15}
    '0101': {next: 7, dir: left, mag: 15}
    '0110': {next: 1, dir: right, mag: 15}
    '0111': {next: 4, dir: forward, mag: 15}
    '1000': {next: 1, dir: left, mag: 15}
    '1001': {next: 2, dir: forward, mag: 15}
    '1010': {next: 4, dir: left, mag: 15}
    '1011': {next: 7, dir: forward, mag: 15}
    '1100': {next: 2, dir: right, mag: 15}
    '1101': {next: 6, dir: left, mag: 15}
    '1110': {next: 0, dir: forward, mag: 15}
    '1111': {next: 3, dir: right, mag: 15}
  6:
    '0000': {next: 3, dir: forward, mag: 15}
    '0001': {next: 5, dir: forward, mag: 15}
    '0010': {next: 6, dir: forward, mag: 15}
    '0011': {next: 6, dir: left, mag: 15}
    '0100': {next: 5, dir: left, mag: 15}
    '0101': {next: 1, dir: right, mag: 15}
    '0110': {next: 2, dir: left, mag: 15}
    '0111': {next: 4, dir: forward, mag: 15}
    '1000': {next: 0, dir: right, mag: 15}
    '1001': {next: 1, dir: forward, mag: 15}
    '1010': {next: 3, dir: forward, mag: 15}
    '1011': {next: 4, dir: right, mag: 15}
    '1100': {next: 3, dir: forward, mag: 15}
    '1101': {next: 3, dir: forward, mag: 15}
    '1110': {next: 3, dir: right, mag: 15}
    '1111': {next: 4, dir: left, mag: 15}
  7:
    '0000': {next: 4, dir: forward, mag: 15}
    '0001': {next: 7, dir: right, mag: 15}
    '0010': {next: 6, dir: forward, mag: 15}
    '0011': {next: 1, dir: left, mag: 15}
    '0100': {next: 2, dir: left, mag: 15}
    '0101': {next: 0, dir: right, mag: 15}
    '0110': {next: 0, dir: right, mag: 15}
    '0111': {next: 1, dir: forward, mag: 15}
    '1000': {next: 7, dir: left, mag: 15}
    '1001': {next: 1, dir: forward, mag: 15}
    '1010': {next: 5, dir: left, mag: 15}
    '1011': {next: 7, dir: left, mag: 15}
    '1100': {next: 0, dir: left, mag: 15}
    '1101': {next: 4, dir: right, mag: 15}
    '1110': {next: 4, dir: forward, mag: 15}
    '1111': {next: 1, dir: left, mag: 15}
