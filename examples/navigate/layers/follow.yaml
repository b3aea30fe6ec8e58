# Written by make_follow.py (the rule is there); edit the rule, not this file.
layer: follow
states: 5
inputs:
- F
- FC
- RS
- LS
- P
- GL
- GR
- LB
- RB
valid: stored
notes: 'Hand-designed wall follower with the DistBug leaving rule, written by make_follow.py: the GA''s
  starting point (evolve_follow.yaml, init: stack).'
table:
  0:
    "000000000": {next: 0, dir: forward, mag: 2, valid: false}
    "000000001": {next: 0, dir: forward, mag: 2, valid: false}
    "000000010": {next: 0, dir: forward, mag: 2, valid: false}
    "000000011": {next: 0, dir: forward, mag: 2, valid: false}
    "000000100": {next: 0, dir: forward, mag: 2, valid: false}
    "000000101": {next: 0, dir: forward, mag: 2, valid: false}
    "000000110": {next: 0, dir: forward, mag: 2, valid: false}
    "000000111": {next: 0, dir: forward, mag: 2, valid: false}
    "000001000": {next: 0, dir: forward, mag: 2, valid: false}
    "000001001": {next: 0, dir: forward, mag: 2, valid: false}
    "000001010": {next: 0, dir: forward, mag: 2, valid: false}
    "000001011": {next: 0, dir: forward, mag: 2, valid: false}
    "000001100": {next: 0, dir: forward, mag: 2, valid: false}
    "000001101": {next: 0, dir: forward, mag: 2, valid: false}
    "000001110": {next: 0, dir: forward, mag: 2, valid: false}
    "000001111": {next: 0, dir: forward, mag: 2, valid: false}
    "000010000": {next: 0, dir: forward, mag: 2, valid: false}
    "000010001": {next: 0, dir: forward, mag: 2, valid: false}
    "000010010": {next: 0, dir: forward, mag: 2, valid: false}
    "000010011": {next: 0, dir: forward, mag: 2, valid: false}
    "000010100": {next: 0, dir: forward, mag: 2, valid: false}
    "000010101": {next: 0, dir: forward, mag: 2, valid: false}
    "000010110": {next: 0, dir: forward, mag: 2, valid: false}
    "000010111": {next: 0, dir: forward, mag: 2, valid: false}
    "000011000": {next: 0, dir: forward, mag: 2, valid: false}
    "000011001": {next: 0, dir: forward, mag: 2, valid: false}
    "000011010": {next: 0, dir: forward, mag: 2, valid: false}
    "000011011": {next: 0, dir: forward, mag: 2, valid: false}
    "000011100": {next: 0, dir: forward, mag: 2, valid: false}
    "000011101": {next: 0, dir: forward, mag: 2, valid: false}
    "000011110": {next: 0, dir: forward, mag: 2, valid: false}
    "000011111": {next: 0, dir: forward, mag: 2, valid: false}
    "000100000": {next: 0, dir: forward, mag: 2, valid: false}
    "000100001": {next: 0, dir: forward, mag: 2, valid: false}
    "000100010": {next: 0, dir: forward, mag: 2, valid: false}
    "000100011": {next: 0, dir: forward, mag: 2, valid: false}
    "000100100": {next: 0, dir: forward, mag: 2, valid: false}
    "000100101": {next: 0, dir: forward, mag: 2, valid: false}
    "000100110": {next: 0, dir: forward, mag: 2, valid: false}
    "000100111": {next: 0, dir: forward, mag: 2, valid: false}
    "000101000": {next: 0, dir: forward, mag: 2, valid: false}
    "000101001": {next: 0, dir: forward, mag: 2, valid: false}
    "000101010": {next: 0, dir: forward, mag: 2, valid: false}
    "000101011": {next: 0, dir: forward, mag: 2, valid: false}
    "000101100": {next: 0, dir: forward, mag: 2, valid: false}
    "000101101": {next: 0, dir: forward, mag: 2, valid: false}
    "000101110": {next: 0, dir: forward, mag: 2, valid: false}
    "000101111": {next: 0, dir: forward, mag: 2, valid: false}
    "000110000": {next: 0, dir: forward, mag: 2, valid: false}
    "000110001": {next: 0, dir: forward, mag: 2, valid: false}
    "000110010": {next: 0, dir: forward, mag: 2, valid: false}
    "000110011": {next: 0, dir: forward, mag: 2, valid: false}
    "000110100": {next: 0, dir: forward, mag: 2, valid: false}
    "000110101": {next: 0, dir: forward, mag: 2, valid: false}
    "000110110": {next: 0, dir: forward, mag: 2, valid: false}
    "000110111": {next: 0, dir: forward, mag: 2, valid: false}
    "000111000": {next: 0, dir: forward, mag: 2, valid: false}
    "000111001": {next: 0, dir: forward, mag: 2, valid: false}
    "000111010": {next: 0, dir: forward, mag: 2, valid: false}
    "000111011": {next: 0, dir: forward, mag: 2, valid: false}
    "000111100": {next: 0, dir: forward, mag: 2, valid: false}
    "000111101": {next: 0, dir: forward, mag: 2, valid: false}
    "000111110": {next: 0, dir: forward, mag: 2, valid: false}
    "000111111": {next: 0, dir: forward, mag: 2, valid: false}
    "001000000": {next: 0, dir: forward, mag: 2, valid: false}
    "001000001": {next: 0, dir: forward, mag: 2, valid: false}
    "001000010": {next: 0, dir: forward, mag: 2, valid: false}
    "001000011": {next: 0, dir: forward, mag: 2, valid: false}
    "001000100": {next: 0, dir: forward, mag: 2, valid: false}
    "001000101": {next: 0, dir: forward, mag: 2, valid: false}
    "001000110": {next: 0, dir: forward, mag: 2, valid: false}
    "001000111": {next: 0, dir: forward, mag: 2, valid: false}
    "001001000": {next: 0, dir: forward, mag: 2, valid: false}
    "001001001": {next: 0, dir: forward, mag: 2, valid: false}
    "001001010": {next: 0, dir: forward, mag: 2, valid: false}
    "001001011": {next: 0, dir: forward, mag: 2, valid: false}
    "001001100": {next: 0, dir: forward, mag: 2, valid: false}
    "001001101": {next: 0, dir: forward, mag: 2, valid: false}
    "001001110": {next: 0, dir: forward, mag: 2, valid: false}
    "001001111": {next: 0, dir: forward, mag: 2, valid: false}
    "001010000": {next: 0, dir: forward, mag: 2, valid: false}
    "001010001": {next: 0, dir: forward, mag: 2, valid: false}
    "001010010": {next: 0, dir: forward, mag: 2, valid: false}
    "001010011": {next: 0, dir: forward, mag: 2, valid: false}
    "001010100": {next: 0, dir: forward, mag: 2, valid: false}
    "001010101": {next: 0, dir: forward, mag: 2, valid: false}
    "001010110": {next: 0, dir: forward, mag: 2, valid: false}
    "001010111": {next: 0, dir: forward, mag: 2, valid: false}
    "001011000": {next: 0, dir: forward, mag: 2, valid: false}
    "001011001": {next: 0, dir: forward, mag: 2, valid: false}
    "001011010": {next: 0, dir: forward, mag: 2, valid: false}
    "001011011": {next: 0, dir: forward, mag: 2, valid: false}
    "001011100": {next: 0, dir: forward, mag: 2, valid: false}
    "001011101": {next: 0, dir: forward, mag: 2, valid: false}
    "001011110": {next: 0, dir: forward, mag: 2, valid: false}
    "001011111": {next: 0, dir: forward, mag: 2, valid: false}
    "001100000": {next: 0, dir: forward, mag: 2, valid: false}
    "001100001": {next: 0, dir: forward, mag: 2, valid: false}
    "001100010": {next: 0, dir: forward, mag: 2, valid: false}
    "001100011": {next: 0, dir: forward, mag: 2, valid: false}
    "001100100": {next: 0, dir: forward, mag: 2, valid: false}
    "001100101": {next: 0, dir: forward, mag: 2, valid: false}
    "001100110": {next: 0, dir: forward, mag: 2, valid: false}
    "001100111": {next: 0, dir: forward, mag: 2, valid: false}
    "001101000": {next: 0, dir: forward, mag: 2, valid: false}
    "001101001": {next: 0, dir: forward, mag: 2, valid: false}
    "001101010": {next: 0, dir: forward, mag: 2, valid: false}
    "001101011": {next: 0, dir: forward, mag: 2, valid: false}
    "001101100": {next: 0, dir: forward, mag: 2, valid: false}
    "001101101": {next: 0, dir: forward, mag: 2, valid: false}
    "001101110": {next: 0, dir: forward, mag: 2, valid: false}
    "001101111": {next: 0, dir: forward, mag: 2, valid: false}
    "001110000": {next: 0, dir: forward, mag: 2, valid: false}
    "001110001": {next: 0, dir: forward, mag: 2, valid: false}
    "001110010": {next: 0, dir: forward, mag: 2, valid: false}
    "001110011": {next: 0, dir: forward, mag: 2, valid: false}
    "001110100": {next: 0, dir: forward, mag: 2, valid: false}
    "001110101": {next: 0, dir: forward, mag: 2, valid: false}
    "001110110": {next: 0, dir: forward, mag: 2, valid: false}
    "001110111": {next: 0, dir: forward, mag: 2, valid: false}
    "001111000": {next: 0, dir: forward, mag: 2, valid: false}
    "001111001": {next: 0, dir: forward, mag: 2, valid: false}
    "001111010": {next: 0, dir: forward, mag: 2, valid: false}
    "001111011": {next: 0, dir: forward, mag: 2, valid: false}
    "001111100": {next: 0, dir: forward, mag: 2, valid: false}
    "001111101": {next: 0, dir: forward, mag: 2, valid: false}
    "001111110": {next: 0, dir: forward, mag: 2, valid: false}
    "001111111": {next: 0, dir: forward, mag: 2, valid: false}
    "010000000": {next: 1, dir: left, mag: 8}
    "010000001": {next: 1, dir: left, mag: 8}
    "010000010": {next: 3, dir: right, mag: 8}
    "010000011": {next: 1, dir: left, mag: 8}
    "010000100": {next: 3, dir: right, mag: 8}
    "010000101": {next: 1, dir: left, mag: 8}
    "010000110": {next: 3, dir: right, mag: 8}
    "010000111": {next: 3, dir: right, mag: 8}
    "010001000": {next: 1, dir: left, mag: 8}
    "010001001": {next: 1, dir: left, mag: 8}
    "010001010": {next: 3, dir: right, mag: 8}
    "010001011": {next: 1, dir: left, mag: 8}
    "010001100": {next: 1, dir: left, mag: 8}
    "010001101": {next: 1, dir: left, mag: 8}
    "010001110": {next: 3, dir: right, mag: 8}
    "010001111": {next: 1, dir: left, mag: 8}
    "010010000": {next: 1, dir: left, mag: 8}
    "010010001": {next: 1, dir: left, mag: 8}
    "010010010": {next: 3, dir: right, mag: 8}
    "010010011": {next: 1, dir: left, mag: 8}
    "010010100": {next: 3, dir: right, mag: 8}
    "010010101": {next: 1, dir: left, mag: 8}
    "010010110": {next: 3, dir: right, mag: 8}
    "010010111": {next: 3, dir: right, mag: 8}
    "010011000": {next: 1, dir: left, mag: 8}
    "010011001": {next: 1, dir: left, mag: 8}
    "010011010": {next: 3, dir: right, mag: 8}
    "010011011": {next: 1, dir: left, mag: 8}
    "010011100": {next: 1, dir: left, mag: 8}
    "010011101": {next: 1, dir: left, mag: 8}
    "010011110": {next: 3, dir: right, mag: 8}
    "010011111": {next: 1, dir: left, mag: 8}
    "010100000": {next: 3, dir: right, mag: 8}
    "010100001": {next: 3, dir: right, mag: 8}
    "010100010": {next: 3, dir: right, mag: 8}
    "010100011": {next: 3, dir: right, mag: 8}
    "010100100": {next: 3, dir: right, mag: 8}
    "010100101": {next: 3, dir: right, mag: 8}
    "010100110": {next: 3, dir: right, mag: 8}
    "010100111": {next: 3, dir: right, mag: 8}
    "010101000": {next: 3, dir: right, mag: 8}
    "010101001": {next: 3, dir: right, mag: 8}
    "010101010": {next: 3, dir: right, mag: 8}
    "010101011": {next: 3, dir: right, mag: 8}
    "010101100": {next: 3, dir: right, mag: 8}
    "010101101": {next: 3, dir: right, mag: 8}
    "010101110": {next: 3, dir: right, mag: 8}
    "010101111": {next: 3, dir: right, mag: 8}
    "010110000": {next: 3, dir: right, mag: 8}
    "010110001": {next: 3, dir: right, mag: 8}
    "010110010": {next: 3, dir: right, mag: 8}
    "010110011": {next: 3, dir: right, mag: 8}
    "010110100": {next: 3, dir: right, mag: 8}
    "010110101": {next: 3, dir: right, mag: 8}
    "010110110": {next: 3, dir: right, mag: 8}
    "010110111": {next: 3, dir: right, mag: 8}
    "010111000": {next: 3, dir: right, mag: 8}
    "010111001": {next: 3, dir: right, mag: 8}
    "010111010": {next: 3, dir: right, mag: 8}
    "010111011": {next: 3, dir: right, mag: 8}
    "010111100": {next: 3, dir: right, mag: 8}
    "010111101": {next: 3, dir: right, mag: 8}
    "010111110": {next: 3, dir: right, mag: 8}
    "010111111": {next: 3, dir: right, mag: 8}
    "011000000": {next: 1, dir: left, mag: 8}
    "011000001": {next: 1, dir: left, mag: 8}
    "011000010": {next: 1, dir: left, mag: 8}
    "011000011": {next: 1, dir: left, mag: 8}
    "011000100": {next: 1, dir: left, mag: 8}
    "011000101": {next: 1, dir: left, mag: 8}
    "011000110": {next: 1, dir: left, mag: 8}
    "011000111": {next: 1, dir: left, mag: 8}
    "011001000": {next: 1, dir: left, mag: 8}
    "011001001": {next: 1, dir: left, mag: 8}
    "011001010": {next: 1, dir: left, mag: 8}
    "011001011": {next: 1, dir: left, mag: 8}
    "011001100": {next: 1, dir: left, mag: 8}
    "011001101": {next: 1, dir: left, mag: 8}
    "011001110": {next: 1, dir: left, mag: 8}
    "011001111": {next: 1, dir: left, mag: 8}
    "011010000": {next: 1, dir: left, mag: 8}
    "011010001": {next: 1, dir: left, mag: 8}
    "011010010": {next: 1, dir: left, mag: 8}
    "011010011": {next: 1, dir: left, mag: 8}
    "011010100": {next: 1, dir: left, mag: 8}
    "011010101": {next: 1, dir: left, mag: 8}
    "011010110": {next: 1, dir: left, mag: 8}
    "011010111": {next: 1, dir: left, mag: 8}
    "011011000": {next: 1, dir: left, mag: 8}
    "011011001": {next: 1, dir: left, mag: 8}
    "011011010": {next: 1, dir: left, mag: 8}
    "011011011": {next: 1, dir: left, mag: 8}
    "011011100": {next: 1, dir: left, mag: 8}
    "011011101": {next: 1, dir: left, mag: 8}
    "011011110": {next: 1, dir: left, mag: 8}
    "011011111": {next: 1, dir: left, mag: 8}
    "011100000": {next: 1, dir: left, mag: 8}
    "011100001": {next: 1, dir: left, mag: 8}
    "011100010": {next: 3, dir: right, mag: 8}
    "011100011": {next: 1, dir: left, mag: 8}
    "011100100": {next: 3, dir: right, mag: 8}
    "011100101": {next: 1, dir: left, mag: 8}
    "011100110": {next: 3, dir: right, mag: 8}
    "011100111": {next: 3, dir: right, mag: 8}
    "011101000": {next: 1, dir: left, mag: 8}
    "011101001": {next: 1, dir: left, mag: 8}
    "011101010": {next: 3, dir: right, mag: 8}
    "011101011": {next: 1, dir: left, mag: 8}
    "011101100": {next: 1, dir: left, mag: 8}
    "011101101": {next: 1, dir: left, mag: 8}
    "011101110": {next: 3, dir: right, mag: 8}
    "011101111": {next: 1, dir: left, mag: 8}
    "011110000": {next: 1, dir: left, mag: 8}
    "011110001": {next: 1, dir: left, mag: 8}
    "011110010": {next: 3, dir: right, mag: 8}
    "011110011": {next: 1, dir: left, mag: 8}
    "011110100": {next: 3, dir: right, mag: 8}
    "011110101": {next: 1, dir: left, mag: 8}
    "011110110": {next: 3, dir: right, mag: 8}
    "011110111": {next: 3, dir: right, mag: 8}
    "011111000": {next: 1, dir: left, mag: 8}
    "011111001": {next: 1, dir: left, mag: 8}
    "011111010": {next: 3, dir: right, mag: 8}
    "011111011": {next: 1, dir: left, mag: 8}
    "011111100": {next: 1, dir: left, mag: 8}
    "011111101": {next: 1, dir: left, mag: 8}
    "011111110": {next: 3, dir: right, mag: 8}
    "011111111": {next: 1, dir: left, mag: 8}
    "100000000": {next: 1, dir: left, mag: 8}
    "100000001": {next: 1, dir: left, mag: 8}
    "100000010": {next: 3, dir: right, mag: 8}
    "100000011": {next: 1, dir: left, mag: 8}
    "100000100": {next: 3, dir: right, mag: 8}
    "100000101": {next: 1, dir: left, mag: 8}
    "100000110": {next: 3, dir: right, mag: 8}
    "100000111": {next: 3, dir: right, mag: 8}
    "100001000": {next: 1, dir: left, mag: 8}
    "100001001": {next: 1, dir: left, mag: 8}
    "100001010": {next: 3, dir: right, mag: 8}
    "100001011": {next: 1, dir: left, mag: 8}
    "100001100": {next: 1, dir: left, mag: 8}
    "100001101": {next: 1, dir: left, mag: 8}
    "100001110": {next: 3, dir: right, mag: 8}
    "100001111": {next: 1, dir: left, mag: 8}
    "100010000": {next: 1, dir: left, mag: 8}
    "100010001": {next: 1, dir: left, mag: 8}
    "100010010": {next: 3, dir: right, mag: 8}
    "100010011": {next: 1, dir: left, mag: 8}
    "100010100": {next: 3, dir: right, mag: 8}
    "100010101": {next: 1, dir: left, mag: 8}
    "100010110": {next: 3, dir: right, mag: 8}
    "100010111": {next: 3, dir: right, mag: 8}
    "100011000": {next: 1, dir: left, mag: 8}
    "100011001": {next: 1, dir: left, mag: 8}
    "100011010": {next: 3, dir: right, mag: 8}
    "100011011": {next: 1, dir: left, mag: 8}
    "100011100": {next: 1, dir: left, mag: 8}
    "100011101": {next: 1, dir: left, mag: 8}
    "100011110": {next: 3, dir: right, mag: 8}
    "100011111": {next: 1, dir: left, mag: 8}
    "100100000": {next: 3, dir: right, mag: 8}
    "100100001": {next: 3, dir: right, mag: 8}
    "100100010": {next: 3, dir: right, mag: 8}
    "100100011": {next: 3, dir: right, mag: 8}
    "100100100": {next: 3, dir: right, mag: 8}
    "100100101": {next: 3, dir: right, mag: 8}
    "100100110": {next: 3, dir: right, mag: 8}
    "100100111": {next: 3, dir: right, mag: 8}
    "100101000": {next: 3, dir: right, mag: 8}
    "100101001": {next: 3, dir: right, mag: 8}
    "100101010": {next: 3, dir: right, mag: 8}
    "100101011": {next: 3, dir: right, mag: 8}
    "100101100": {next: 3, dir: right, mag: 8}
    "100101101": {next: 3, dir: right, mag: 8}
    "100101110": {next: 3, dir: right, mag: 8}
    "100101111": {next: 3, dir: right, mag: 8}
    "100110000": {next: 3, dir: right, mag: 8}
    "100110001": {next: 3, dir: right, mag: 8}
    "100110010": {next: 3, dir: right, mag: 8}
    "100110011": {next: 3, dir: right, mag: 8}
    "100110100": {next: 3, dir: right, mag: 8}
    "100110101": {next: 3, dir: right, mag: 8}
    "100110110": {next: 3, dir: right, mag: 8}
    "100110111": {next: 3, dir: right, mag: 8}
    "100111000": {next: 3, dir: right, mag: 8}
    "100111001": {next: 3, dir: right, mag: 8}
    "100111010": {next: 3, dir: right, mag: 8}
    "100111011": {next: 3, dir: right, mag: 8}
    "100111100": {next: 3, dir: right, mag: 8}
    "100111101": {next: 3, dir: right, mag: 8}
    "100111110": {next: 3, dir: right, mag: 8}
    "100111111": {next: 3, dir: right, mag: 8}
    "101000000": {next: 1, dir: left, mag: 8}
    "101000001": {next: 1, dir: left, mag: 8}
    "101000010": {next: 1, dir: left, mag: 8}
    "101000011": {next: 1, dir: left, mag: 8}
    "101000100": {next: 1, dir: left, mag: 8}
    "101000101": {next: 1, dir: left, mag: 8}
    "101000110": {next: 1, dir: left, mag: 8}
    "101000111": {next: 1, dir: left, mag: 8}
    "101001000": {next: 1, dir: left, mag: 8}
    "101001001": {next: 1, dir: left, mag: 8}
    "101001010": {next: 1, dir: left, mag: 8}
    "101001011": {next: 1, dir: left, mag: 8}
    "101001100": {next: 1, dir: left, mag: 8}
    "101001101": {next: 1, dir: left, mag: 8}
    "101001110": {next: 1, dir: left, mag: 8}
    "101001111": {next: 1, dir: left, mag: 8}
    "101010000": {next: 1, dir: left, mag: 8}
    "101010001": {next: 1, dir: left, mag: 8}
    "101010010": {next: 1, dir: left, mag: 8}
    "101010011": {next: 1, dir: left, mag: 8}
    "101010100": {next: 1, dir: left, mag: 8}
    "101010101": {next: 1, dir: left, mag: 8}
    "101010110": {next: 1, dir: left, mag: 8}
    "101010111": {next: 1, dir: left, mag: 8}
    "101011000": {next: 1, dir: left, mag: 8}
    "101011001": {next: 1, dir: left, mag: 8}
    "101011010": {next: 1, dir: left, mag: 8}
    "101011011": {next: 1, dir: left, mag: 8}
    "101011100": {next: 1, dir: left, mag: 8}
    "101011101": {next: 1, dir: left, mag: 8}
    "101011110": {next: 1, dir: left, mag: 8}
    "101011111": {next: 1, dir: left, mag: 8}
    "101100000": {next: 1, dir: left, mag: 8}
    "101100001": {next: 1, dir: left, mag: 8}
    "101100010": {next: 3, dir: right, mag: 8}
    "101100011": {next: 1, dir: left, mag: 8}
    "101100100": {next: 3, dir: right, mag: 8}
    "101100101": {next: 1, dir: left, mag: 8}
    "101100110": {next: 3, dir: right, mag: 8}
    "101100111": {next: 3, dir: right, mag: 8}
    "101101000": {next: 1, dir: left, mag: 8}
    "101101001": {next: 1, dir: left, mag: 8}
    "101101010": {next: 3, dir: right, mag: 8}
    "101101011": {next: 1, dir: left, mag: 8}
    "101101100": {next: 1, dir: left, mag: 8}
    "101101101": {next: 1, dir: left, mag: 8}
    "101101110": {next: 3, dir: right, mag: 8}
    "101101111": {next: 1, dir: left, mag: 8}
    "101110000": {next: 1, dir: left, mag: 8}
    "101110001": {next: 1, dir: left, mag: 8}
    "101110010": {next: 3, dir: right, mag: 8}
    "101110011": {next: 1, dir: left, mag: 8}
    "101110100": {next: 3, dir: right, mag: 8}
    "101110101": {next: 1, dir: left, mag: 8}
    "101110110": {next: 3, dir: right, mag: 8}
    "101110111": {next: 3, dir: right, mag: 8}
    "101111000": {next: 1, dir: left, mag: 8}
    "101111001": {next: 1, dir: left, mag: 8}
    "101111010": {next: 3, dir: right, mag: 8}
    "101111011": {next: 1, dir: left, mag: 8}
    "101111100": {next: 1, dir: left, mag: 8}
    "101111101": {next: 1, dir: left, mag: 8}
    "101111110": {next: 3, dir: right, mag: 8}
    "101111111": {next: 1, dir: left, mag: 8}
    "110000000": {next: 1, dir: left, mag: 8}
    "110000001": {next: 1, dir: left, mag: 8}
    "110000010": {next: 3, dir: right, mag: 8}
    "110000011": {next: 1, dir: left, mag: 8}
    "110000100": {next: 3, dir: right, mag: 8}
    "110000101": {next: 1, dir: left, mag: 8}
    "110000110": {next: 3, dir: right, mag: 8}
    "110000111": {next: 3, dir: right, mag: 8}
    "110001000": {next: 1, dir: left, mag: 8}
    "110001001": {next: 1, dir: left, mag: 8}
    "110001010": {next: 3, dir: right, mag: 8}
    "110001011": {next: 1, dir: left, mag: 8}
    "110001100": {next: 1, dir: left, mag: 8}
    "110001101": {next: 1, dir: left, mag: 8}
    "110001110": {next: 3, dir: right, mag: 8}
    "110001111": {next: 1, dir: left, mag: 8}
    "110010000": {next: 1, dir: left, mag: 8}
    "110010001": {next: 1, dir: left, mag: 8}
    "110010010": {next: 3, dir: right, mag: 8}
    "110010011": {next: 1, dir: left, mag: 8}
    "110010100": {next: 3, dir: right, mag: 8}
    "110010101": {next: 1, dir: left, mag: 8}
    "110010110": {next: 3, dir: right, mag: 8}
    "110010111": {next: 3, dir: right, mag: 8}
    "110011000": {next: 1, dir: left, mag: 8}
    "110011001": {next: 1, dir: left, mag: 8}
    "110011010": {next: 3, dir: right, mag: 8}
    "110011011": {next: 1, dir: left, mag: 8}
    "110011100": {next: 1, dir: left, mag: 8}
    "110011101": {next: 1, dir: left, mag: 8}
    "110011110": {next: 3, dir: right, mag: 8}
    "110011111": {next: 1, dir: left, mag: 8}
    "110100000": {next: 3, dir: right, mag: 8}
    "110100001": {next: 3, dir: right, mag: 8}
    "110100010": {next: 3, dir: right, mag: 8}
    "110100011": {next: 3, dir: right, mag: 8}
    "110100100": {next: 3, dir: right, mag: 8}
    "110100101": {next: 3, dir: right, mag: 8}
    "110100110": {next: 3, dir: right, mag: 8}
    "110100111": {next: 3, dir: right, mag: 8}
    "110101000": {next: 3, dir: right, mag: 8}
    "110101001": {next: 3, dir: right, mag: 8}
    "110101010": {next: 3, dir: right, mag: 8}
    "110101011": {next: 3, dir: right, mag: 8}
    "110101100": {next: 3, dir: right, mag: 8}
    "110101101": {next: 3, dir: right, mag: 8}
    "110101110": {next: 3, dir: right, mag: 8}
    "110101111": {next: 3, dir: right, mag: 8}
    "110110000": {next: 3, dir: right, mag: 8}
    "110110001": {next: 3, dir: right, mag: 8}
    "110110010": {next: 3, dir: right, mag: 8}
    "110110011": {next: 3, dir: right, mag: 8}
    "110110100": {next: 3, dir: right, mag: 8}
    "110110101": {next: 3, dir: right, mag: 8}
    "110110110": {next: 3, dir: right, mag: 8}
    "110110111": {next: 3, dir: right, mag: 8}
    "110111000": {next: 3, dir: right, mag: 8}
    "110111001": {next: 3, dir: right, mag: 8}
    "110111010": {next: 3, dir: right, mag: 8}
    "110111011": {next: 3, dir: right, mag: 8}
    "110111100": {next: 3, dir: right, mag: 8}
    "110111101": {next: 3, dir: right, mag: 8}
    "110111110": {next: 3, dir: right, mag: 8}
    "110111111": {next: 3, dir: right, mag: 8}
    "111000000": {next: 1, dir: left, mag: 8}
    "111000001": {next: 1, dir: left, mag: 8}
    "111000010": {next: 1, dir: left, mag: 8}
    "111000011": {next: 1, dir: left, mag: 8}
    "111000100": {next: 1, dir: left, mag: 8}
    "111000101": {next: 1, dir: left, mag: 8}
    "111000110": {next: 1, dir: left, mag: 8}
    "111000111": {next: 1, dir: left, mag: 8}
    "111001000": {next: 1, dir: left, mag: 8}
    "111001001": {next: 1, dir: left, mag: 8}
    "111001010": {next: 1, dir: left, mag: 8}
    "111001011": {next: 1, dir: left, mag: 8}
    "111001100": {next: 1, dir: left, mag: 8}
    "111001101": {next: 1, dir: left, mag: 8}
    "111001110": {next: 1, dir: left, mag: 8}
    "111001111": {next: 1, dir: left, mag: 8}
    "111010000": {next: 1, dir: left, mag: 8}
    "111010001": {next: 1, dir: left, mag: 8}
    "111010010": {next: 1, dir: left, mag: 8}
    "111010011": {next: 1, dir: left, mag: 8}
    "111010100": {next: 1, dir: left, mag: 8}
    "111010101": {next: 1, dir: left, mag: 8}
    "111010110": {next: 1, dir: left, mag: 8}
    "111010111": {next: 1, dir: left, mag: 8}
    "111011000": {next: 1, dir: left, mag: 8}
    "111011001": {next: 1, dir: left, mag: 8}
    "111011010": {next: 1, dir: left, mag: 8}
    "111011011": {next: 1, dir: left, mag: 8}
    "111011100": {next: 1, dir: left, mag: 8}
    "111011101": {next: 1, dir: left, mag: 8}
    "111011110": {next: 1, dir: left, mag: 8}
    "111011111": {next: 1, dir: left, mag: 8}
    "111100000": {next: 1, dir: left, mag: 8}
    "111100001": {next: 1, dir: left, mag: 8}
    "111100010": {next: 3, dir: right, mag: 8}
    "111100011": {next: 1, dir: left, mag: 8}
    "111100100": {next: 3, dir: right, mag: 8}
    "111100101": {next: 1, dir: left, mag: 8}
    "111100110": {next: 3, dir: right, mag: 8}
    "111100111": {next: 3, dir: right, mag: 8}
    "111101000": {next: 1, dir: left, mag: 8}
    "111101001": {next: 1, dir: left, mag: 8}
    "111101010": {next: 3, dir: right, mag: 8}
    "111101011": {next: 1, dir: left, mag: 8}
    "111101100": {next: 1, dir: left, mag: 8}
    "111101101": {next: 1, dir: left, mag: 8}
    "111101110": {next: 3, dir: right, mag: 8}
    "111101111": {next: 1, dir: left, mag: 8}
    "111110000": {next: 1, dir: left, mag: 8}
    "111110001": {next: 1, dir: left, mag: 8}
    "111110010": {next: 3, dir: right, mag: 8}
    "111110011": {next: 1, dir: left, mag: 8}
    "111110100": {next: 3, dir: right, mag: 8}
    "111110101": {next: 1, dir: left, mag: 8}
    "111110110": {next: 3, dir: right, mag: 8}
    "111110111": {next: 3, dir: right, mag: 8}
    "111111000": {next: 1, dir: left, mag: 8}
    "111111001": {next: 1, dir: left, mag: 8}
    "111111010": {next: 3, dir: right, mag: 8}
    "111111011": {next: 1, dir: left, mag: 8}
    "111111100": {next: 1, dir: left, mag: 8}
    "111111101": {next: 1, dir: left, mag: 8}
    "111111110": {next: 3, dir: right, mag: 8}
    "111111111": {next: 1, dir: left, mag: 8}
  1:
    "000000000": {next: 2, dir: right, mag: 12}
    "000000001": {next: 2, dir: right, mag: 12}
    "000000010": {next: 2, dir: right, mag: 12}
    "000000011": {next: 2, dir: right, mag: 12}
    "000000100": {next: 2, dir: right, mag: 12}
    "000000101": {next: 2, dir: right, mag: 12}
    "000000110": {next: 2, dir: right, mag: 12}
    "000000111": {next: 2, dir: right, mag: 12}
    "000001000": {next: 2, dir: right, mag: 12}
    "000001001": {next: 2, dir: right, mag: 12}
    "000001010": {next: 2, dir: right, mag: 12}
    "000001011": {next: 2, dir: right, mag: 12}
    "000001100": {next: 2, dir: right, mag: 12}
    "000001101": {next: 2, dir: right, mag: 12}
    "000001110": {next: 2, dir: right, mag: 12}
    "000001111": {next: 2, dir: right, mag: 12}
    "000010000": {next: 0, dir: forward, mag: 2, valid: false}
    "000010001": {next: 0, dir: forward, mag: 2, valid: false}
    "000010010": {next: 0, dir: forward, mag: 2, valid: false}
    "000010011": {next: 0, dir: forward, mag: 2, valid: false}
    "000010100": {next: 0, dir: forward, mag: 2, valid: false}
    "000010101": {next: 0, dir: forward, mag: 2, valid: false}
    "000010110": {next: 0, dir: forward, mag: 2, valid: false}
    "000010111": {next: 0, dir: forward, mag: 2, valid: false}
    "000011000": {next: 0, dir: forward, mag: 2, valid: false}
    "000011001": {next: 0, dir: forward, mag: 2, valid: false}
    "000011010": {next: 0, dir: forward, mag: 2, valid: false}
    "000011011": {next: 0, dir: forward, mag: 2, valid: false}
    "000011100": {next: 0, dir: forward, mag: 2, valid: false}
    "000011101": {next: 0, dir: forward, mag: 2, valid: false}
    "000011110": {next: 0, dir: forward, mag: 2, valid: false}
    "000011111": {next: 0, dir: forward, mag: 2, valid: false}
    "000100000": {next: 2, dir: right, mag: 12}
    "000100001": {next: 2, dir: right, mag: 12}
    "000100010": {next: 2, dir: right, mag: 12}
    "000100011": {next: 2, dir: right, mag: 12}
    "000100100": {next: 2, dir: right, mag: 12}
    "000100101": {next: 2, dir: right, mag: 12}
    "000100110": {next: 2, dir: right, mag: 12}
    "000100111": {next: 2, dir: right, mag: 12}
    "000101000": {next: 2, dir: right, mag: 12}
    "000101001": {next: 2, dir: right, mag: 12}
    "000101010": {next: 2, dir: right, mag: 12}
    "000101011": {next: 2, dir: right, mag: 12}
    "000101100": {next: 2, dir: right, mag: 12}
    "000101101": {next: 2, dir: right, mag: 12}
    "000101110": {next: 2, dir: right, mag: 12}
    "000101111": {next: 2, dir: right, mag: 12}
    "000110000": {next: 0, dir: forward, mag: 2, valid: false}
    "000110001": {next: 0, dir: forward, mag: 2, valid: false}
    "000110010": {next: 0, dir: forward, mag: 2, valid: false}
    "000110011": {next: 0, dir: forward, mag: 2, valid: false}
    "000110100": {next: 0, dir: forward, mag: 2, valid: false}
    "000110101": {next: 0, dir: forward, mag: 2, valid: false}
    "000110110": {next: 0, dir: forward, mag: 2, valid: false}
    "000110111": {next: 0, dir: forward, mag: 2, valid: false}
    "000111000": {next: 0, dir: forward, mag: 2, valid: false}
    "000111001": {next: 0, dir: forward, mag: 2, valid: false}
    "000111010": {next: 0, dir: forward, mag: 2, valid: false}
    "000111011": {next: 0, dir: forward, mag: 2, valid: false}
    "000111100": {next: 0, dir: forward, mag: 2, valid: false}
    "000111101": {next: 0, dir: forward, mag: 2, valid: false}
    "000111110": {next: 0, dir: forward, mag: 2, valid: false}
    "000111111": {next: 0, dir: forward, mag: 2, valid: false}
    "001000000": {next: 1, dir: forward, mag: 15}
    "001000001": {next: 1, dir: forward, mag: 15}
    "001000010": {next: 1, dir: forward, mag: 15}
    "001000011": {next: 1, dir: forward, mag: 15}
    "001000100": {next: 1, dir: forward, mag: 15}
    "001000101": {next: 1, dir: forward, mag: 15}
    "001000110": {next: 1, dir: forward, mag: 15}
    "001000111": {next: 1, dir: forward, mag: 15}
    "001001000": {next: 1, dir: forward, mag: 15}
    "001001001": {next: 1, dir: forward, mag: 15}
    "001001010": {next: 1, dir: forward, mag: 15}
    "001001011": {next: 1, dir: forward, mag: 15}
    "001001100": {next: 1, dir: forward, mag: 15}
    "001001101": {next: 1, dir: forward, mag: 15}
    "001001110": {next: 1, dir: forward, mag: 15}
    "001001111": {next: 1, dir: forward, mag: 15}
    "001010000": {next: 0, dir: forward, mag: 2, valid: false}
    "001010001": {next: 0, dir: forward, mag: 2, valid: false}
    "001010010": {next: 0, dir: forward, mag: 2, valid: false}
    "001010011": {next: 0, dir: forward, mag: 2, valid: false}
    "001010100": {next: 0, dir: forward, mag: 2, valid: false}
    "001010101": {next: 0, dir: forward, mag: 2, valid: false}
    "001010110": {next: 0, dir: forward, mag: 2, valid: false}
    "001010111": {next: 0, dir: forward, mag: 2, valid: false}
    "001011000": {next: 0, dir: forward, mag: 2, valid: false}
    "001011001": {next: 0, dir: forward, mag: 2, valid: false}
    "001011010": {next: 0, dir: forward, mag: 2, valid: false}
    "001011011": {next: 0, dir: forward, mag: 2, valid: false}
    "001011100": {next: 0, dir: forward, mag: 2, valid: false}
    "001011101": {next: 0, dir: forward, mag: 2, valid: false}
    "001011110": {next: 0, dir: forward, mag: 2, valid: false}
    "001011111": {next: 0, dir: forward, mag: 2, valid: false}
    "001100000": {next: 1, dir: forward, mag: 15}
    "001100001": {next: 1, dir: forward, mag: 15}
    "001100010": {next: 1, dir: forward, mag: 15}
    "001100011": {next: 1, dir: forward, mag: 15}
    "001100100": {next: 1, dir: forward, mag: 15}
    "001100101": {next: 1, dir: forward, mag: 15}
    "001100110": {next: 1, dir: forward, mag: 15}
    "001100111": {next: 1, dir: forward, mag: 15}
    "001101000": {next: 1, dir: forward, mag: 15}
    "001101001": {next: 1, dir: forward, mag: 15}
    "001101010": {next: 1, dir: forward, mag: 15}
    "001101011": {next: 1, dir: forward, mag: 15}
    "001101100": {next: 1, dir: forward, mag: 15}
    "001101101": {next: 1, dir: forward, mag: 15}
    "001101110": {next: 1, dir: forward, mag: 15}
    "001101111": {next: 1, dir: forward, mag: 15}
    "001110000": {next: 0, dir: forward, mag: 2, valid: false}
    "001110001": {next: 0, dir: forward, mag: 2, valid: false}
    "001110010": {next: 0, dir: forward, mag: 2, valid: false}
    "001110011": {next: 0, dir: forward, mag: 2, valid: false}
    "001110100": {next: 0, dir: forward, mag: 2, valid: false}
    "001110101": {next: 0, dir: forward, mag: 2, valid: false}
    "001110110": {next: 0, dir: forward, mag: 2, valid: false}
    "001110111": {next: 0, dir: forward, mag: 2, valid: false}
    "001111000": {next: 0, dir: forward, mag: 2, valid: false}
    "001111001": {next: 0, dir: forward, mag: 2, valid: false}
    "001111010": {next: 0, dir: forward, mag: 2, valid: false}
    "001111011": {next: 0, dir: forward, mag: 2, valid: false}
    "001111100": {next: 0, dir: forward, mag: 2, valid: false}
    "001111101": {next: 0, dir: forward, mag: 2, valid: false}
    "001111110": {next: 0, dir: forward, mag: 2, valid: false}
    "001111111": {next: 0, dir: forward, mag: 2, valid: false}
    "010000000": {next: 1, dir: left, mag: 8}
    "010000001": {next: 1, dir: left, mag: 8}
    "010000010": {next: 1, dir: left, mag: 8}
    "010000011": {next: 1, dir: left, mag: 8}
    "010000100": {next: 1, dir: left, mag: 8}
    "010000101": {next: 1, dir: left, mag: 8}
    "010000110": {next: 1, dir: left, mag: 8}
    "010000111": {next: 1, dir: left, mag: 8}
    "010001000": {next: 1, dir: left, mag: 8}
    "010001001": {next: 1, dir: left, mag: 8}
    "010001010": {next: 1, dir: left, mag: 8}
    "010001011": {next: 1, dir: left, mag: 8}
    "010001100": {next: 1, dir: left, mag: 8}
    "010001101": {next: 1, dir: left, mag: 8}
    "010001110": {next: 1, dir: left, mag: 8}
    "010001111": {next: 1, dir: left, mag: 8}
    "010010000": {next: 1, dir: left, mag: 8}
    "010010001": {next: 1, dir: left, mag: 8}
    "010010010": {next: 1, dir: left, mag: 8}
    "010010011": {next: 1, dir: left, mag: 8}
    "010010100": {next: 1, dir: left, mag: 8}
    "010010101": {next: 1, dir: left, mag: 8}
    "010010110": {next: 1, dir: left, mag: 8}
    "010010111": {next: 1, dir: left, mag: 8}
    "010011000": {next: 1, dir: left, mag: 8}
    "010011001": {next: 1, dir: left, mag: 8}
    "010011010": {next: 1, dir: left, mag: 8}
    "010011011": {next: 1, dir: left, mag: 8}
    "010011100": {next: 1, dir: left, mag: 8}
    "010011101": {next: 1, dir: left, mag: 8}
    "010011110": {next: 1, dir: left, mag: 8}
    "010011111": {next: 1, dir: left, mag: 8}
    "010100000": {next: 1, dir: left, mag: 8}
    "010100001": {next: 1, dir: left, mag: 8}
    "010100010": {next: 1, dir: left, mag: 8}
    "010100011": {next: 1, dir: left, mag: 8}
    "010100100": {next: 1, dir: left, mag: 8}
    "010100101": {next: 1, dir: left, mag: 8}
    "010100110": {next: 1, dir: left, mag: 8}
    "010100111": {next: 1, dir: left, mag: 8}
    "010101000": {next: 1, dir: left, mag: 8}
    "010101001": {next: 1, dir: left, mag: 8}
    "010101010": {next: 1, dir: left, mag: 8}
    "010101011": {next: 1, dir: left, mag: 8}
    "010101100": {next: 1, dir: left, mag: 8}
    "010101101": {next: 1, dir: left, mag: 8}
    "010101110": {next: 1, dir: left, mag: 8}
    "010101111": {next: 1, dir: left, mag: 8}
    "010110000": {next: 1, dir: left, mag: 8}
    "010110001": {next: 1, dir: left, mag: 8}
    "010110010": {next: 1, dir: left, mag: 8}
    "010110011": {next: 1, dir: left, mag: 8}
    "010110100": {next: 1, dir: left, mag: 8}
    "010110101": {next: 1, dir: left, mag: 8}
    "010110110": {next: 1, dir: left, mag: 8}
    "010110111": {next: 1, dir: left, mag: 8}
    "010111000": {next: 1, dir: left, mag: 8}
    "010111001": {next: 1, dir: left, mag: 8}
    "010111010": {next: 1, dir: left, mag: 8}
    "010111011": {next: 1, dir: left, mag: 8}
    "010111100": {next: 1, dir: left, mag: 8}
    "010111101": {next: 1, dir: left, mag: 8}
    "010111110": {next: 1, dir: left, mag: 8}
    "010111111": {next: 1, dir: left, mag: 8}
    "011000000": {next: 1, dir: left, mag: 8}
    "011000001": {next: 1, dir: left, mag: 8}
    "011000010": {next: 1, dir: left, mag: 8}
    "011000011": {next: 1, dir: left, mag: 8}
    "011000100": {next: 1, dir: left, mag: 8}
    "011000101": {next: 1, dir: left, mag: 8}
    "011000110": {next: 1, dir: left, mag: 8}
    "011000111": {next: 1, dir: left, mag: 8}
    "011001000": {next: 1, dir: left, mag: 8}
    "011001001": {next: 1, dir: left, mag: 8}
    "011001010": {next: 1, dir: left, mag: 8}
    "011001011": {next: 1, dir: left, mag: 8}
    "011001100": {next: 1, dir: left, mag: 8}
    "011001101": {next: 1, dir: left, mag: 8}
    "011001110": {next: 1, dir: left, mag: 8}
    "011001111": {next: 1, dir: left, mag: 8}
    "011010000": {next: 1, dir: left, mag: 8}
    "011010001": {next: 1, dir: left, mag: 8}
    "011010010": {next: 1, dir: left, mag: 8}
    "011010011": {next: 1, dir: left, mag: 8}
    "011010100": {next: 1, dir: left, mag: 8}
    "011010101": {next: 1, dir: left, mag: 8}
    "011010110": {next: 1, dir: left, mag: 8}
    "011010111": {next: 1, dir: left, mag: 8}
    "011011000": {next: 1, dir: left, mag: 8}
    "011011001": {next: 1, dir: left, mag: 8}
    "011011010": {next: 1, dir: left, mag: 8}
    "011011011": {next: 1, dir: left, mag: 8}
    "011011100": {next: 1, dir: left, mag: 8}
    "011011101": {next: 1, dir: left, mag: 8}
    "011011110": {next: 1, dir: left, mag: 8}
    "011011111": {next: 1, dir: left, mag: 8}
    "011100000": {next: 1, dir: left, mag: 8}
    "011100001": {next: 1, dir: left, mag: 8}
    "011100010": {next: 1, dir: left, mag: 8}
    "011100011": {next: 1, dir: left, mag: 8}
    "011100100": {next: 1, dir: left, mag: 8}
    "011100101": {next: 1, dir: left, mag: 8}
    "011100110": {next: 1, dir: left, mag: 8}
    "011100111": {next: 1, dir: left, mag: 8}
    "011101000": {next: 1, dir: left, mag: 8}
    "011101001": {next: 1, dir: left, mag: 8}
    "011101010": {next: 1, dir: left, mag: 8}
    "011101011": {next: 1, dir: left, mag: 8}
    "011101100": {next: 1, dir: left, mag: 8}
    "011101101": {next: 1, dir: left, mag: 8}
    "011101110": {next: 1, dir: left, mag: 8}
    "011101111": {next: 1, dir: left, mag: 8}
    "011110000": {next: 1, dir: left, mag: 8}
    "011110001": {next: 1, dir: left, mag: 8}
    "011110010": {next: 1, dir: left, mag: 8}
    "011110011": {next: 1, dir: left, mag: 8}
    "011110100": {next: 1, dir: left, mag: 8}
    "011110101": {next: 1, dir: left, mag: 8}
    "011110110": {next: 1, dir: left, mag: 8}
    "011110111": {next: 1, dir: left, mag: 8}
    "011111000": {next: 1, dir: left, mag: 8}
    "011111001": {next: 1, dir: left, mag: 8}
    "011111010": {next: 1, dir: left, mag: 8}
    "011111011": {next: 1, dir: left, mag: 8}
    "011111100": {next: 1, dir: left, mag: 8}
    "011111101": {next: 1, dir: left, mag: 8}
    "011111110": {next: 1, dir: left, mag: 8}
    "011111111": {next: 1, dir: left, mag: 8}
    "100000000": {next: 1, dir: left, mag: 8}
    "100000001": {next: 1, dir: left, mag: 8}
    "100000010": {next: 1, dir: left, mag: 8}
    "100000011": {next: 1, dir: left, mag: 8}
    "100000100": {next: 1, dir: left, mag: 8}
    "100000101": {next: 1, dir: left, mag: 8}
    "100000110": {next: 1, dir: left, mag: 8}
    "100000111": {next: 1, dir: left, mag: 8}
    "100001000": {next: 1, dir: left, mag: 8}
    "100001001": {next: 1, dir: left, mag: 8}
    "100001010": {next: 1, dir: left, mag: 8}
    "100001011": {next: 1, dir: left, mag: 8}
    "100001100": {next: 1, dir: left, mag: 8}
    "100001101": {next: 1, dir: left, mag: 8}
    "100001110": {next: 1, dir: left, mag: 8}
    "100001111": {next: 1, dir: left, mag: 8}
    "100010000": {next: 1, dir: left, mag: 8}
    "100010001": {next: 1, dir: left, mag: 8}
    "100010010": {next: 1, dir: left, mag: 8}
    "100010011": {next: 1, dir: left, mag: 8}
    "100010100": {next: 1, dir: left, mag: 8}
    "100010101": {next: 1, dir: left, mag: 8}
    "100010110": {next: 1, dir: left, mag: 8}
    "100010111": {next: 1, dir: left, mag: 8}
    "100011000": {next: 1, dir: left, mag: 8}
    "100011001": {next: 1, dir: left, mag: 8}
    "100011010": {next: 1, dir: left, mag: 8}
    "100011011": {next: 1, dir: left, mag: 8}
    "100011100": {next: 1, dir: left, mag: 8}
    "100011101": {next: 1, dir: left, mag: 8}
    "100011110": {next: 1, dir: left, mag: 8}
    "100011111": {next: 1, dir: left, mag: 8}
    "100100000": {next: 1, dir: left, mag: 8}
    "100100001": {next: 1, dir: left, mag: 8}
    "100100010": {next: 1, dir: left, mag: 8}
    "100100011": {next: 1, dir: left, mag: 8}
    "100100100": {next: 1, dir: left, mag: 8}
    "100100101": {next: 1, dir: left, mag: 8}
    "100100110": {next: 1, dir: left, mag: 8}
    "100100111": {next: 1, dir: left, mag: 8}
    "100101000": {next: 1, dir: left, mag: 8}
    "100101001": {next: 1, dir: left, mag: 8}
    "100101010": {next: 1, dir: left, mag: 8}
    "100101011": {next: 1, dir: left, mag: 8}
    "100101100": {next: 1, dir: left, mag: 8}
    "100101101": {next: 1, dir: left, mag: 8}
    "100101110": {next: 1, dir: left, mag: 8}
    "100101111": {next: 1, dir: left, mag: 8}
    "100110000": {next: 1, dir: left, mag: 8}
    "100110001": {next: 1, dir: left, mag: 8}
    "100110010": {next: 1, dir: left, mag: 8}
    "100110011": {next: 1, dir: left, mag: 8}
    "100110100": {next: 1, dir: left, mag: 8}
    "100110101": {next: 1, dir: left, mag: 8}
    "100110110": {next: 1, dir: left, mag: 8}
    "100110111": {next: 1, dir: left, mag: 8}
    "100111000": {next: 1, dir: left, mag: 8}
    "100111001": {next: 1, dir: left, mag: 8}
    "100111010": {next: 1, dir: left, mag: 8}
    "100111011": {next: 1, dir: left, mag: 8}
    "100111100": {next: 1, dir: left, mag: 8}
    "100111101": {next: 1, dir: left, mag: 8}
    "100111110": {next: 1, dir: left, mag: 8}
    "100111111": {next: 1, dir: left, mag: 8}
    "101000000": {next: 1, dir: left, mag: 8}
    "101000001": {next: 1, dir: left, mag: 8}
    "101000010": {next: 1, dir: left, mag: 8}
    "101000011": {next: 1, dir: left, mag: 8}
    "101000100": {next: 1, dir: left, mag: 8}
    "101000101": {next: 1, dir: left, mag: 8}
    "101000110": {next: 1, dir: left, mag: 8}
    "101000111": {next: 1, dir: left, mag: 8}
    "101001000": {next: 1, dir: left, mag: 8}
    "101001001": {next: 1, dir: left, mag: 8}
    "101001010": {next: 1, dir: left, mag: 8}
    "101001011": {next: 1, dir: left, mag: 8}
    "101001100": {next: 1, dir: left, mag: 8}
    "101001101": {next: 1, dir: left, mag: 8}
    "101001110": {next: 1, dir: left, mag: 8}
    "101001111": {next: 1, dir: left, mag: 8}
    "101010000": {next: 1, dir: left, mag: 8}
    "101010001": {next: 1, dir: left, mag: 8}
    "101010010": {next: 1, dir: left, mag: 8}
    "101010011": {next: 1, dir: left, mag: 8}
    "101010100": {next: 1, dir: left, mag: 8}
    "101010101": {next: 1, dir: left, mag: 8}
    "101010110": {next: 1, dir: left, mag: 8}
    "101010111": {next: 1, dir: left, mag: 8}
    "101011000": {next: 1, dir: left, mag: 8}
    "101011001": {next: 1, dir: left, mag: 8}
    "101011010": {next: 1, dir: left, mag: 8}
    "101011011": {next: 1, dir: left, mag: 8}
    "101011100": {next: 1, dir: left, mag: 8}
    "101011101": {next: 1, dir: left, mag: 8}
    "101011110": {next: 1, dir: left, mag: 8}
    "101011111": {next: 1, dir: left, mag: 8}
    "101100000": {next: 1, dir: left, mag: 8}
    "101100001": {next: 1, dir: left, mag: 8}
    "101100010": {next: 1, dir: left, mag: 8}
    "101100011": {next: 1, dir: left, mag: 8}
    "101100100": {next: 1, dir: left, mag: 8}
    "101100101": {next: 1, dir: left, mag: 8}
    "101100110": {next: 1, dir: left, mag: 8}
    "101100111": {next: 1, dir: left, mag: 8}
    "101101000": {next: 1, dir: left, mag: 8}
    "101101001": {next: 1, dir: left, mag: 8}
    "101101010": {next: 1, dir: left, mag: 8}
    "101101011": {next: 1, dir: left, mag: 8}
    "101101100": {next: 1, dir: left, mag: 8}
    "101101101": {next: 1, dir: left, mag: 8}
    "101101110": {next: 1, dir: left, mag: 8}
    "101101111": {next: 1, dir: left, mag: 8}
    "101110000": {next: 1, dir: left, mag: 8}
    "101110001": {next: 1, dir: left, mag: 8}
    "101110010": {next: 1, dir: left, mag: 8}
    "101110011": {next: 1, dir: left, mag: 8}
    "101110100": {next: 1, dir: left, mag: 8}
    "101110101": {next: 1, dir: left, mag: 8}
    "101110110": {next: 1, dir: left, mag: 8}
    "101110111": {next: 1, dir: left, mag: 8}
    "101111000": {next: 1, dir: left, mag: 8}
    "101111001": {next: 1, dir: left, mag: 8}
    "101111010": {next: 1, dir: left, mag: 8}
    "101111011": {next: 1, dir: left, mag: 8}
    "101111100": {next: 1, dir: left, mag: 8}
    "101111101": {next: 1, dir: left, mag: 8}
    "101111110": {next: 1, dir: left, mag: 8}
    "101111111": {next: 1, dir: left, mag: 8}
    "110000000": {next: 1, dir: left, mag: 8}
    "110000001": {next: 1, dir: left, mag: 8}
    "110000010": {next: 1, dir: left, mag: 8}
    "110000011": {next: 1, dir: left, mag: 8}
    "110000100": {next: 1, dir: left, mag: 8}
    "110000101": {next: 1, dir: left, mag: 8}
    "110000110": {next: 1, dir: left, mag: 8}
    "110000111": {next: 1, dir: left, mag: 8}
    "110001000": {next: 1, dir: left, mag: 8}
    "110001001": {next: 1, dir: left, mag: 8}
    "110001010": {next: 1, dir: left, mag: 8}
    "110001011": {next: 1, dir: left, mag: 8}
    "110001100": {next: 1, dir: left, mag: 8}
    "110001101": {next: 1, dir: left, mag: 8}
    "110001110": {next: 1, dir: left, mag: 8}
    "110001111": {next: 1, dir: left, mag: 8}
    "110010000": {next: 1, dir: left, mag: 8}
    "110010001": {next: 1, dir: left, mag: 8}
    "110010010": {next: 1, dir: left, mag: 8}
    "110010011": {next: 1, dir: left, mag: 8}
    "110010100": {next: 1, dir: left, mag: 8}
    "110010101": {next: 1, dir: left, mag: 8}
    "110010110": {next: 1, dir: left, mag: 8}
    "110010111": {next: 1, dir: left, mag: 8}
    "110011000": {next: 1, dir: left, mag: 8}
    "110011001": {next: 1, dir: left, mag: 8}
    "110011010": {next: 1, dir: left, mag: 8}
    "110011011": {next: 1, dir: left, mag: 8}
    "110011100": {next: 1, dir: left, mag: 8}
    "110011101": {next: 1, dir: left, mag: 8}
    "110011110": {next: 1, dir: left, mag: 8}
    "110011111": {next: 1, dir: left, mag: 8}
    "110100000": {next: 1, dir: left, mag: 8}
    "110100001": {next: 1, dir: left, mag: 8}
    "110100010": {next: 1, dir: left, mag: 8}
    "110100011": {next: 1, dir: left, mag: 8}
    "110100100": {next: 1, dir: left, mag: 8}
    "110100101": {next: 1, dir: left, mag: 8}
    "110100110": {next: 1, dir: left, mag: 8}
    "110100111": {next: 1, dir: left, mag: 8}
    "110101000": {next: 1, dir: left, mag: 8}
    "110101001": {next: 1, dir: left, mag: 8}
    "110101010": {next: 1, dir: left, mag: 8}
    "110101011": {next: 1, dir: left, mag: 8}
    "110101100": {next: 1, dir: left, mag: 8}
    "110101101": {next: 1, dir: left, mag: 8}
    "110101110": {next: 1, dir: left, mag: 8}
    "110101111": {next: 1, dir: left, mag: 8}
    "110110000": {next: 1, dir: left, mag: 8}
    "110110001": {next: 1, dir: left, mag: 8}
    "110110010": {next: 1, dir: left, mag: 8}
    "110110011": {next: 1, dir: left, mag: 8}
    "110110100": {next: 1, dir: left, mag: 8}
    "110110101": {next: 1, dir: left, mag: 8}
    "110110110": {next: 1, dir: left, mag: 8}
    "110110111": {next: 1, dir: left, mag: 8}
    "110111000": {next: 1, dir: left, mag: 8}
    "110111001": {next: 1, dir: left, mag: 8}
    "110111010": {next: 1, dir: left, mag: 8}
    "110111011": {next: 1, dir: left, mag: 8}
    "110111100": {next: 1, dir: left, mag: 8}
    "110111101": {next: 1, dir: left, mag: 8}
    "110111110": {next: 1, dir: left, mag: 8}
    "110111111": {next: 1, dir: left, mag: 8}
    "111000000": {next: 1, dir: left, mag: 8}
    "111000001": {next: 1, dir: left, mag: 8}
    "111000010": {next: 1, dir: left, mag: 8}
    "111000011": {next: 1, dir: left, mag: 8}
    "111000100": {next: 1, dir: left, mag: 8}
    "111000101": {next: 1, dir: left, mag: 8}
    "111000110": {next: 1, dir: left, mag: 8}
    "111000111": {next: 1, dir: left, mag: 8}
    "111001000": {next: 1, dir: left, mag: 8}
    "111001001": {next: 1, dir: left, mag: 8}
    "111001010": {next: 1, dir: left, mag: 8}
    "111001011": {next: 1, dir: left, mag: 8}
    "111001100": {next: 1, dir: left, mag: 8}
    "111001101": {next: 1, dir: left, mag: 8}
    "111001110": {next: 1, dir: left, mag: 8}
    "111001111": {next: 1, dir: left, mag: 8}
    "111010000": {next: 1, dir: left, mag: 8}
    "111010001": {next: 1, dir: left, mag: 8}
    "111010010": {next: 1, dir: left, mag: 8}
    "111010011": {next: 1, dir: left, mag: 8}
    "111010100": {next: 1, dir: left, mag: 8}
    "111010101": {next: 1, dir: left, mag: 8}
    "111010110": {next: 1, dir: left, mag: 8}
    "111010111": {next: 1, dir: left, mag: 8}
    "111011000": {next: 1, dir: left, mag: 8}
    "111011001": {next: 1, dir: left, mag: 8}
    "111011010": {next: 1, dir: left, mag: 8}
    "111011011": {next: 1, dir: left, mag: 8}
    "111011100": {next: 1, dir: left, mag: 8}
    "111011101": {next: 1, dir: left, mag: 8}
    "111011110": {next: 1, dir: left, mag: 8}
    "111011111": {next: 1, dir: left, mag: 8}
    "111100000": {next: 1, dir: left, mag: 8}
    "111100001": {next: 1, dir: left, mag: 8}
    "111100010": {next: 1, dir: left, mag: 8}
    "111100011": {next: 1, dir: left, mag: 8}
    "111100100": {next: 1, dir: left, mag: 8}
    "111100101": {next: 1, dir: left, mag: 8}
    "111100110": {next: 1, dir: left, mag: 8}
    "111100111": {next: 1, dir: left, mag: 8}
    "111101000": {next: 1, dir: left, mag: 8}
    "111101001": {next: 1, dir: left, mag: 8}
    "111101010": {next: 1, dir: left, mag: 8}
    "111101011": {next: 1, dir: left, mag: 8}
    "111101100": {next: 1, dir: left, mag: 8}
    "111101101": {next: 1, dir: left, mag: 8}
    "111101110": {next: 1, dir: left, mag: 8}
    "111101111": {next: 1, dir: left, mag: 8}
    "111110000": {next: 1, dir: left, mag: 8}
    "111110001": {next: 1, dir: left, mag: 8}
    "111110010": {next: 1, dir: left, mag: 8}
    "111110011": {next: 1, dir: left, mag: 8}
    "111110100": {next: 1, dir: left, mag: 8}
    "111110101": {next: 1, dir: left, mag: 8}
    "111110110": {next: 1, dir: left, mag: 8}
    "111110111": {next: 1, dir: left, mag: 8}
    "111111000": {next: 1, dir: left, mag: 8}
    "111111001": {next: 1, dir: left, mag: 8}
    "111111010": {next: 1, dir: left, mag: 8}
    "111111011": {next: 1, dir: left, mag: 8}
    "111111100": {next: 1, dir: left, mag: 8}
    "111111101": {next: 1, dir: left, mag: 8}
    "111111110": {next: 1, dir: left, mag: 8}
    "111111111": {next: 1, dir: left, mag: 8}
  2:
    "000000000": {next: 1, dir: forward, mag: 15}
    "000000001": {next: 1, dir: forward, mag: 15}
    "000000010": {next: 1, dir: forward, mag: 15}
    "000000011": {next: 1, dir: forward, mag: 15}
    "000000100": {next: 1, dir: forward, mag: 15}
    "000000101": {next: 1, dir: forward, mag: 15}
    "000000110": {next: 1, dir: forward, mag: 15}
    "000000111": {next: 1, dir: forward, mag: 15}
    "000001000": {next: 1, dir: forward, mag: 15}
    "000001001": {next: 1, dir: forward, mag: 15}
    "000001010": {next: 1, dir: forward, mag: 15}
    "000001011": {next: 1, dir: forward, mag: 15}
    "000001100": {next: 1, dir: forward, mag: 15}
    "000001101": {next: 1, dir: forward, mag: 15}
    "000001110": {next: 1, dir: forward, mag: 15}
    "000001111": {next: 1, dir: forward, mag: 15}
    "000010000": {next: 0, dir: forward, mag: 2, valid: false}
    "000010001": {next: 0, dir: forward, mag: 2, valid: false}
    "000010010": {next: 0, dir: forward, mag: 2, valid: false}
    "000010011": {next: 0, dir: forward, mag: 2, valid: false}
    "000010100": {next: 0, dir: forward, mag: 2, valid: false}
    "000010101": {next: 0, dir: forward, mag: 2, valid: false}
    "000010110": {next: 0, dir: forward, mag: 2, valid: false}
    "000010111": {next: 0, dir: forward, mag: 2, valid: false}
    "000011000": {next: 0, dir: forward, mag: 2, valid: false}
    "000011001": {next: 0, dir: forward, mag: 2, valid: false}
    "000011010": {next: 0, dir: forward, mag: 2, valid: false}
    "000011011": {next: 0, dir: forward, mag: 2, valid: false}
    "000011100": {next: 0, dir: forward, mag: 2, valid: false}
    "000011101": {next: 0, dir: forward, mag: 2, valid: false}
    "000011110": {next: 0, dir: forward, mag: 2, valid: false}
    "000011111": {next: 0, dir: forward, mag: 2, valid: false}
    "000100000": {next: 1, dir: forward, mag: 15}
    "000100001": {next: 1, dir: forward, mag: 15}
    "000100010": {next: 1, dir: forward, mag: 15}
    "000100011": {next: 1, dir: forward, mag: 15}
    "000100100": {next: 1, dir: forward, mag: 15}
    "000100101": {next: 1, dir: forward, mag: 15}
    "000100110": {next: 1, dir: forward, mag: 15}
    "000100111": {next: 1, dir: forward, mag: 15}
    "000101000": {next: 1, dir: forward, mag: 15}
    "000101001": {next: 1, dir: forward, mag: 15}
    "000101010": {next: 1, dir: forward, mag: 15}
    "000101011": {next: 1, dir: forward, mag: 15}
    "000101100": {next: 1, dir: forward, mag: 15}
    "000101101": {next: 1, dir: forward, mag: 15}
    "000101110": {next: 1, dir: forward, mag: 15}
    "000101111": {next: 1, dir: forward, mag: 15}
    "000110000": {next: 0, dir: forward, mag: 2, valid: false}
    "000110001": {next: 0, dir: forward, mag: 2, valid: false}
    "000110010": {next: 0, dir: forward, mag: 2, valid: false}
    "000110011": {next: 0, dir: forward, mag: 2, valid: false}
    "000110100": {next: 0, dir: forward, mag: 2, valid: false}
    "000110101": {next: 0, dir: forward, mag: 2, valid: false}
    "000110110": {next: 0, dir: forward, mag: 2, valid: false}
    "000110111": {next: 0, dir: forward, mag: 2, valid: false}
    "000111000": {next: 0, dir: forward, mag: 2, valid: false}
    "000111001": {next: 0, dir: forward, mag: 2, valid: false}
    "000111010": {next: 0, dir: forward, mag: 2, valid: false}
    "000111011": {next: 0, dir: forward, mag: 2, valid: false}
    "000111100": {next: 0, dir: forward, mag: 2, valid: false}
    "000111101": {next: 0, dir: forward, mag: 2, valid: false}
    "000111110": {next: 0, dir: forward, mag: 2, valid: false}
    "000111111": {next: 0, dir: forward, mag: 2, valid: false}
    "001000000": {next: 1, dir: forward, mag: 15}
    "001000001": {next: 1, dir: forward, mag: 15}
    "001000010": {next: 1, dir: forward, mag: 15}
    "001000011": {next: 1, dir: forward, mag: 15}
    "001000100": {next: 1, dir: forward, mag: 15}
    "001000101": {next: 1, dir: forward, mag: 15}
    "001000110": {next: 1, dir: forward, mag: 15}
    "001000111": {next: 1, dir: forward, mag: 15}
    "001001000": {next: 1, dir: forward, mag: 15}
    "001001001": {next: 1, dir: forward, mag: 15}
    "001001010": {next: 1, dir: forward, mag: 15}
    "001001011": {next: 1, dir: forward, mag: 15}
    "001001100": {next: 1, dir: forward, mag: 15}
    "001001101": {next: 1, dir: forward, mag: 15}
    "001001110": {next: 1, dir: forward, mag: 15}
    "001001111": {next: 1, dir: forward, mag: 15}
    "001010000": {next: 0, dir: forward, mag: 2, valid: false}
    "001010001": {next: 0, dir: forward, mag: 2, valid: false}
    "001010010": {next: 0, dir: forward, mag: 2, valid: false}
    "001010011": {next: 0, dir: forward, mag: 2, valid: false}
    "001010100": {next: 0, dir: forward, mag: 2, valid: false}
    "001010101": {next: 0, dir: forward, mag: 2, valid: false}
    "001010110": {next: 0, dir: forward, mag: 2, valid: false}
    "001010111": {next: 0, dir: forward, mag: 2, valid: false}
    "001011000": {next: 0, dir: forward, mag: 2, valid: false}
    "001011001": {next: 0, dir: forward, mag: 2, valid: false}
    "001011010": {next: 0, dir: forward, mag: 2, valid: false}
    "001011011": {next: 0, dir: forward, mag: 2, valid: false}
    "001011100": {next: 0, dir: forward, mag: 2, valid: false}
    "001011101": {next: 0, dir: forward, mag: 2, valid: false}
    "001011110": {next: 0, dir: forward, mag: 2, valid: false}
    "001011111": {next: 0, dir: forward, mag: 2, valid: false}
    "001100000": {next: 1, dir: forward, mag: 15}
    "001100001": {next: 1, dir: forward, mag: 15}
    "001100010": {next: 1, dir: forward, mag: 15}
    "001100011": {next: 1, dir: forward, mag: 15}
    "001100100": {next: 1, dir: forward, mag: 15}
    "001100101": {next: 1, dir: forward, mag: 15}
    "001100110": {next: 1, dir: forward, mag: 15}
    "001100111": {next: 1, dir: forward, mag: 15}
    "001101000": {next: 1, dir: forward, mag: 15}
    "001101001": {next: 1, dir: forward, mag: 15}
    "001101010": {next: 1, dir: forward, mag: 15}
    "001101011": {next: 1, dir: forward, mag: 15}
    "001101100": {next: 1, dir: forward, mag: 15}
    "001101101": {next: 1, dir: forward, mag: 15}
    "001101110": {next: 1, dir: forward, mag: 15}
    "001101111": {next: 1, dir: forward, mag: 15}
    "001110000": {next: 0, dir: forward, mag: 2, valid: false}
    "001110001": {next: 0, dir: forward, mag: 2, valid: false}
    "001110010": {next: 0, dir: forward, mag: 2, valid: false}
    "001110011": {next: 0, dir: forward, mag: 2, valid: false}
    "001110100": {next: 0, dir: forward, mag: 2, valid: false}
    "001110101": {next: 0, dir: forward, mag: 2, valid: false}
    "001110110": {next: 0, dir: forward, mag: 2, valid: false}
    "001110111": {next: 0, dir: forward, mag: 2, valid: false}
    "001111000": {next: 0, dir: forward, mag: 2, valid: false}
    "001111001": {next: 0, dir: forward, mag: 2, valid: false}
    "001111010": {next: 0, dir: forward, mag: 2, valid: false}
    "001111011": {next: 0, dir: forward, mag: 2, valid: false}
    "001111100": {next: 0, dir: forward, mag: 2, valid: false}
    "001111101": {next: 0, dir: forward, mag: 2, valid: false}
    "001111110": {next: 0, dir: forward, mag: 2, valid: false}
    "001111111": {next: 0, dir: forward, mag: 2, valid: false}
    "010000000": {next: 2, dir: left, mag: 5}
    "010000001": {next: 2, dir: left, mag: 5}
    "010000010": {next: 2, dir: left, mag: 5}
    "010000011": {next: 2, dir: left, mag: 5}
    "010000100": {next: 2, dir: left, mag: 5}
    "010000101": {next: 2, dir: left, mag: 5}
    "010000110": {next: 2, dir: left, mag: 5}
    "010000111": {next: 2, dir: left, mag: 5}
    "010001000": {next: 2, dir: left, mag: 5}
    "010001001": {next: 2, dir: left, mag: 5}
    "010001010": {next: 2, dir: left, mag: 5}
    "010001011": {next: 2, dir: left, mag: 5}
    "010001100": {next: 2, dir: left, mag: 5}
    "010001101": {next: 2, dir: left, mag: 5}
    "010001110": {next: 2, dir: left, mag: 5}
    "010001111": {next: 2, dir: left, mag: 5}
    "010010000": {next: 2, dir: left, mag: 5}
    "010010001": {next: 2, dir: left, mag: 5}
    "010010010": {next: 2, dir: left, mag: 5}
    "010010011": {next: 2, dir: left, mag: 5}
    "010010100": {next: 2, dir: left, mag: 5}
    "010010101": {next: 2, dir: left, mag: 5}
    "010010110": {next: 2, dir: left, mag: 5}
    "010010111": {next: 2, dir: left, mag: 5}
    "010011000": {next: 2, dir: left, mag: 5}
    "010011001": {next: 2, dir: left, mag: 5}
    "010011010": {next: 2, dir: left, mag: 5}
    "010011011": {next: 2, dir: left, mag: 5}
    "010011100": {next: 2, dir: left, mag: 5}
    "010011101": {next: 2, dir: left, mag: 5}
    "010011110": {next: 2, dir: left, mag: 5}
    "010011111": {next: 2, dir: left, mag: 5}
    "010100000": {next: 2, dir: left, mag: 5}
    "010100001": {next: 2, dir: left, mag: 5}
    "010100010": {next: 2, dir: left, mag: 5}
    "010100011": {next: 2, dir: left, mag: 5}
    "010100100": {next: 2, dir: left, mag: 5}
    "010100101": {next: 2, dir: left, mag: 5}
    "010100110": {next: 2, dir: left, mag: 5}
    "010100111": {next: 2, dir: left, mag: 5}
    "010101000": {next: 2, dir: left, mag: 5}
    "010101001": {next: 2, dir: left, mag: 5}
    "010101010": {next: 2, dir: left, mag: 5}
    "010101011": {next: 2, dir: left, mag: 5}
    "010101100": {next: 2, dir: left, mag: 5}
    "010101101": {next: 2, dir: left, mag: 5}
    "010101110": {next: 2, dir: left, mag: 5}
    "010101111": {next: 2, dir: left, mag: 5}
    "010110000": {next: 2, dir: left, mag: 5}
    "010110001": {next: 2, dir: left, mag: 5}
    "010110010": {next: 2, dir: left, mag: 5}
    "010110011": {next: 2, dir: left, mag: 5}
    "010110100": {next: 2, dir: left, mag: 5}
    "010110101": {next: 2, dir: left, mag: 5}
    "010110110": {next: 2, dir: left, mag: 5}
    "010110111": {next: 2, dir: left, mag: 5}
    "010111000": {next: 2, dir: left, mag: 5}
    "010111001": {next: 2, dir: left, mag: 5}
    "010111010": {next: 2, dir: left, mag: 5}
    "010111011": {next: 2, dir: left, mag: 5}
    "010111100": {next: 2, dir: left, mag: 5}
    "010111101": {next: 2, dir: left, mag: 5}
    "010111110": {next: 2, dir: left, mag: 5}
    "010111111": {next: 2, dir: left, mag: 5}
    "011000000": {next: 2, dir: left, mag: 5}
    "011000001": {next: 2, dir: left, mag: 5}
    "011000010": {next: 2, dir: left, mag: 5}
    "011000011": {next: 2, dir: left, mag: 5}
    "011000100": {next: 2, dir: left, mag: 5}
    "011000101": {next: 2, dir: left, mag: 5}
    "011000110": {next: 2, dir: left, mag: 5}
    "011000111": {next: 2, dir: left, mag: 5}
    "011001000": {next: 2, dir: left, mag: 5}
    "011001001": {next: 2, dir: left, mag: 5}
    "011001010": {next: 2, dir: left, mag: 5}
    "011001011": {next: 2, dir: left, mag: 5}
    "011001100": {next: 2, dir: left, mag: 5}
    "011001101": {next: 2, dir: left, mag: 5}
    "011001110": {next: 2, dir: left, mag: 5}
    "011001111": {next: 2, dir: left, mag: 5}
    "011010000": {next: 2, dir: left, mag: 5}
    "011010001": {next: 2, dir: left, mag: 5}
    "011010010": {next: 2, dir: left, mag: 5}
    "011010011": {next: 2, dir: left, mag: 5}
    "011010100": {next: 2, dir: left, mag: 5}
    "011010101": {next: 2, dir: left, mag: 5}
    "011010110": {next: 2, dir: left, mag: 5}
    "011010111": {next: 2, dir: left, mag: 5}
    "011011000": {next: 2, dir: left, mag: 5}
    "011011001": {next: 2, dir: left, mag: 5}
    "011011010": {next: 2, dir: left, mag: 5}
    "011011011": {next: 2, dir: left, mag: 5}
    "011011100": {next: 2, dir: left, mag: 5}
    "011011101": {next: 2, dir: left, mag: 5}
    "011011110": {next: 2, dir: left, mag: 5}
    "011011111": {next: 2, dir: left, mag: 5}
    "011100000": {next: 2, dir: left, mag: 5}
    "011100001": {next: 2, dir: left, mag: 5}
    "011100010": {next: 2, dir: left, mag: 5}
    "011100011": {next: 2, dir: left, mag: 5}
    "011100100": {next: 2, dir: left, mag: 5}
    "011100101": {next: 2, dir: left, mag: 5}
    "011100110": {next: 2, dir: left, mag: 5}
    "011100111": {next: 2, dir: left, mag: 5}
    "011101000": {next: 2, dir: left, mag: 5}
    "011101001": {next: 2, dir: left, mag: 5}
    "011101010": {next: 2, dir: left, mag: 5}
    "011101011": {next: 2, dir: left, mag: 5}
    "011101100": {next: 2, dir: left, mag: 5}
    "011101101": {next: 2, dir: left, mag: 5}
    "011101110": {next: 2, dir: left, mag: 5}
    "011101111": {next: 2, dir: left, mag: 5}
    "011110000": {next: 2, dir: left, mag: 5}
    "011110001": {next: 2, dir: left, mag: 5}
    "011110010": {next: 2, dir: left, mag: 5}
    "011110011": {next: 2, dir: left, mag: 5}
    "011110100": {next: 2, dir: left, mag: 5}
    "011110101": {next: 2, dir: left, mag: 5}
    "011110110": {next: 2, dir: left, mag: 5}
    "011110111": {next: 2, dir: left, mag: 5}
    "011111000": {next: 2, dir: left, mag: 5}
    "011111001": {next: 2, dir: left, mag: 5}
    "011111010": {next: 2, dir: left, mag: 5}
    "011111011": {next: 2, dir: left, mag: 5}
    "011111100": {next: 2, dir: left, mag: 5}
    "011111101": {next: 2, dir: left, mag: 5}
    "011111110": {next: 2, dir: left, mag: 5}
    "011111111": {next: 2, dir: left, mag: 5}
    "100000000": {next: 2, dir: left, mag: 5}
    "100000001": {next: 2, dir: left, mag: 5}
    "100000010": {next: 2, dir: left, mag: 5}
    "100000011": {next: 2, dir: left, mag: 5}
    "100000100": {next: 2, dir: left, mag: 5}
    "100000101": {next: 2, dir: left, mag: 5}
    "100000110": {next: 2, dir: left, mag: 5}
    "100000111": {next: 2, dir: left, mag: 5}
    "100001000": {next: 2, dir: left, mag: 5}
    "100001001": {next: 2, dir: left, mag: 5}
    "100001010": {next: 2, dir: left, mag: 5}
    "100001011": {next: 2, dir: left, mag: 5}
    "100001100": {next: 2, dir: left, mag: 5}
    "100001101": {next: 2, dir: left, mag: 5}
    "100001110": {next: 2, dir: left, mag: 5}
    "100001111": {next: 2, dir: left, mag: 5}
    "100010000": {next: 2, dir: left, mag: 5}
    "100010001": {next: 2, dir: left, mag: 5}
    "100010010": {next: 2, dir: left, mag: 5}
    "100010011": {next: 2, dir: left, mag: 5}
    "100010100": {next: 2, dir: left, mag: 5}
    "100010101": {next: 2, dir: left, mag: 5}
    "100010110": {next: 2, dir: left, mag: 5}
    "100010111": {next: 2, dir: left, mag: 5}
    "100011000": {next: 2, dir: left, mag: 5}
    "100011001": {next: 2, dir: left, mag: 5}
    "100011010": {next: 2, dir: left, mag: 5}
    "100011011": {next: 2, dir: left, mag: 5}
    "100011100": {next: 2, dir: left, mag: 5}
    "100011101": {next: 2, dir: left, mag: 5}
    "100011110": {next: 2, dir: left, mag: 5}
    "100011111": {next: 2, dir: left, mag: 5}
    "100100000": {next: 2, dir: left, mag: 5}
    "100100001": {next: 2, dir: left, mag: 5}
    "100100010": {next: 2, dir: left, mag: 5}
    "100100011": {next: 2, dir: left, mag: 5}
    "100100100": {next: 2, dir: left, mag: 5}
    "100100101": {next: 2, dir: left, mag: 5}
    "100100110": {next: 2, dir: left, mag: 5}
    "100100111": {next: 2, dir: left, mag: 5}
    "100101000": {next: 2, dir: left, mag: 5}
    "100101001": {next: 2, dir: left, mag: 5}
    "100101010": {next: 2, dir: left, mag: 5}
    "100101011": {next: 2, dir: left, mag: 5}
    "100101100": {next: 2, dir: left, mag: 5}
    "100101101": {next: 2, dir: left, mag: 5}
    "100101110": {next: 2, dir: left, mag: 5}
    "100101111": {next: 2, dir: left, mag: 5}
    "100110000": {next: 2, dir: left, mag: 5}
    "100110001": {next: 2, dir: left, mag: 5}
    "100110010": {next: 2, dir: left, mag: 5}
    "100110011": {next: 2, dir: left, mag: 5}
    "100110100": {next: 2, dir: left, mag: 5}
    "100110101": {next: 2, dir: left, mag: 5}
    "100110110": {next: 2, dir: left, mag: 5}
    "100110111": {next: 2, dir: left, mag: 5}
    "100111000": {next: 2, dir: left, mag: 5}
    "100111001": {next: 2, dir: left, mag: 5}
    "100111010": {next: 2, dir: left, mag: 5}
    "100111011": {next: 2, dir: left, mag: 5}
    "100111100": {next: 2, dir: left, mag: 5}
    "100111101": {next: 2, dir: left, mag: 5}
    "100111110": {next: 2, dir: left, mag: 5}
    "100111111": {next: 2, dir: left, mag: 5}
    "101000000": {next: 2, dir: left, mag: 5}
    "101000001": {next: 2, dir: left, mag: 5}
    "101000010": {next: 2, dir: left, mag: 5}
    "101000011": {next: 2, dir: left, mag: 5}
    "101000100": {next: 2, dir: left, mag: 5}
    "101000101": {next: 2, dir: left, mag: 5}
    "101000110": {next: 2, dir: left, mag: 5}
    "101000111": {next: 2, dir: left, mag: 5}
    "101001000": {next: 2, dir: left, mag: 5}
    "101001001": {next: 2, dir: left, mag: 5}
    "101001010": {next: 2, dir: left, mag: 5}
    "101001011": {next: 2, dir: left, mag: 5}
    "101001100": {next: 2, dir: left, mag: 5}
    "101001101": {next: 2, dir: left, mag: 5}
    "101001110": {next: 2, dir: left, mag: 5}
    "101001111": {next: 2, dir: left, mag: 5}
    "101010000": {next: 2, dir: left, mag: 5}
    "101010001": {next: 2, dir: left, mag: 5}
    "101010010": {next: 2, dir: left, mag: 5}
    "101010011": {next: 2, dir: left, mag: 5}
    "101010100": {next: 2, dir: left, mag: 5}
    "101010101": {next: 2, dir: left, mag: 5}
    "101010110": {next: 2, dir: left, mag: 5}
    "101010111": {next: 2, dir: left, mag: 5}
    "101011000": {next: 2, dir: left, mag: 5}
    "101011001": {next: 2, dir: left, mag: 5}
    "101011010": {next: 2, dir: left, mag: 5}
    "101011011": {next: 2, dir: left, mag: 5}
    "101011100": {next: 2, dir: left, mag: 5}
    "101011101": {next: 2, dir: left, mag: 5}
    "101011110": {next: 2, dir: left, mag: 5}
    "101011111": {next: 2, dir: left, mag: 5}
    "101100000": {next: 2, dir: left, mag: 5}
    "101100001": {next: 2, dir: left, mag: 5}
    "101100010": {next: 2, dir: left, mag: 5}
    "101100011": {next: 2, dir: left, mag: 5}
    "101100100": {next: 2, dir: left, mag: 5}
    "101100101": {next: 2, dir: left, mag: 5}
    "101100110": {next: 2, dir: left, mag: 5}
    "101100111": {next: 2, dir: left, mag: 5}
    "101101000": {next: 2, dir: left, mag: 5}
    "101101001": {next: 2, dir: left, mag: 5}
    "101101010": {next: 2, dir: left, mag: 5}
    "101101011": {next: 2, dir: left, mag: 5}
    "101101100": {next: 2, dir: left, mag: 5}
    "101101101": {next: 2, dir: left, mag: 5}
    "101101110": {next: 2, dir: left, mag: 5}
    "101101111": {next: 2, dir: left, mag: 5}
    "101110000": {next: 2, dir: left, mag: 5}
    "101110001": {next: 2, dir: left, mag: 5}
    "101110010": {next: 2, dir: left, mag: 5}
    "101110011": {next: 2, dir: left, mag: 5}
    "101110100": {next: 2, dir: left, mag: 5}
    "101110101": {next: 2, dir: left, mag: 5}
    "101110110": {next: 2, dir: left, mag: 5}
    "101110111": {next: 2, dir: left, mag: 5}
    "101111000": {next: 2, dir: left, mag: 5}
    "101111001": {next: 2, dir: left, mag: 5}
    "101111010": {next: 2, dir: left, mag: 5}
    "101111011": {next: 2, dir: left, mag: 5}
    "101111100": {next: 2, dir: left, mag: 5}
    "101111101": {next: 2, dir: left, mag: 5}
    "101111110": {next: 2, dir: left, mag: 5}
    "101111111": {next: 2, dir: left, mag: 5}
    "110000000": {next: 2, dir: left, mag: 5}
    "110000001": {next: 2, dir: left, mag: 5}
    "110000010": {next: 2, dir: left, mag: 5}
    "110000011": {next: 2, dir: left, mag: 5}
    "110000100": {next: 2, dir: left, mag: 5}
    "110000101": {next: 2, dir: left, mag: 5}
    "110000110": {next: 2, dir: left, mag: 5}
    "110000111": {next: 2, dir: left, mag: 5}
    "110001000": {next: 2, dir: left, mag: 5}
    "110001001": {next: 2, dir: left, mag: 5}
    "110001010": {next: 2, dir: left, mag: 5}
    "110001011": {next: 2, dir: left, mag: 5}
    "110001100": {next: 2, dir: left, mag: 5}
    "110001101": {next: 2, dir: left, mag: 5}
    "110001110": {next: 2, dir: left, mag: 5}
    "110001111": {next: 2, dir: left, mag: 5}
    "110010000": {next: 2, dir: left, mag: 5}
    "110010001": {next: 2, dir: left, mag: 5}
    "110010010": {next: 2, dir: left, mag: 5}
    "110010011": {next: 2, dir: left, mag: 5}
    "110010100": {next: 2, dir: left, mag: 5}
    "110010101": {next: 2, dir: left, mag: 5}
    "110010110": {next: 2, dir: left, mag: 5}
    "110010111": {next: 2, dir: left, mag: 5}
    "110011000": {next: 2, dir: left, mag: 5}
    "110011001": {next: 2, dir: left, mag: 5}
    "110011010": {next: 2, dir: left, mag: 5}
    "110011011": {next: 2, dir: left, mag: 5}
    "110011100": {next: 2, dir: left, mag: 5}
    "110011101": {next: 2, dir: left, mag: 5}
    "110011110": {next: 2, dir: left, mag: 5}
    "110011111": {next: 2, dir: left, mag: 5}
    "110100000": {next: 2, dir: left, mag: 5}
    "110100001": {next: 2, dir: left, mag: 5}
    "110100010": {next: 2, dir: left, mag: 5}
    "110100011": {next: 2, dir: left, mag: 5}
    "110100100": {next: 2, dir: left, mag: 5}
    "110100101": {next: 2, dir: left, mag: 5}
    "110100110": {next: 2, dir: left, mag: 5}
    "110100111": {next: 2, dir: left, mag: 5}
    "110101000": {next: 2, dir: left, mag: 5}
    "110101001": {next: 2, dir: left, mag: 5}
    "110101010": {next: 2, dir: left, mag: 5}
    "110101011": {next: 2, dir: left, mag: 5}
    "110101100": {next: 2, dir: left, mag: 5}
    "110101101": {next: 2, dir: left, mag: 5}
    "110101110": {next: 2, dir: left, mag: 5}
    "110101111": {next: 2, dir: left, mag: 5}
    "110110000": {next: 2, dir: left, mag: 5}
    "110110001": {next: 2, dir: left, mag: 5}
    "110110010": {next: 2, dir: left, mag: 5}
    "110110011": {next: 2, dir: left, mag: 5}
    "110110100": {next: 2, dir: left, mag: 5}
    "110110101": {next: 2, dir: left, mag: 5}
    "110110110": {next: 2, dir: left, mag: 5}
    "110110111": {next: 2, dir: left, mag: 5}
    "110111000": {next: 2, dir: left, mag: 5}
    "110111001": {next: 2, dir: left, mag: 5}
    "110111010": {next: 2, dir: left, mag: 5}
    "110111011": {next: 2, dir: left, mag: 5}
    "110111100": {next: 2, dir: left, mag: 5}
    "110111101": {next: 2, dir: left, mag: 5}
    "110111110": {next: 2, dir: left, mag: 5}
    "110111111": {next: 2, dir: left, mag: 5}
    "111000000": {next: 2, dir: left, mag: 5}
    "111000001": {next: 2, dir: left, mag: 5}
    "111000010": {next: 2, dir: left, mag: 5}
    "111000011": {next: 2, dir: left, mag: 5}
    "111000100": {next: 2, dir: left, mag: 5}
    "111000101": {next: 2, dir: left, mag: 5}
    "111000110": {next: 2, dir: left, mag: 5}
    "111000111": {next: 2, dir: left, mag: 5}
    "111001000": {next: 2, dir: left, mag: 5}
    "111001001": {next: 2, dir: left, mag: 5}
    "111001010": {next: 2, dir: left, mag: 5}
    "111001011": {next: 2, dir: left, mag: 5}
    "111001100": {next: 2, dir: left, mag: 5}
    "111001101": {next: 2, dir: left, mag: 5}
    "111001110": {next: 2, dir: left, mag: 5}
    "111001111": {next: 2, dir: left, mag: 5}
    "111010000": {next: 2, dir: left, mag: 5}
    "111010001": {next: 2, dir: left, mag: 5}
    "111010010": {next: 2, dir: left, mag: 5}
    "111010011": {next: 2, dir: left, mag: 5}
    "111010100": {next: 2, dir: left, mag: 5}
    "111010101": {next: 2, dir: left, mag: 5}
    "111010110": {next: 2, dir: left, mag: 5}
    "111010111": {next: 2, dir: left, mag: 5}
    "111011000": {next: 2, dir: left, mag: 5}
    "111011001": {next: 2, dir: left, mag: 5}
    "111011010": {next: 2, dir: left, mag: 5}
    "111011011": {next: 2, dir: left, mag: 5}
    "111011100": {next: 2, dir: left, mag: 5}
    "111011101": {next: 2, dir: left, mag: 5}
    "111011110": {next: 2, dir: left, mag: 5}
    "111011111": {next: 2, dir: left, mag: 5}
    "111100000": {next: 2, dir: left, mag: 5}
    "111100001": {next: 2, dir: left, mag: 5}
    "111100010": {next: 2, dir: left, mag: 5}
    "111100011": {next: 2, dir: left, mag: 5}
    "111100100": {next: 2, dir: left, mag: 5}
    "111100101": {next: 2, dir: left, mag: 5}
    "111100110": {next: 2, dir: left, mag: 5}
    "111100111": {next: 2, dir: left, mag: 5}
    "111101000": {next: 2, dir: left, mag: 5}
    "111101001": {next: 2, dir: left, mag: 5}
    "111101010": {next: 2, dir: left, mag: 5}
    "111101011": {next: 2, dir: left, mag: 5}
    "111101100": {next: 2, dir: left, mag: 5}
    "111101101": {next: 2, dir: left, mag: 5}
    "111101110": {next: 2, dir: left, mag: 5}
    "111101111": {next: 2, dir: left, mag: 5}
    "111110000": {next: 2, dir: left, mag: 5}
    "111110001": {next: 2, dir: left, mag: 5}
    "111110010": {next: 2, dir: left, mag: 5}
    "111110011": {next: 2, dir: left, mag: 5}
    "111110100": {next: 2, dir: left, mag: 5}
    "111110101": {next: 2, dir: left, mag: 5}
    "111110110": {next: 2, dir: left, mag: 5}
    "111110111": {next: 2, dir: left, mag: 5}
    "111111000": {next: 2, dir: left, mag: 5}
    "111111001": {next: 2, dir: left, mag: 5}
    "111111010": {next: 2, dir: left, mag: 5}
    "111111011": {next: 2, dir: left, mag: 5}
    "111111100": {next: 2, dir: left, mag: 5}
    "111111101": {next: 2, dir: left, mag: 5}
    "111111110": {next: 2, dir: left, mag: 5}
    "111111111": {next: 2, dir: left, mag: 5}
  3:
    "000000000": {next: 4, dir: left, mag: 12}
    "000000001": {next: 4, dir: left, mag: 12}
    "000000010": {next: 4, dir: left, mag: 12}
    "000000011": {next: 4, dir: left, mag: 12}
    "000000100": {next: 4, dir: left, mag: 12}
    "000000101": {next: 4, dir: left, mag: 12}
    "000000110": {next: 4, dir: left, mag: 12}
    "000000111": {next: 4, dir: left, mag: 12}
    "000001000": {next: 4, dir: left, mag: 12}
    "000001001": {next: 4, dir: left, mag: 12}
    "000001010": {next: 4, dir: left, mag: 12}
    "000001011": {next: 4, dir: left, mag: 12}
    "000001100": {next: 4, dir: left, mag: 12}
    "000001101": {next: 4, dir: left, mag: 12}
    "000001110": {next: 4, dir: left, mag: 12}
    "000001111": {next: 4, dir: left, mag: 12}
    "000010000": {next: 0, dir: forward, mag: 2, valid: false}
    "000010001": {next: 0, dir: forward, mag: 2, valid: false}
    "000010010": {next: 0, dir: forward, mag: 2, valid: false}
    "000010011": {next: 0, dir: forward, mag: 2, valid: false}
    "000010100": {next: 0, dir: forward, mag: 2, valid: false}
    "000010101": {next: 0, dir: forward, mag: 2, valid: false}
    "000010110": {next: 0, dir: forward, mag: 2, valid: false}
    "000010111": {next: 0, dir: forward, mag: 2, valid: false}
    "000011000": {next: 0, dir: forward, mag: 2, valid: false}
    "000011001": {next: 0, dir: forward, mag: 2, valid: false}
    "000011010": {next: 0, dir: forward, mag: 2, valid: false}
    "000011011": {next: 0, dir: forward, mag: 2, valid: false}
    "000011100": {next: 0, dir: forward, mag: 2, valid: false}
    "000011101": {next: 0, dir: forward, mag: 2, valid: false}
    "000011110": {next: 0, dir: forward, mag: 2, valid: false}
    "000011111": {next: 0, dir: forward, mag: 2, valid: false}
    "000100000": {next: 3, dir: forward, mag: 15}
    "000100001": {next: 3, dir: forward, mag: 15}
    "000100010": {next: 3, dir: forward, mag: 15}
    "000100011": {next: 3, dir: forward, mag: 15}
    "000100100": {next: 3, dir: forward, mag: 15}
    "000100101": {next: 3, dir: forward, mag: 15}
    "000100110": {next: 3, dir: forward, mag: 15}
    "000100111": {next: 3, dir: forward, mag: 15}
    "000101000": {next: 3, dir: forward, mag: 15}
    "000101001": {next: 3, dir: forward, mag: 15}
    "000101010": {next: 3, dir: forward, mag: 15}
    "000101011": {next: 3, dir: forward, mag: 15}
    "000101100": {next: 3, dir: forward, mag: 15}
    "000101101": {next: 3, dir: forward, mag: 15}
    "000101110": {next: 3, dir: forward, mag: 15}
    "000101111": {next: 3, dir: forward, mag: 15}
    "000110000": {next: 0, dir: forward, mag: 2, valid: false}
    "000110001": {next: 0, dir: forward, mag: 2, valid: false}
    "000110010": {next: 0, dir: forward, mag: 2, valid: false}
    "000110011": {next: 0, dir: forward, mag: 2, valid: false}
    "000110100": {next: 0, dir: forward, mag: 2, valid: false}
    "000110101": {next: 0, dir: forward, mag: 2, valid: false}
    "000110110": {next: 0, dir: forward, mag: 2, valid: false}
    "000110111": {next: 0, dir: forward, mag: 2, valid: false}
    "000111000": {next: 0, dir: forward, mag: 2, valid: false}
    "000111001": {next: 0, dir: forward, mag: 2, valid: false}
    "000111010": {next: 0, dir: forward, mag: 2, valid: false}
    "000111011": {next: 0, dir: forward, mag: 2, valid: false}
    "000111100": {next: 0, dir: forward, mag: 2, valid: false}
    "000111101": {next: 0, dir: forward, mag: 2, valid: false}
    "000111110": {next: 0, dir: forward, mag: 2, valid: false}
    "000111111": {next: 0, dir: forward, mag: 2, valid: false}
    "001000000": {next: 4, dir: left, mag: 12}
    "001000001": {next: 4, dir: left, mag: 12}
    "001000010": {next: 4, dir: left, mag: 12}
    "001000011": {next: 4, dir: left, mag: 12}
    "001000100": {next: 4, dir: left, mag: 12}
    "001000101": {next: 4, dir: left, mag: 12}
    "001000110": {next: 4, dir: left, mag: 12}
    "001000111": {next: 4, dir: left, mag: 12}
    "001001000": {next: 4, dir: left, mag: 12}
    "001001001": {next: 4, dir: left, mag: 12}
    "001001010": {next: 4, dir: left, mag: 12}
    "001001011": {next: 4, dir: left, mag: 12}
    "001001100": {next: 4, dir: left, mag: 12}
    "001001101": {next: 4, dir: left, mag: 12}
    "001001110": {next: 4, dir: left, mag: 12}
    "001001111": {next: 4, dir: left, mag: 12}
    "001010000": {next: 0, dir: forward, mag: 2, valid: false}
    "001010001": {next: 0, dir: forward, mag: 2, valid: false}
    "001010010": {next: 0, dir: forward, mag: 2, valid: false}
    "001010011": {next: 0, dir: forward, mag: 2, valid: false}
    "001010100": {next: 0, dir: forward, mag: 2, valid: false}
    "001010101": {next: 0, dir: forward, mag: 2, valid: false}
    "001010110": {next: 0, dir: forward, mag: 2, valid: false}
    "001010111": {next: 0, dir: forward, mag: 2, valid: false}
    "001011000": {next: 0, dir: forward, mag: 2, valid: false}
    "001011001": {next: 0, dir: forward, mag: 2, valid: false}
    "001011010": {next: 0, dir: forward, mag: 2, valid: false}
    "001011011": {next: 0, dir: forward, mag: 2, valid: false}
    "001011100": {next: 0, dir: forward, mag: 2, valid: false}
    "001011101": {next: 0, dir: forward, mag: 2, valid: false}
    "001011110": {next: 0, dir: forward, mag: 2, valid: false}
    "001011111": {next: 0, dir: forward, mag: 2, valid: false}
    "001100000": {next: 3, dir: forward, mag: 15}
    "001100001": {next: 3, dir: forward, mag: 15}
    "001100010": {next: 3, dir: forward, mag: 15}
    "001100011": {next: 3, dir: forward, mag: 15}
    "001100100": {next: 3, dir: forward, mag: 15}
    "001100101": {next: 3, dir: forward, mag: 15}
    "001100110": {next: 3, dir: forward, mag: 15}
    "001100111": {next: 3, dir: forward, mag: 15}
    "001101000": {next: 3, dir: forward, mag: 15}
    "001101001": {next: 3, dir: forward, mag: 15}
    "001101010": {next: 3, dir: forward, mag: 15}
    "001101011": {next: 3, dir: forward, mag: 15}
    "001101100": {next: 3, dir: forward, mag: 15}
    "001101101": {next: 3, dir: forward, mag: 15}
    "001101110": {next: 3, dir: forward, mag: 15}
    "001101111": {next: 3, dir: forward, mag: 15}
    "001110000": {next: 0, dir: forward, mag: 2, valid: false}
    "001110001": {next: 0, dir: forward, mag: 2, valid: false}
    "001110010": {next: 0, dir: forward, mag: 2, valid: false}
    "001110011": {next: 0, dir: forward, mag: 2, valid: false}
    "001110100": {next: 0, dir: forward, mag: 2, valid: false}
    "001110101": {next: 0, dir: forward, mag: 2, valid: false}
    "001110110": {next: 0, dir: forward, mag: 2, valid: false}
    "001110111": {next: 0, dir: forward, mag: 2, valid: false}
    "001111000": {next: 0, dir: forward, mag: 2, valid: false}
    "001111001": {next: 0, dir: forward, mag: 2, valid: false}
    "001111010": {next: 0, dir: forward, mag: 2, valid: false}
    "001111011": {next: 0, dir: forward, mag: 2, valid: false}
    "001111100": {next: 0, dir: forward, mag: 2, valid: false}
    "001111101": {next: 0, dir: forward, mag: 2, valid: false}
    "001111110": {next: 0, dir: forward, mag: 2, valid: false}
    "001111111": {next: 0, dir: forward, mag: 2, valid: false}
    "010000000": {next: 3, dir: right, mag: 8}
    "010000001": {next: 3, dir: right, mag: 8}
    "010000010": {next: 3, dir: right, mag: 8}
    "010000011": {next: 3, dir: right, mag: 8}
    "010000100": {next: 3, dir: right, mag: 8}
    "010000101": {next: 3, dir: right, mag: 8}
    "010000110": {next: 3, dir: right, mag: 8}
    "010000111": {next: 3, dir: right, mag: 8}
    "010001000": {next: 3, dir: right, mag: 8}
    "010001001": {next: 3, dir: right, mag: 8}
    "010001010": {next: 3, dir: right, mag: 8}
    "010001011": {next: 3, dir: right, mag: 8}
    "010001100": {next: 3, dir: right, mag: 8}
    "010001101": {next: 3, dir: right, mag: 8}
    "010001110": {next: 3, dir: right, mag: 8}
    "010001111": {next: 3, dir: right, mag: 8}
    "010010000": {next: 3, dir: right, mag: 8}
    "010010001": {next: 3, dir: right, mag: 8}
    "010010010": {next: 3, dir: right, mag: 8}
    "010010011": {next: 3, dir: right, mag: 8}
    "010010100": {next: 3, dir: right, mag: 8}
    "010010101": {next: 3, dir: right, mag: 8}
    "010010110": {next: 3, dir: right, mag: 8}
    "010010111": {next: 3, dir: right, mag: 8}
    "010011000": {next: 3, dir: right, mag: 8}
    "010011001": {next: 3, dir: right, mag: 8}
    "010011010": {next: 3, dir: right, mag: 8}
    "010011011": {next: 3, dir: right, mag: 8}
    "010011100": {next: 3, dir: right, mag: 8}
    "010011101": {next: 3, dir: right, mag: 8}
    "010011110": {next: 3, dir: right, mag: 8}
    "010011111": {next: 3, dir: right, mag: 8}
    "010100000": {next: 3, dir: right, mag: 8}
    "010100001": {next: 3, dir: right, mag: 8}
    "010100010": {next: 3, dir: right, mag: 8}
    "010100011": {next: 3, dir: right, mag: 8}
    "010100100": {next: 3, dir: right, mag: 8}
    "010100101": {next: 3, dir: right, mag: 8}
    "010100110": {next: 3, dir: right, mag: 8}
    "010100111": {next: 3, dir: right, mag: 8}
    "010101000": {next: 3, dir: right, mag: 8}
    "010101001": {next: 3, dir: right, mag: 8}
    "010101010": {next: 3, dir: right, mag: 8}
    "010101011": {next: 3, dir: right, mag: 8}
    "010101100": {next: 3, dir: right, mag: 8}
    "010101101": {next: 3, dir: right, mag: 8}
    "010101110": {next: 3, dir: right, mag: 8}
    "010101111": {next: 3, dir: right, mag: 8}
    "010110000": {next: 3, dir: right, mag: 8}
    "010110001": {next: 3, dir: right, mag: 8}
    "010110010": {next: 3, dir: right, mag: 8}
    "010110011": {next: 3, dir: right, mag: 8}
    "010110100": {next: 3, dir: right, mag: 8}
    "010110101": {next: 3, dir: right, mag: 8}
    "010110110": {next: 3, dir: right, mag: 8}
    "010110111": {next: 3, dir: right, mag: 8}
    "010111000": {next: 3, dir: right, mag: 8}
    "010111001": {next: 3, dir: right, mag: 8}
    "010111010": {next: 3, dir: right, mag: 8}
    "010111011": {next: 3, dir: right, mag: 8}
    "010111100": {next: 3, dir: right, mag: 8}
    "010111101": {next: 3, dir: right, mag: 8}
    "010111110": {next: 3, dir: right, mag: 8}
    "010111111": {next: 3, dir: right, mag: 8}
    "011000000": {next: 3, dir: right, mag: 8}
    "011000001": {next: 3, dir: right, mag: 8}
    "011000010": {next: 3, dir: right, mag: 8}
    "011000011": {next: 3, dir: right, mag: 8}
    "011000100": {next: 3, dir: right, mag: 8}
    "011000101": {next: 3, dir: right, mag: 8}
    "011000110": {next: 3, dir: right, mag: 8}
    "011000111": {next: 3, dir: right, mag: 8}
    "011001000": {next: 3, dir: right, mag: 8}
    "011001001": {next: 3, dir: right, mag: 8}
    "011001010": {next: 3, dir: right, mag: 8}
    "011001011": {next: 3, dir: right, mag: 8}
    "011001100": {next: 3, dir: right, mag: 8}
    "011001101": {next: 3, dir: right, mag: 8}
    "011001110": {next: 3, dir: right, mag: 8}
    "011001111": {next: 3, dir: right, mag: 8}
    "011010000": {next: 3, dir: right, mag: 8}
    "011010001": {next: 3, dir: right, mag: 8}
    "011010010": {next: 3, dir: right, mag: 8}
    "011010011": {next: 3, dir: right, mag: 8}
    "011010100": {next: 3, dir: right, mag: 8}
    "011010101": {next: 3, dir: right, mag: 8}
    "011010110": {next: 3, dir: right, mag: 8}
    "011010111": {next: 3, dir: right, mag: 8}
    "011011000": {next: 3, dir: right, mag: 8}
    "011011001": {next: 3, dir: right, mag: 8}
    "011011010": {next: 3, dir: right, mag: 8}
    "011011011": {next: 3, dir: right, mag: 8}
    "011011100": {next: 3, dir: right, mag: 8}
    "011011101": {next: 3, dir: right, mag: 8}
    "011011110": {next: 3, dir: right, mag: 8}
    "011011111": {next: 3, dir: right, mag: 8}
    "011100000": {next: 3, dir: right, mag: 8}
    "011100001": {next: 3, dir: right, mag: 8}
    "011100010": {next: 3, dir: right, mag: 8}
    "011100011": {next: 3, dir: right, mag: 8}
    "011100100": {next: 3, dir: right, mag: 8}
    "011100101": {next: 3, dir: right, mag: 8}
    "011100110": {next: 3, dir: right, mag: 8}
    "011100111": {next: 3, dir: right, mag: 8}
    "011101000": {next: 3, dir: right, mag: 8}
    "011101001": {next: 3, dir: right, mag: 8}
    "011101010": {next: 3, dir: right, mag: 8}
    "011101011": {next: 3, dir: right, mag: 8}
    "011101100": {next: 3, dir: right, mag: 8}
    "011101101": {next: 3, dir: right, mag: 8}
    "011101110": {next: 3, dir: right, mag: 8}
    "011101111": {next: 3, dir: right, mag: 8}
    "011110000": {next: 3, dir: right, mag: 8}
    "011110001": {next: 3, dir: right, mag: 8}
    "011110010": {next: 3, dir: right, mag: 8}
    "011110011": {next: 3, dir: right, mag: 8}
    "011110100": {next: 3, dir: right, mag: 8}
    "011110101": {next: 3, dir: right, mag: 8}
    "011110110": {next: 3, dir: right, mag: 8}
    "011110111": {next: 3, dir: right, mag: 8}
    "011111000": {next: 3, dir: right, mag: 8}
    "011111001": {next: 3, dir: right, mag: 8}
    "011111010": {next: 3, dir: right, mag: 8}
    "011111011": {next: 3, dir: right, mag: 8}
    "011111100": {next: 3, dir: right, mag: 8}
    "011111101": {next: 3, dir: right, mag: 8}
    "011111110": {next: 3, dir: right, mag: 8}
    "011111111": {next: 3, dir: right, mag: 8}
    "100000000": {next: 3, dir: right, mag: 8}
    "100000001": {next: 3, dir: right, mag: 8}
    "100000010": {next: 3, dir: right, mag: 8}
    "100000011": {next: 3, dir: right, mag: 8}
    "100000100": {next: 3, dir: right, mag: 8}
    "100000101": {next: 3, dir: right, mag: 8}
    "100000110": {next: 3, dir: right, mag: 8}
    "100000111": {next: 3, dir: right, mag: 8}
    "100001000": {next: 3, dir: right, mag: 8}
    "100001001": {next: 3, dir: right, mag: 8}
    "100001010": {next: 3, dir: right, mag: 8}
    "100001011": {next: 3, dir: right, mag: 8}
    "100001100": {next: 3, dir: right, mag: 8}
    "100001101": {next: 3, dir: right, mag: 8}
    "100001110": {next: 3, dir: right, mag: 8}
    "100001111": {next: 3, dir: right, mag: 8}
    "100010000": {next: 3, dir: right, mag: 8}
    "100010001": {next: 3, dir: right, mag: 8}
    "100010010": {next: 3, dir: right, mag: 8}
    "100010011": {next: 3, dir: right, mag: 8}
    "100010100": {next: 3, dir: right, mag: 8}
    "100010101": {next: 3, dir: right, mag: 8}
    "100010110": {next: 3, dir: right, mag: 8}
    "100010111": {next: 3, dir: right, mag: 8}
    "100011000": {next: 3, dir: right, mag: 8}
    "100011001": {next: 3, dir: right, mag: 8}
    "100011010": {next: 3, dir: right, mag: 8}
    "100011011": {next: 3, dir: right, mag: 8}
    "100011100": {next: 3, dir: right, mag: 8}
    "100011101": {next: 3, dir: right, mag: 8}
    "100011110": {next: 3, dir: right, mag: 8}
    "100011111": {next: 3, dir: right, mag: 8}
    "100100000": {next: 3, dir: right, mag: 8}
    "100100001": {next: 3, dir: right, mag: 8}
    "100100010": {next: 3, dir: right, mag: 8}
    "100100011": {next: 3, dir: right, mag: 8}
    "100100100": {next: 3, dir: right, mag: 8}
    "100100101": {next: 3, dir: right, mag: 8}
    "100100110": {next: 3, dir: right, mag: 8}
    "100100111": {next: 3, dir: right, mag: 8}
    "100101000": {next: 3, dir: right, mag: 8}
    "100101001": {next: 3, dir: right, mag: 8}
    "100101010": {next: 3, dir: right, mag: 8}
    "100101011": {next: 3, dir: right, mag: 8}
    "100101100": {next: 3, dir: right, mag: 8}
    "100101101": {next: 3, dir: right, mag: 8}
    "100101110": {next: 3, dir: right, mag: 8}
    "100101111": {next: 3, dir: right, mag: 8}
    "100110000": {next: 3, dir: right, mag: 8}
    "100110001": {next: 3, dir: right, mag: 8}
    "100110010": {next: 3, dir: right, mag: 8}
    "100110011": {next: 3, dir: right, mag: 8}
    "100110100": {next: 3, dir: right, mag: 8}
    "100110101": {next: 3, dir: right, mag: 8}
    "100110110": {next: 3, dir: right, mag: 8}
    "100110111": {next: 3, dir: right, mag: 8}
    "100111000": {next: 3, dir: right, mag: 8}
    "100111001": {next: 3, dir: right, mag: 8}
    "100111010": {next: 3, dir: right, mag: 8}
    "100111011": {next: 3, dir: right, mag: 8}
    "100111100": {next: 3, dir: right, mag: 8}
    "100111101": {next: 3, dir: right, mag: 8}
    "100111110": {next: 3, dir: right, mag: 8}
    "100111111": {next: 3, dir: right, mag: 8}
    "101000000": {next: 3, dir: right, mag: 8}
    "101000001": {next: 3, dir: right, mag: 8}
    "101000010": {next: 3, dir: right, mag: 8}
    "101000011": {next: 3, dir: right, mag: 8}
    "101000100": {next: 3, dir: right, mag: 8}
    "101000101": {next: 3, dir: right, mag: 8}
    "101000110": {next: 3, dir: right, mag: 8}
    "101000111": {next: 3, dir: right, mag: 8}
    "101001000": {next: 3, dir: right, mag: 8}
    "101001001": {next: 3, dir: right, mag: 8}
    "101001010": {next: 3, dir: right, mag: 8}
    "101001011": {next: 3, dir: right, mag: 8}
    "101001100": {next: 3, dir: right, mag: 8}
    "101001101": {next: 3, dir: right, mag: 8}
    "101001110": {next: 3, dir: right, mag: 8}
    "101001111": {next: 3, dir: right, mag: 8}
    "101010000": {next: 3, dir: right, mag: 8}
    "101010001": {next: 3, dir: right, mag: 8}
    "101010010": {next: 3, dir: right, mag: 8}
    "101010011": {next: 3, dir: right, mag: 8}
    "101010100": {next: 3, dir: right, mag: 8}
    "101010101": {next: 3, dir: right, mag: 8}
    "101010110": {next: 3, dir: right, mag: 8}
    "101010111": {next: 3, dir: right, mag: 8}
    "101011000": {next: 3, dir: right, mag: 8}
    "101011001": {next: 3, dir: right, mag: 8}
    "101011010": {next: 3, dir: right, mag: 8}
    "101011011": {next: 3, dir: right, mag: 8}
    "101011100": {next: 3, dir: right, mag: 8}
    "101011101": {next: 3, dir: right, mag: 8}
    "101011110": {next: 3, dir: right, mag: 8}
    "101011111": {next: 3, dir: right, mag: 8}
    "101100000": {next: 3, dir: right, mag: 8}
    "101100001": {next: 3, dir: right, mag: 8}
    "101100010": {next: 3, dir: right, mag: 8}
    "101100011": {next: 3, dir: right, mag: 8}
    "101100100": {next: 3, dir: right, mag: 8}
    "101100101": {next: 3, dir: right, mag: 8}
    "101100110": {next: 3, dir: right, mag: 8}
    "101100111": {next: 3, dir: right, mag: 8}
    "101101000": {next: 3, dir: right, mag: 8}
    "101101001": {next: 3, dir: right, mag: 8}
    "101101010": {next: 3, dir: right, mag: 8}
    "101101011": {next: 3, dir: right, mag: 8}
    "101101100": {next: 3, dir: right, mag: 8}
    "101101101": {next: 3, dir: right, mag: 8}
    "101101110": {next: 3, dir: right, mag: 8}
    "101101111": {next: 3, dir: right, mag: 8}
    "101110000": {next: 3, dir: right, mag: 8}
    "101110001": {next: 3, dir: right, mag: 8}
    "101110010": {next: 3, dir: right, mag: 8}
    "101110011": {next: 3, dir: right, mag: 8}
    "101110100": {next: 3, dir: right, mag: 8}
    "101110101": {next: 3, dir: right, mag: 8}
    "101110110": {next: 3, dir: right, mag: 8}
    "101110111": {next: 3, dir: right, mag: 8}
    "101111000": {next: 3, dir: right, mag: 8}
    "101111001": {next: 3, dir: right, mag: 8}
    "101111010": {next: 3, dir: right, mag: 8}
    "101111011": {next: 3, dir: right, mag: 8}
    "101111100": {next: 3, dir: right, mag: 8}
    "101111101": {next: 3, dir: right, mag: 8}
    "101111110": {next: 3, dir: right, mag: 8}
    "101111111": {next: 3, dir: right, mag: 8}
    "110000000": {next: 3, dir: right, mag: 8}
    "110000001": {next: 3, dir: right, mag: 8}
    "110000010": {next: 3, dir: right, mag: 8}
    "110000011": {next: 3, dir: right, mag: 8}
    "110000100": {next: 3, dir: right, mag: 8}
    "110000101": {next: 3, dir: right, mag: 8}
    "110000110": {next: 3, dir: right, mag: 8}
    "110000111": {next: 3, dir: right, mag: 8}
    "110001000": {next: 3, dir: right, mag: 8}
    "110001001": {next: 3, dir: right, mag: 8}
    "110001010": {next: 3, dir: right, mag: 8}
    "110001011": {next: 3, dir: right, mag: 8}
    "110001100": {next: 3, dir: right, mag: 8}
    "110001101": {next: 3, dir: right, mag: 8}
    "110001110": {next: 3, dir: right, mag: 8}
    "110001111": {next: 3, dir: right, mag: 8}
    "110010000": {next: 3, dir: right, mag: 8}
    "110010001": {next: 3, dir: right, mag: 8}
    "110010010": {next: 3, dir: right, mag: 8}
    "110010011": {next: 3, dir: right, mag: 8}
    "110010100": {next: 3, dir: right, mag: 8}
    "110010101": {next: 3, dir: right, mag: 8}
    "110010110": {next: 3, dir: right, mag: 8}
    "110010111": {next: 3, dir: right, mag: 8}
    "110011000": {next: 3, dir: right, mag: 8}
    "110011001": {next: 3, dir: right, mag: 8}
    "110011010": {next: 3, dir: right, mag: 8}
    "110011011": {next: 3, dir: right, mag: 8}
    "110011100": {next: 3, dir: right, mag: 8}
    "110011101": {next: 3, dir: right, mag: 8}
    "110011110": {next: 3, dir: right, mag: 8}
    "110011111": {next: 3, dir: right, mag: 8}
    "110100000": {next: 3, dir: right, mag: 8}
    "110100001": {next: 3, dir: right, mag: 8}
    "110100010": {next: 3, dir: right, mag: 8}
    "110100011": {next: 3, dir: right, mag: 8}
    "110100100": {next: 3, dir: right, mag: 8}
    "110100101": {next: 3, dir: right, mag: 8}
    "110100110": {next: 3, dir: right, mag: 8}
    "110100111": {next: 3, dir: right, mag: 8}
    "110101000": {next: 3, dir: right, mag: 8}
    "110101001": {next: 3, dir: right, mag: 8}
    "110101010": {next: 3, dir: right, mag: 8}
    "110101011": {next: 3, dir: right, mag: 8}
    "110101100": {next: 3, dir: right, mag: 8}
    "110101101": {next: 3, dir: right, mag: 8}
    "110101110": {next: 3, dir: right, mag: 8}
    "110101111": {next: 3, dir: right, mag: 8}
    "110110000": {next: 3, dir: right, mag: 8}
    "110110001": {next: 3, dir: right, mag: 8}
    "110110010": {next: 3, dir: right, mag: 8}
    "110110011": {next: 3, dir: right, mag: 8}
    "110110100": {next: 3, dir: right, mag: 8}
    "110110101": {next: 3, dir: right, mag: 8}
    "110110110": {next: 3, dir: right, mag: 8}
    "110110111": {next: 3, dir: right, mag: 8}
    "110111000": {next: 3, dir: right, mag: 8}
    "110111001": {next: 3, dir: right, mag: 8}
    "110111010": {next: 3, dir: right, mag: 8}
    "110111011": {next: 3, dir: right, mag: 8}
    "110111100": {next: 3, dir: right, mag: 8}
    "110111101": {next: 3, dir: right, mag: 8}
    "110111110": {next: 3, dir: right, mag: 8}
    "110111111": {next: 3, dir: right, mag: 8}
    "111000000": {next: 3, dir: right, mag: 8}
    "111000001": {next: 3, dir: right, mag: 8}
    "111000010": {next: 3, dir: right, mag: 8}
    "111000011": {next: 3, dir: right, mag: 8}
    "111000100": {next: 3, dir: right, mag: 8}
    "111000101": {next: 3, dir: right, mag: 8}
    "111000110": {next: 3, dir: right, mag: 8}
    "111000111": {next: 3, dir: right, mag: 8}
    "111001000": {next: 3, dir: right, mag: 8}
    "111001001": {next: 3, dir: right, mag: 8}
    "111001010": {next: 3, dir: right, mag: 8}
    "111001011": {next: 3, dir: right, mag: 8}
    "111001100": {next: 3, dir: right, mag: 8}
    "111001101": {next: 3, dir: right, mag: 8}
    "111001110": {next: 3, dir: right, mag: 8}
    "111001111": {next: 3, dir: right, mag: 8}
    "111010000": {next: 3, dir: right, mag: 8}
    "111010001": {next: 3, dir: right, mag: 8}
    "111010010": {next: 3, dir: right, mag: 8}
    "111010011": {next: 3, dir: right, mag: 8}
    "111010100": {next: 3, dir: right, mag: 8}
    "111010101": {next: 3, dir: right, mag: 8}
    "111010110": {next: 3, dir: right, mag: 8}
    "111010111": {next: 3, dir: right, mag: 8}
    "111011000": {next: 3, dir: right, mag: 8}
    "111011001": {next: 3, dir: right, mag: 8}
    "111011010": {next: 3, dir: right, mag: 8}
    "111011011": {next: 3, dir: right, mag: 8}
    "111011100": {next: 3, dir: right, mag: 8}
    "111011101": {next: 3, dir: right, mag: 8}
    "111011110": {next: 3, dir: right, mag: 8}
    "111011111": {next: 3, dir: right, mag: 8}
    "111100000": {next: 3, dir: right, mag: 8}
    "111100001": {next: 3, dir: right, mag: 8}
    "111100010": {next: 3, dir: right, mag: 8}
    "111100011": {next: 3, dir: right, mag: 8}
    "111100100": {next: 3, dir: right, mag: 8}
    "111100101": {next: 3, dir: right, mag: 8}
    "111100110": {next: 3, dir: right, mag: 8}
    "111100111": {next: 3, dir: right, mag: 8}
    "111101000": {next: 3, dir: right, mag: 8}
    "111101001": {next: 3, dir: right, mag: 8}
    "111101010": {next: 3, dir: right, mag: 8}
    "111101011": {next: 3, dir: right, mag: 8}
    "111101100": {next: 3, dir: right, mag: 8}
    "111101101": {next: 3, dir: right, mag: 8}
    "111101110": {next: 3, dir: right, mag: 8}
    "111101111": {next: 3, dir: right, mag: 8}
    "111110000": {next: 3, dir: right, mag: 8}
    "111110001": {next: 3, dir: right, mag: 8}
    "111110010": {next: 3, dir: right, mag: 8}
    "111110011": {next: 3, dir: right, mag: 8}
    "111110100": {next: 3, dir: right, mag: 8}
    "111110101": {next: 3, dir: right, mag: 8}
    "111110110": {next: 3, dir: right, mag: 8}
    "111110111": {next: 3, dir: right, mag: 8}
    "111111000": {next: 3, dir: right, mag: 8}
    "111111001": {next: 3, dir: right, mag: 8}
    "111111010": {next: 3, dir: right, mag: 8}
    "111111011": {next: 3, dir: right, mag: 8}
    "111111100": {next: 3, dir: right, mag: 8}
    "111111101": {next: 3, dir: right, mag: 8}
    "111111110": {next: 3, dir: right, mag: 8}
    "111111111": {next: 3, dir: right, mag: 8}
  4:
    "000000000": {next: 3, dir: forward, mag: 15}
    "000000001": {next: 3, dir: forward, mag: 15}
    "000000010": {next: 3, dir: forward, mag: 15}
    "000000011": {next: 3, dir: forward, mag: 15}
    "000000100": {next: 3, dir: forward, mag: 15}
    "000000101": {next: 3, dir: forward, mag: 15}
    "000000110": {next: 3, dir: forward, mag: 15}
    "000000111": {next: 3, dir: forward, mag: 15}
    "000001000": {next: 3, dir: forward, mag: 15}
    "000001001": {next: 3, dir: forward, mag: 15}
    "000001010": {next: 3, dir: forward, mag: 15}
    "000001011": {next: 3, dir: forward, mag: 15}
    "000001100": {next: 3, dir: forward, mag: 15}
    "000001101": {next: 3, dir: forward, mag: 15}
    "000001110": {next: 3, dir: forward, mag: 15}
    "000001111": {next: 3, dir: forward, mag: 15}
    "000010000": {next: 0, dir: forward, mag: 2, valid: false}
    "000010001": {next: 0, dir: forward, mag: 2, valid: false}
    "000010010": {next: 0, dir: forward, mag: 2, valid: false}
    "000010011": {next: 0, dir: forward, mag: 2, valid: false}
    "000010100": {next: 0, dir: forward, mag: 2, valid: false}
    "000010101": {next: 0, dir: forward, mag: 2, valid: false}
    "000010110": {next: 0, dir: forward, mag: 2, valid: false}
    "000010111": {next: 0, dir: forward, mag: 2, valid: false}
    "000011000": {next: 0, dir: forward, mag: 2, valid: false}
    "000011001": {next: 0, dir: forward, mag: 2, valid: false}
    "000011010": {next: 0, dir: forward, mag: 2, valid: false}
    "000011011": {next: 0, dir: forward, mag: 2, valid: false}
    "000011100": {next: 0, dir: forward, mag: 2, valid: false}
    "000011101": {next: 0, dir: forward, mag: 2, valid: false}
    "000011110": {next: 0, dir: forward, mag: 2, valid: false}
    "000011111": {next: 0, dir: forward, mag: 2, valid: false}
    "000100000": {next: 3, dir: forward, mag: 15}
    "000100001": {next: 3, dir: forward, mag: 15}
    "000100010": {next: 3, dir: forward, mag: 15}
    "000100011": {next: 3, dir: forward, mag: 15}
    "000100100": {next: 3, dir: forward, mag: 15}
    "000100101": {next: 3, dir: forward, mag: 15}
    "000100110": {next: 3, dir: forward, mag: 15}
    "000100111": {next: 3, dir: forward, mag: 15}
    "000101000": {next: 3, dir: forward, mag: 15}
    "000101001": {next: 3, dir: forward, mag: 15}
    "000101010": {next: 3, dir: forward, mag: 15}
    "000101011": {next: 3, dir: forward, mag: 15}
    "000101100": {next: 3, dir: forward, mag: 15}
    "000101101": {next: 3, dir: forward, mag: 15}
    "000101110": {next: 3, dir: forward, mag: 15}
    "000101111": {next: 3, dir: forward, mag: 15}
    "000110000": {next: 0, dir: forward, mag: 2, valid: false}
    "000110001": {next: 0, dir: forward, mag: 2, valid: false}
    "000110010": {next: 0, dir: forward, mag: 2, valid: false}
    "000110011": {next: 0, dir: forward, mag: 2, valid: false}
    "000110100": {next: 0, dir: forward, mag: 2, valid: false}
    "000110101": {next: 0, dir: forward, mag: 2, valid: false}
    "000110110": {next: 0, dir: forward, mag: 2, valid: false}
    "000110111": {next: 0, dir: forward, mag: 2, valid: false}
    "000111000": {next: 0, dir: forward, mag: 2, valid: false}
    "000111001": {next: 0, dir: forward, mag: 2, valid: false}
    "000111010": {next: 0, dir: forward, mag: 2, valid: false}
    "000111011": {next: 0, dir: forward, mag: 2, valid: false}
    "000111100": {next: 0, dir: forward, mag: 2, valid: false}
    "000111101": {next: 0, dir: forward, mag: 2, valid: false}
    "000111110": {next: 0, dir: forward, mag: 2, valid: false}
    "000111111": {next: 0, dir: forward, mag: 2, valid: false}
    "001000000": {next: 3, dir: forward, mag: 15}
    "001000001": {next: 3, dir: forward, mag: 15}
    "001000010": {next: 3, dir: forward, mag: 15}
    "001000011": {next: 3, dir: forward, mag: 15}
    "001000100": {next: 3, dir: forward, mag: 15}
    "001000101": {next: 3, dir: forward, mag: 15}
    "001000110": {next: 3, dir: forward, mag: 15}
    "001000111": {next: 3, dir: forward, mag: 15}
    "001001000": {next: 3, dir: forward, mag: 15}
    "001001001": {next: 3, dir: forward, mag: 15}
    "001001010": {next: 3, dir: forward, mag: 15}
    "001001011": {next: 3, dir: forward, mag: 15}
    "001001100": {next: 3, dir: forward, mag: 15}
    "001001101": {next: 3, dir: forward, mag: 15}
    "001001110": {next: 3, dir: forward, mag: 15}
    "001001111": {next: 3, dir: forward, mag: 15}
    "001010000": {next: 0, dir: forward, mag: 2, valid: false}
    "001010001": {next: 0, dir: forward, mag: 2, valid: false}
    "001010010": {next: 0, dir: forward, mag: 2, valid: false}
    "001010011": {next: 0, dir: forward, mag: 2, valid: false}
    "001010100": {next: 0, dir: forward, mag: 2, valid: false}
    "001010101": {next: 0, dir: forward, mag: 2, valid: false}
    "001010110": {next: 0, dir: forward, mag: 2, valid: false}
    "001010111": {next: 0, dir: forward, mag: 2, valid: false}
    "001011000": {next: 0, dir: forward, mag: 2, valid: false}
    "001011001": {next: 0, dir: forward, mag: 2, valid: false}
    "001011010": {next: 0, dir: forward, mag: 2, valid: false}
    "001011011": {next: 0, dir: forward, mag: 2, valid: false}
    "001011100": {next: 0, dir: forward, mag: 2, valid: false}
    "001011101": {next: 0, dir: forward, mag: 2, valid: false}
    "001011110": {next: 0, dir: forward, mag: 2, valid: false}
    "001011111": {next: 0, dir: forward, mag: 2, valid: false}
    "001100000": {next: 3, dir: forward, mag: 15}
    "001100001": {next: 3, dir: forward, mag: 15}
    "001100010": {next: 3, dir: forward, mag: 15}
    "001100011": {next: 3, dir: forward, mag: 15}
    "001100100": {next: 3, dir: forward, mag: 15}
    "001100101": {next: 3, dir: forward, mag: 15}
    "001100110": {next: 3, dir: forward, mag: 15}
    "001100111": {next: 3, dir: forward, mag: 15}
    "001101000": {next: 3, dir: forward, mag: 15}
    "001101001": {next: 3, dir: forward, mag: 15}
    "001101010": {next: 3, dir: forward, mag: 15}
    "001101011": {next: 3, dir: forward, mag: 15}
    "001101100": {next: 3, dir: forward, mag: 15}
    "001101101": {next: 3, dir: forward, mag: 15}
    "001101110": {next: 3, dir: forward, mag: 15}
    "001101111": {next: 3, dir: forward, mag: 15}
    "001110000": {next: 0, dir: forward, mag: 2, valid: false}
    "001110001": {next: 0, dir: forward, mag: 2, valid: false}
    "001110010": {next: 0, dir: forward, mag: 2, valid: false}
    "001110011": {next: 0, dir: forward, mag: 2, valid: false}
    "001110100": {next: 0, dir: forward, mag: 2, valid: false}
    "001110101": {next: 0, dir: forward, mag: 2, valid: false}
    "001110110": {next: 0, dir: forward, mag: 2, valid: false}
    "001110111": {next: 0, dir: forward, mag: 2, valid: false}
    "001111000": {next: 0, dir: forward, mag: 2, valid: false}
    "001111001": {next: 0, dir: forward, mag: 2, valid: false}
    "001111010": {next: 0, dir: forward, mag: 2, valid: false}
    "001111011": {next: 0, dir: forward, mag: 2, valid: false}
    "001111100": {next: 0, dir: forward, mag: 2, valid: false}
    "001111101": {next: 0, dir: forward, mag: 2, valid: false}
    "001111110": {next: 0, dir: forward, mag: 2, valid: false}
    "001111111": {next: 0, dir: forward, mag: 2, valid: false}
    "010000000": {next: 4, dir: right, mag: 5}
    "010000001": {next: 4, dir: right, mag: 5}
    "010000010": {next: 4, dir: right, mag: 5}
    "010000011": {next: 4, dir: right, mag: 5}
    "010000100": {next: 4, dir: right, mag: 5}
    "010000101": {next: 4, dir: right, mag: 5}
    "010000110": {next: 4, dir: right, mag: 5}
    "010000111": {next: 4, dir: right, mag: 5}
    "010001000": {next: 4, dir: right, mag: 5}
    "010001001": {next: 4, dir: right, mag: 5}
    "010001010": {next: 4, dir: right, mag: 5}
    "010001011": {next: 4, dir: right, mag: 5}
    "010001100": {next: 4, dir: right, mag: 5}
    "010001101": {next: 4, dir: right, mag: 5}
    "010001110": {next: 4, dir: right, mag: 5}
    "010001111": {next: 4, dir: right, mag: 5}
    "010010000": {next: 4, dir: right, mag: 5}
    "010010001": {next: 4, dir: right, mag: 5}
    "010010010": {next: 4, dir: right, mag: 5}
    "010010011": {next: 4, dir: right, mag: 5}
    "010010100": {next: 4, dir: right, mag: 5}
    "010010101": {next: 4, dir: right, mag: 5}
    "010010110": {next: 4, dir: right, mag: 5}
    "010010111": {next: 4, dir: right, mag: 5}
    "010011000": {next: 4, dir: right, mag: 5}
    "010011001": {next: 4, dir: right, mag: 5}
    "010011010": {next: 4, dir: right, mag: 5}
    "010011011": {next: 4, dir: right, mag: 5}
    "010011100": {next: 4, dir: right, mag: 5}
    "010011101": {next: 4, dir: right, mag: 5}
    "010011110": {next: 4, dir: right, mag: 5}
    "010011111": {next: 4, dir: right, mag: 5}
    "010100000": {next: 4, dir: right, mag: 5}
    "010100001": {next: 4, dir: right, mag: 5}
    "010100010": {next: 4, dir: right, mag: 5}
    "010100011": {next: 4, dir: right, mag: 5}
    "010100100": {next: 4, dir: right, mag: 5}
    "010100101": {next: 4, dir: right, mag: 5}
    "010100110": {next: 4, dir: right, mag: 5}
    "010100111": {next: 4, dir: right, mag: 5}
    "010101000": {next: 4, dir: right, mag: 5}
    "010101001": {next: 4, dir: right, mag: 5}
    "010101010": {next: 4, dir: right, mag: 5}
    "010101011": {next: 4, dir: right, mag: 5}
    "010101100": {next: 4, dir: right, mag: 5}
    "010101101": {next: 4, dir: right, mag: 5}
    "010101110": {next: 4, dir: right, mag: 5}
    "010101111": {next: 4, dir: right, mag: 5}
    "010110000": {next: 4, dir: right, mag: 5}
    "010110001": {next: 4, dir: right, mag: 5}
    "010110010": {next: 4, dir: right, mag: 5}
    "010110011": {next: 4, dir: right, mag: 5}
    "010110100": {next: 4, dir: right, mag: 5}
    "010110101": {next: 4, dir: right, mag: 5}
    "010110110": {next: 4, dir: right, mag: 5}
    "010110111": {next: 4, dir: right, mag: 5}
    "010111000": {next: 4, dir: right, mag: 5}
    "010111001": {next: 4, dir: right, mag: 5}
    "010111010": {next: 4, dir: right, mag: 5}
    "010111011": {next: 4, dir: right, mag: 5}
    "010111100": {next: 4, dir: right, mag: 5}
    "010111101": {next: 4, dir: right, mag: 5}
    "010111110": {next: 4, dir: right, mag: 5}
    "010111111": {next: 4, dir: right, mag: 5}
    "011000000": {next: 4, dir: right, mag: 5}
    "011000001": {next: 4, dir: right, mag: 5}
    "011000010": {next: 4, dir: right, mag: 5}
    "011000011": {next: 4, dir: right, mag: 5}
    "011000100": {next: 4, dir: right, mag: 5}
    "011000101": {next: 4, dir: right, mag: 5}
    "011000110": {next: 4, dir: right, mag: 5}
    "011000111": {next: 4, dir: right, mag: 5}
    "011001000": {next: 4, dir: right, mag: 5}
    "011001001": {next: 4, dir: right, mag: 5}
    "011001010": {next: 4, dir: right, mag: 5}
    "011001011": {next: 4, dir: right, mag: 5}
    "011001100": {next: 4, dir: right, mag: 5}
    "011001101": {next: 4, dir: right, mag: 5}
    "011001110": {next: 4, dir: right, mag: 5}
    "011001111": {next: 4, dir: right, mag: 5}
    "011010000": {next: 4, dir: right, mag: 5}
    "011010001": {next: 4, dir: right, mag: 5}
    "011010010": {next: 4, dir: right, mag: 5}
    "011010011": {next: 4, dir: right, mag: 5}
    "011010100": {next: 4, dir: right, mag: 5}
    "011010101": {next: 4, dir: right, mag: 5}
    "011010110": {next: 4, dir: right, mag: 5}
    "011010111": {next: 4, dir: right, mag: 5}
    "011011000": {next: 4, dir: right, mag: 5}
    "011011001": {next: 4, dir: right, mag: 5}
    "011011010": {next: 4, dir: right, mag: 5}
    "011011011": {next: 4, dir: right, mag: 5}
    "011011100": {next: 4, dir: right, mag: 5}
    "011011101": {next: 4, dir: right, mag: 5}
    "011011110": {next: 4, dir: right, mag: 5}
    "011011111": {next: 4, dir: right, mag: 5}
    "011100000": {next: 4, dir: right, mag: 5}
    "011100001": {next: 4, dir: right, mag: 5}
    "011100010": {next: 4, dir: right, mag: 5}
    "011100011": {next: 4, dir: right, mag: 5}
    "011100100": {next: 4, dir: right, mag: 5}
    "011100101": {next: 4, dir: right, mag: 5}
    "011100110": {next: 4, dir: right, mag: 5}
    "011100111": {next: 4, dir: right, mag: 5}
    "011101000": {next: 4, dir: right, mag: 5}
    "011101001": {next: 4, dir: right, mag: 5}
    "011101010": {next: 4, dir: right, mag: 5}
    "011101011": {next: 4, dir: right, mag: 5}
    "011101100": {next: 4, dir: right, mag: 5}
    "011101101": {next: 4, dir: right, mag: 5}
    "011101110": {next: 4, dir: right, mag: 5}
    "011101111": {next: 4, dir: right, mag: 5}
    "011110000": {next: 4, dir: right, mag: 5}
    "011110001": {next: 4, dir: right, mag: 5}
    "011110010": {next: 4, dir: right, mag: 5}
    "011110011": {next: 4, dir: right, mag: 5}
    "011110100": {next: 4, dir: right, mag: 5}
    "011110101": {next: 4, dir: right, mag: 5}
    "011110110": {next: 4, dir: right, mag: 5}
    "011110111": {next: 4, dir: right, mag: 5}
    "011111000": {next: 4, dir: right, mag: 5}
    "011111001": {next: 4, dir: right, mag: 5}
    "011111010": {next: 4, dir: right, mag: 5}
    "011111011": {next: 4, dir: right, mag: 5}
    "011111100": {next: 4, dir: right, mag: 5}
    "011111101": {next: 4, dir: right, mag: 5}
    "011111110": {next: 4, dir: right, mag: 5}
    "011111111": {next: 4, dir: right, mag: 5}
    "100000000": {next: 4, dir: right, mag: 5}
    "100000001": {next: 4, dir: right, mag: 5}
    "100000010": {next: 4, dir: right, mag: 5}
    "100000011": {next: 4, dir: right, mag: 5}
    "100000100": {next: 4, dir: right, mag: 5}
    "100000101": {next: 4, dir: right, mag: 5}
    "100000110": {next: 4, dir: right, mag: 5}
    "100000111": {next: 4, dir: right, mag: 5}
    "100001000": {next: 4, dir: right, mag: 5}
    "100001001": {next: 4, dir: right, mag: 5}
    "100001010": {next: 4, dir: right, mag: 5}
    "100001011": {next: 4, dir: right, mag: 5}
    "100001100": {next: 4, dir: right, mag: 5}
    "100001101": {next: 4, dir: right, mag: 5}
    "100001110": {next: 4, dir: right, mag: 5}
    "100001111": {next: 4, dir: right, mag: 5}
    "100010000": {next: 4, dir: right, mag: 5}
    "100010001": {next: 4, dir: right, mag: 5}
    "100010010": {next: 4, dir: right, mag: 5}
    "100010011": {next: 4, dir: right, mag: 5}
    "100010100": {next: 4, dir: right, mag: 5}
    "100010101": {next: 4, dir: right, mag: 5}
    "100010110": {next: 4, dir: right, mag: 5}
    "100010111": {next: 4, dir: right, mag: 5}
    "100011000": {next: 4, dir: right, mag: 5}
    "100011001": {next: 4, dir: right, mag: 5}
    "100011010": {next: 4, dir: right, mag: 5}
    "100011011": {next: 4, dir: right, mag: 5}
    "100011100": {next: 4, dir: right, mag: 5}
    "100011101": {next: 4, dir: right, mag: 5}
    "100011110": {next: 4, dir: right, mag: 5}
    "100011111": {next: 4, dir: right, mag: 5}
    "100100000": {next: 4, dir: right, mag: 5}
    "100100001": {next: 4, dir: right, mag: 5}
    "100100010": {next: 4, dir: right, mag: 5}
    "100100011": {next: 4, dir: right, mag: 5}
    "100100100": {next: 4, dir: right, mag: 5}
    "100100101": {next: 4, dir: right, mag: 5}
    "100100110": {next: 4, dir: right, mag: 5}
    "100100111": {next: 4, dir: right, mag: 5}
    "100101000": {next: 4, dir: right, mag: 5}
    "100101001": {next: 4, dir: right, mag: 5}
    "100101010": {next: 4, dir: right, mag: 5}
    "100101011": {next: 4, dir: right, mag: 5}
    "100101100": {next: 4, dir: right, mag: 5}
    "100101101": {next: 4, dir: right, mag: 5}
    "100101110": {next: 4, dir: right, mag: 5}
    "100101111": {next: 4, dir: right, mag: 5}
    "100110000": {next: 4, dir: right, mag: 5}
    "100110001": {next: 4, dir: right, mag: 5}
    "100110010": {next: 4, dir: right, mag: 5}
    "100110011": {next: 4, dir: right, mag: 5}
    "100110100": {next: 4, dir: right, mag: 5}
    "100110101": {next: 4, dir: right, mag: 5}
    "100110110": {next: 4, dir: right, mag: 5}
    "100110111": {next: 4, dir: right, mag: 5}
    "100111000": {next: 4, dir: right, mag: 5}
    "100111001": {next: 4, dir: right, mag: 5}
    "100111010": {next: 4, dir: right, mag: 5}
    "100111011": {next: 4, dir: right, mag: 5}
    "100111100": {next: 4, dir: right, mag: 5}
    "100111101": {next: 4, dir: right, mag: 5}
    "100111110": {next: 4, dir: right, mag: 5}
    "100111111": {next: 4, dir: right, mag: 5}
    "101000000": {next: 4, dir: right, mag: 5}
    "101000001": {next: 4, dir: right, mag: 5}
    "101000010": {next: 4, dir: right, mag: 5}
    "101000011": {next: 4, dir: right, mag: 5}
    "101000100": {next: 4, dir: right, mag: 5}
    "101000101": {next: 4, dir: right, mag: 5}
    "101000110": {next: 4, dir: right, mag: 5}
    "101000111": {next: 4, dir: right, mag: 5}
    "101001000": {next: 4, dir: right, mag: 5}
    "101001001": {next: 4, dir: right, mag: 5}
    "101001010": {next: 4, dir: right, mag: 5}
    "101001011": {next: 4, dir: right, mag: 5}
    "101001100": {next: 4, dir: right, mag: 5}
    "101001101": {next: 4, dir: right, mag: 5}
    "101001110": {next: 4, dir: right, mag: 5}
    "101001111": {next: 4, dir: right, mag: 5}
    "101010000": {next: 4, dir: right, mag: 5}
    "101010001": {next: 4, dir: right, mag: 5}
    "101010010": {next: 4, dir: right, mag: 5}
    "101010011": {next: 4, dir: right, mag: 5}
    "101010100": {next: 4, dir: right, mag: 5}
    "101010101": {next: 4, dir: right, mag: 5}
    "101010110": {next: 4, dir: right, mag: 5}
    "101010111": {next: 4, dir: right, mag: 5}
    "101011000": {next: 4, dir: right, mag: 5}
    "101011001": {next: 4, dir: right, mag: 5}
    "101011010": {next: 4, dir: right, mag: 5}
    "101011011": {next: 4, dir: right, mag: 5}
    "101011100": {next: 4, dir: right, mag: 5}
    "101011101": {next: 4, dir: right, mag: 5}
    "101011110": {next: 4, dir: right, mag: 5}
    "101011111": {next: 4, dir: right, mag: 5}
    "101100000": {next: 4, dir: right, mag: 5}
    "101100001": {next: 4, dir: right, mag: 5}
    "101100010": {next: 4, dir: right, mag: 5}
    "101100011": {next: 4, dir: right, mag: 5}
    "101100100": {next: 4, dir: right, mag: 5}
    "101100101": {next: 4, dir: right, mag: 5}
    "101100110": {next: 4, dir: right, mag: 5}
    "101100111": {next: 4, dir: right, mag: 5}
    "101101000": {next: 4, dir: right, mag: 5}
    "101101001": {next: 4, dir: right, mag: 5}
    "101101010": {next: 4, dir: right, mag: 5}
    "101101011": {next: 4, dir: right, mag: 5}
    "101101100": {next: 4, dir: right, mag: 5}
    "101101101": {next: 4, dir: right, mag: 5}
    "101101110": {next: 4, dir: right, mag: 5}
    "101101111": {next: 4, dir: right, mag: 5}
    "101110000": {next: 4, dir: right, mag: 5}
    "101110001": {next: 4, dir: right, mag: 5}
    "101110010": {next: 4, dir: right, mag: 5}
    "101110011": {next: 4, dir: right, mag: 5}
    "101110100": {next: 4, dir: right, mag: 5}
    "101110101": {next: 4, dir: right, mag: 5}
    "101110110": {next: 4, dir: right, mag: 5}
    "101110111": {next: 4, dir: right, mag: 5}
    "101111000": {next: 4, dir: right, mag: 5}
    "101111001": {next: 4, dir: right, mag: 5}
    "101111010": {next: 4, dir: right, mag: 5}
    "101111011": {next: 4, dir: right, mag: 5}
    "101111100": {next: 4, dir: right, mag: 5}
    "101111101": {next: 4, dir: right, mag: 5}
    "101111110": {next: 4, dir: right, mag: 5}
    "101111111": {next: 4, dir: right, mag: 5}
    "110000000": {next: 4, dir: right, mag: 5}
    "110000001": {next: 4, dir: right, mag: 5}
    "110000010": {next: 4, dir: right, mag: 5}
    "110000011": {next: 4, dir: right, mag: 5}
    "110000100": {next: 4, dir: right, mag: 5}
    "110000101": {next: 4, dir: right, mag: 5}
    "110000110": {next: 4, dir: right, mag: 5}
    "110000111": {next: 4, dir: right, mag: 5}
    "110001000": {next: 4, dir: right, mag: 5}
    "110001001": {next: 4, dir: right, mag: 5}
    "110001010": {next: 4, dir: right, mag: 5}
    "110001011": {next: 4, dir: right, mag: 5}
    "110001100": {next: 4, dir: right, mag: 5}
    "110001101": {next: 4, dir: right, mag: 5}
    "110001110": {next: 4, dir: right, mag: 5}
    "110001111": {next: 4, dir: right, mag: 5}
    "110010000": {next: 4, dir: right, mag: 5}
    "110010001": {next: 4, dir: right, mag: 5}
    "110010010": {next: 4, dir: right, mag: 5}
    "110010011": {next: 4, dir: right, mag: 5}
    "110010100": {next: 4, dir: right, mag: 5}
    "110010101": {next: 4, dir: right, mag: 5}
    "110010110": {next: 4, dir: right, mag: 5}
    "110010111": {next: 4, dir: right, mag: 5}
    "110011000": {next: 4, dir: right, mag: 5}
    "110011001": {next: 4, dir: right, mag: 5}
    "110011010": {next: 4, dir: right, mag: 5}
    "110011011": {next: 4, dir: right, mag: 5}
    "110011100": {next: 4, dir: right, mag: 5}
    "110011101": {next: 4, dir: right, mag: 5}
    "110011110": {next: 4, dir: right, mag: 5}
    "110011111": {next: 4, dir: right, mag: 5}
    "110100000": {next: 4, dir: right, mag: 5}
    "110100001": {next: 4, dir: right, mag: 5}
    "110100010": {next: 4, dir: right, mag: 5}
    "110100011": {next: 4, dir: right, mag: 5}
    "110100100": {next: 4, dir: right, mag: 5}
    "110100101": {next: 4, dir: right, mag: 5}
    "110100110": {next: 4, dir: right, mag: 5}
    "110100111": {next: 4, dir: right, mag: 5}
    "110101000": {next: 4, dir: right, mag: 5}
    "110101001": {next: 4, dir: right, mag: 5}
    "110101010": {next: 4, dir: right, mag: 5}
    "110101011": {next: 4, dir: right, mag: 5}
    "110101100": {next: 4, dir: right, mag: 5}
    "110101101": {next: 4, dir: right, mag: 5}
    "110101110": {next: 4, dir: right, mag: 5}
    "110101111": {next: 4, dir: right, mag: 5}
    "110110000": {next: 4, dir: right, mag: 5}
    "110110001": {next: 4, dir: right, mag: 5}
    "110110010": {next: 4, dir: right, mag: 5}
    "110110011": {next: 4, dir: right, mag: 5}
    "110110100": {next: 4, dir: right, mag: 5}
    "110110101": {next: 4, dir: right, mag: 5}
    "110110110": {next: 4, dir: right, mag: 5}
    "110110111": {next: 4, dir: right, mag: 5}
    "110111000": {next: 4, dir: right, mag: 5}
    "110111001": {next: 4, dir: right, mag: 5}
    "110111010": {next: 4, dir: right, mag: 5}
    "110111011": {next: 4, dir: right, mag: 5}
    "110111100": {next: 4, dir: right, mag: 5}
    "110111101": {next: 4, dir: right, mag: 5}
    "110111110": {next: 4, dir: right, mag: 5}
    "110111111": {next: 4, dir: right, mag: 5}
    "111000000": {next: 4, dir: right, mag: 5}
    "111000001": {next: 4, dir: right, mag: 5}
    "111000010": {next: 4, dir: right, mag: 5}
    "111000011": {next: 4, dir: right, mag: 5}
    "111000100": {next: 4, dir: right, mag: 5}
    "111000101": {next: 4, dir: right, mag: 5}
    "111000110": {next: 4, dir: right, mag: 5}
    "111000111": {next: 4, dir: right, mag: 5}
    "111001000": {next: 4, dir: right, mag: 5}
    "111001001": {next: 4, dir: right, mag: 5}
    "111001010": {next: 4, dir: right, mag: 5}
    "111001011": {next: 4, dir: right, mag: 5}
    "111001100": {next: 4, dir: right, mag: 5}
    "111001101": {next: 4, dir: right, mag: 5}
    "111001110": {next: 4, dir: right, mag: 5}
    "111001111": {next: 4, dir: right, mag: 5}
    "111010000": {next: 4, dir: right, mag: 5}
    "111010001": {next: 4, dir: right, mag: 5}
    "111010010": {next: 4, dir: right, mag: 5}
    "111010011": {next: 4, dir: right, mag: 5}
    "111010100": {next: 4, dir: right, mag: 5}
    "111010101": {next: 4, dir: right, mag: 5}
    "111010110": {next: 4, dir: right, mag: 5}
    "111010111": {next: 4, dir: right, mag: 5}
    "111011000": {next: 4, dir: right, mag: 5}
    "111011001": {next: 4, dir: right, mag: 5}
    "111011010": {next: 4, dir: right, mag: 5}
    "111011011": {next: 4, dir: right, mag: 5}
    "111011100": {next: 4, dir: right, mag: 5}
    "111011101": {next: 4, dir: right, mag: 5}
    "111011110": {next: 4, dir: right, mag: 5}
    "111011111": {next: 4, dir: right, mag: 5}
    "111100000": {next: 4, dir: right, mag: 5}
    "111100001": {next: 4, dir: right, mag: 5}
    "111100010": {next: 4, dir: right, mag: 5}
    "111100011": {next: 4, dir: right, mag: 5}
    "111100100": {next: 4, dir: right, mag: 5}
    "111100101": {next: 4, dir: right, mag: 5}
    "111100110": {next: 4, dir: right, mag: 5}
    "111100111": {next: 4, dir: right, mag: 5}
    "111101000": {next: 4, dir: right, mag: 5}
    "111101001": {next: 4, dir: right, mag: 5}
    "111101010": {next: 4, dir: right, mag: 5}
    "111101011": {next: 4, dir: right, mag: 5}
    "111101100": {next: 4, dir: right, mag: 5}
    "111101101": {next: 4, dir: right, mag: 5}
    "111101110": {next: 4, dir: right, mag: 5}
    "111101111": {next: 4, dir: right, mag: 5}
    "111110000": {next: 4, dir: right, mag: 5}
    "111110001": {next: 4, dir: right, mag: 5}
    "111110010": {next: 4, dir: right, mag: 5}
    "111110011": {next: 4, dir: right, mag: 5}
    "111110100": {next: 4, dir: right, mag: 5}
    "111110101": {next: 4, dir: right, mag: 5}
    "111110110": {next: 4, dir: right, mag: 5}
    "111110111": {next: 4, dir: right, mag: 5}
    "111111000": {next: 4, dir: right, mag: 5}
    "111111001": {next: 4, dir: right, mag: 5}
    "111111010": {next: 4, dir: right, mag: 5}
    "111111011": {next: 4, dir: right, mag: 5}
    "111111100": {next: 4, dir: right, mag: 5}
    "111111101": {next: 4, dir: right, mag: 5}
    "111111110": {next: 4, dir: right, mag: 5}
    "111111111": {next: 4, dir: right, mag: 5}
