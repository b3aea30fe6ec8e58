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
valid: stored
notes: 'Hand-designed wall follower with the DistBug leaving rule, written by make_follow.py: the GA''s
  starting point (evolve_follow.yaml, init: stack).'
table:
  0:
    "0000000": {next: 0, dir: forward, mag: 2, valid: false}
    "0000001": {next: 0, dir: forward, mag: 2, valid: false}
    "0000010": {next: 0, dir: forward, mag: 2, valid: false}
    "0000011": {next: 0, dir: forward, mag: 2, valid: false}
    "0000100": {next: 0, dir: forward, mag: 2, valid: false}
    "0000101": {next: 0, dir: forward, mag: 2, valid: false}
    "0000110": {next: 0, dir: forward, mag: 2, valid: false}
    "0000111": {next: 0, dir: forward, mag: 2, valid: false}
    "0001000": {next: 0, dir: forward, mag: 2, valid: false}
    "0001001": {next: 0, dir: forward, mag: 2, valid: false}
    "0001010": {next: 0, dir: forward, mag: 2, valid: false}
    "0001011": {next: 0, dir: forward, mag: 2, valid: false}
    "0001100": {next: 0, dir: forward, mag: 2, valid: false}
    "0001101": {next: 0, dir: forward, mag: 2, valid: false}
    "0001110": {next: 0, dir: forward, mag: 2, valid: false}
    "0001111": {next: 0, dir: forward, mag: 2, valid: false}
    "0010000": {next: 0, dir: forward, mag: 2, valid: false}
    "0010001": {next: 0, dir: forward, mag: 2, valid: false}
    "0010010": {next: 0, dir: forward, mag: 2, valid: false}
    "0010011": {next: 0, dir: forward, mag: 2, valid: false}
    "0010100": {next: 0, dir: forward, mag: 2, valid: false}
    "0010101": {next: 0, dir: forward, mag: 2, valid: false}
    "0010110": {next: 0, dir: forward, mag: 2, valid: false}
    "0010111": {next: 0, dir: forward, mag: 2, valid: false}
    "0011000": {next: 0, dir: forward, mag: 2, valid: false}
    "0011001": {next: 0, dir: forward, mag: 2, valid: false}
    "0011010": {next: 0, dir: forward, mag: 2, valid: false}
    "0011011": {next: 0, dir: forward, mag: 2, valid: false}
    "0011100": {next: 0, dir: forward, mag: 2, valid: false}
    "0011101": {next: 0, dir: forward, mag: 2, valid: false}
    "0011110": {next: 0, dir: forward, mag: 2, valid: false}
    "0011111": {next: 0, dir: forward, mag: 2, valid: false}
    "0100000": {next: 1, dir: left, mag: 10}
    "0100001": {next: 3, dir: right, mag: 10}
    "0100010": {next: 1, dir: left, mag: 10}
    "0100011": {next: 1, dir: left, mag: 10}
    "0100100": {next: 1, dir: left, mag: 10}
    "0100101": {next: 3, dir: right, mag: 10}
    "0100110": {next: 1, dir: left, mag: 10}
    "0100111": {next: 1, dir: left, mag: 10}
    "0101000": {next: 3, dir: right, mag: 10}
    "0101001": {next: 3, dir: right, mag: 10}
    "0101010": {next: 3, dir: right, mag: 10}
    "0101011": {next: 3, dir: right, mag: 10}
    "0101100": {next: 3, dir: right, mag: 10}
    "0101101": {next: 3, dir: right, mag: 10}
    "0101110": {next: 3, dir: right, mag: 10}
    "0101111": {next: 3, dir: right, mag: 10}
    "0110000": {next: 1, dir: left, mag: 10}
    "0110001": {next: 1, dir: left, mag: 10}
    "0110010": {next: 1, dir: left, mag: 10}
    "0110011": {next: 1, dir: left, mag: 10}
    "0110100": {next: 1, dir: left, mag: 10}
    "0110101": {next: 1, dir: left, mag: 10}
    "0110110": {next: 1, dir: left, mag: 10}
    "0110111": {next: 1, dir: left, mag: 10}
    "0111000": {next: 1, dir: left, mag: 10}
    "0111001": {next: 3, dir: right, mag: 10}
    "0111010": {next: 1, dir: left, mag: 10}
    "0111011": {next: 1, dir: left, mag: 10}
    "0111100": {next: 1, dir: left, mag: 10}
    "0111101": {next: 3, dir: right, mag: 10}
    "0111110": {next: 1, dir: left, mag: 10}
    "0111111": {next: 1, dir: left, mag: 10}
    "1000000": {next: 1, dir: left, mag: 10}
    "1000001": {next: 3, dir: right, mag: 10}
    "1000010": {next: 1, dir: left, mag: 10}
    "1000011": {next: 1, dir: left, mag: 10}
    "1000100": {next: 1, dir: left, mag: 10}
    "1000101": {next: 3, dir: right, mag: 10}
    "1000110": {next: 1, dir: left, mag: 10}
    "1000111": {next: 1, dir: left, mag: 10}
    "1001000": {next: 3, dir: right, mag: 10}
    "1001001": {next: 3, dir: right, mag: 10}
    "1001010": {next: 3, dir: right, mag: 10}
    "1001011": {next: 3, dir: right, mag: 10}
    "1001100": {next: 3, dir: right, mag: 10}
    "1001101": {next: 3, dir: right, mag: 10}
    "1001110": {next: 3, dir: right, mag: 10}
    "1001111": {next: 3, dir: right, mag: 10}
    "1010000": {next: 1, dir: left, mag: 10}
    "1010001": {next: 1, dir: left, mag: 10}
    "1010010": {next: 1, dir: left, mag: 10}
    "1010011": {next: 1, dir: left, mag: 10}
    "1010100": {next: 1, dir: left, mag: 10}
    "1010101": {next: 1, dir: left, mag: 10}
    "1010110": {next: 1, dir: left, mag: 10}
    "1010111": {next: 1, dir: left, mag: 10}
    "1011000": {next: 1, dir: left, mag: 10}
    "1011001": {next: 3, dir: right, mag: 10}
    "1011010": {next: 1, dir: left, mag: 10}
    "1011011": {next: 1, dir: left, mag: 10}
    "1011100": {next: 1, dir: left, mag: 10}
    "1011101": {next: 3, dir: right, mag: 10}
    "1011110": {next: 1, dir: left, mag: 10}
    "1011111": {next: 1, dir: left, mag: 10}
    "1100000": {next: 1, dir: left, mag: 10}
    "1100001": {next: 3, dir: right, mag: 10}
    "1100010": {next: 1, dir: left, mag: 10}
    "1100011": {next: 1, dir: left, mag: 10}
    "1100100": {next: 1, dir: left, mag: 10}
    "1100101": {next: 3, dir: right, mag: 10}
    "1100110": {next: 1, dir: left, mag: 10}
    "1100111": {next: 1, dir: left, mag: 10}
    "1101000": {next: 3, dir: right, mag: 10}
    "1101001": {next: 3, dir: right, mag: 10}
    "1101010": {next: 3, dir: right, mag: 10}
    "1101011": {next: 3, dir: right, mag: 10}
    "1101100": {next: 3, dir: right, mag: 10}
    "1101101": {next: 3, dir: right, mag: 10}
    "1101110": {next: 3, dir: right, mag: 10}
    "1101111": {next: 3, dir: right, mag: 10}
    "1110000": {next: 1, dir: left, mag: 10}
    "1110001": {next: 1, dir: left, mag: 10}
    "1110010": {next: 1, dir: left, mag: 10}
    "1110011": {next: 1, dir: left, mag: 10}
    "1110100": {next: 1, dir: left, mag: 10}
    "1110101": {next: 1, dir: left, mag: 10}
    "1110110": {next: 1, dir: left, mag: 10}
    "1110111": {next: 1, dir: left, mag: 10}
    "1111000": {next: 1, dir: left, mag: 10}
    "1111001": {next: 3, dir: right, mag: 10}
    "1111010": {next: 1, dir: left, mag: 10}
    "1111011": {next: 1, dir: left, mag: 10}
    "1111100": {next: 1, dir: left, mag: 10}
    "1111101": {next: 3, dir: right, mag: 10}
    "1111110": {next: 1, dir: left, mag: 10}
    "1111111": {next: 1, dir: left, mag: 10}
  1:
    "0000000": {next: 2, dir: right, mag: 12}
    "0000001": {next: 2, dir: right, mag: 12}
    "0000010": {next: 2, dir: right, mag: 12}
    "0000011": {next: 2, dir: right, mag: 12}
    "0000100": {next: 0, dir: forward, mag: 2, valid: false}
    "0000101": {next: 0, dir: forward, mag: 2, valid: false}
    "0000110": {next: 0, dir: forward, mag: 2, valid: false}
    "0000111": {next: 0, dir: forward, mag: 2, valid: false}
    "0001000": {next: 2, dir: right, mag: 12}
    "0001001": {next: 2, dir: right, mag: 12}
    "0001010": {next: 2, dir: right, mag: 12}
    "0001011": {next: 2, dir: right, mag: 12}
    "0001100": {next: 0, dir: forward, mag: 2, valid: false}
    "0001101": {next: 0, dir: forward, mag: 2, valid: false}
    "0001110": {next: 0, dir: forward, mag: 2, valid: false}
    "0001111": {next: 0, dir: forward, mag: 2, valid: false}
    "0010000": {next: 1, dir: forward, mag: 15}
    "0010001": {next: 1, dir: forward, mag: 15}
    "0010010": {next: 1, dir: forward, mag: 15}
    "0010011": {next: 1, dir: forward, mag: 15}
    "0010100": {next: 0, dir: forward, mag: 2, valid: false}
    "0010101": {next: 0, dir: forward, mag: 2, valid: false}
    "0010110": {next: 0, dir: forward, mag: 2, valid: false}
    "0010111": {next: 0, dir: forward, mag: 2, valid: false}
    "0011000": {next: 1, dir: forward, mag: 15}
    "0011001": {next: 1, dir: forward, mag: 15}
    "0011010": {next: 1, dir: forward, mag: 15}
    "0011011": {next: 1, dir: forward, mag: 15}
    "0011100": {next: 0, dir: forward, mag: 2, valid: false}
    "0011101": {next: 0, dir: forward, mag: 2, valid: false}
    "0011110": {next: 0, dir: forward, mag: 2, valid: false}
    "0011111": {next: 0, dir: forward, mag: 2, valid: false}
    "0100000": {next: 1, dir: left, mag: 10}
    "0100001": {next: 1, dir: left, mag: 10}
    "0100010": {next: 1, dir: left, mag: 10}
    "0100011": {next: 1, dir: left, mag: 10}
    "0100100": {next: 1, dir: left, mag: 10}
    "0100101": {next: 1, dir: left, mag: 10}
    "0100110": {next: 1, dir: left, mag: 10}
    "0100111": {next: 1, dir: left, mag: 10}
    "0101000": {next: 1, dir: left, mag: 10}
    "0101001": {next: 1, dir: left, mag: 10}
    "0101010": {next: 1, dir: left, mag: 10}
    "0101011": {next: 1, dir: left, mag: 10}
    "0101100": {next: 1, dir: left, mag: 10}
    "0101101": {next: 1, dir: left, mag: 10}
    "0101110": {next: 1, dir: left, mag: 10}
    "0101111": {next: 1, dir: left, mag: 10}
    "0110000": {next: 1, dir: left, mag: 10}
    "0110001": {next: 1, dir: left, mag: 10}
    "0110010": {next: 1, dir: left, mag: 10}
    "0110011": {next: 1, dir: left, mag: 10}
    "0110100": {next: 1, dir: left, mag: 10}
    "0110101": {next: 1, dir: left, mag: 10}
    "0110110": {next: 1, dir: left, mag: 10}
    "0110111": {next: 1, dir: left, mag: 10}
    "0111000": {next: 1, dir: left, mag: 10}
    "0111001": {next: 1, dir: left, mag: 10}
    "0111010": {next: 1, dir: left, mag: 10}
    "0111011": {next: 1, dir: left, mag: 10}
    "0111100": {next: 1, dir: left, mag: 10}
    "0111101": {next: 1, dir: left, mag: 10}
    "0111110": {next: 1, dir: left, mag: 10}
    "0111111": {next: 1, dir: left, mag: 10}
    "1000000": {next: 1, dir: left, mag: 10}
    "1000001": {next: 1, dir: left, mag: 10}
    "1000010": {next: 1, dir: left, mag: 10}
    "1000011": {next: 1, dir: left, mag: 10}
    "1000100": {next: 1, dir: left, mag: 10}
    "1000101": {next: 1, dir: left, mag: 10}
    "1000110": {next: 1, dir: left, mag: 10}
    "1000111": {next: 1, dir: left, mag: 10}
    "1001000": {next: 1, dir: left, mag: 10}
    "1001001": {next: 1, dir: left, mag: 10}
    "1001010": {next: 1, dir: left, mag: 10}
    "1001011": {next: 1, dir: left, mag: 10}
    "1001100": {next: 1, dir: left, mag: 10}
    "1001101": {next: 1, dir: left, mag: 10}
    "1001110": {next: 1, dir: left, mag: 10}
    "1001111": {next: 1, dir: left, mag: 10}
    "1010000": {next: 1, dir: left, mag: 10}
    "1010001": {next: 1, dir: left, mag: 10}
    "1010010": {next: 1, dir: left, mag: 10}
    "1010011": {next: 1, dir: left, mag: 10}
    "1010100": {next: 1, dir: left, mag: 10}
    "1010101": {next: 1, dir: left, mag: 10}
    "1010110": {next: 1, dir: left, mag: 10}
    "1010111": {next: 1, dir: left, mag: 10}
    "1011000": {next: 1, dir: left, mag: 10}
    "1011001": {next: 1, dir: left, mag: 10}
    "1011010": {next: 1, dir: left, mag: 10}
    "1011011": {next: 1, dir: left, mag: 10}
    "1011100": {next: 1, dir: left, mag: 10}
    "1011101": {next: 1, dir: left, mag: 10}
    "1011110": {next: 1, dir: left, mag: 10}
    "1011111": {next: 1, dir: left, mag: 10}
    "1100000": {next: 1, dir: left, mag: 10}
    "1100001": {next: 1, dir: left, mag: 10}
    "1100010": {next: 1, dir: left, mag: 10}
    "1100011": {next: 1, dir: left, mag: 10}
    "1100100": {next: 1, dir: left, mag: 10}
    "1100101": {next: 1, dir: left, mag: 10}
    "1100110": {next: 1, dir: left, mag: 10}
    "1100111": {next: 1, dir: left, mag: 10}
    "1101000": {next: 1, dir: left, mag: 10}
    "1101001": {next: 1, dir: left, mag: 10}
    "1101010": {next: 1, dir: left, mag: 10}
    "1101011": {next: 1, dir: left, mag: 10}
    "1101100": {next: 1, dir: left, mag: 10}
    "1101101": {next: 1, dir: left, mag: 10}
    "1101110": {next: 1, dir: left, mag: 10}
    "1101111": {next: 1, dir: left, mag: 10}
    "1110000": {next: 1, dir: left, mag: 10}
    "1110001": {next: 1, dir: left, mag: 10}
    "1110010": {next: 1, dir: left, mag: 10}
    "1110011": {next: 1, dir: left, mag: 10}
    "1110100": {next: 1, dir: left, mag: 10}
    "1110101": {next: 1, dir: left, mag: 10}
    "1110110": {next: 1, dir: left, mag: 10}
    "1110111": {next: 1, dir: left, mag: 10}
    "1111000": {next: 1, dir: left, mag: 10}
    "1111001": {next: 1, dir: left, mag: 10}
    "1111010": {next: 1, dir: left, mag: 10}
    "1111011": {next: 1, dir: left, mag: 10}
    "1111100": {next: 1, dir: left, mag: 10}
    "1111101": {next: 1, dir: left, mag: 10}
    "1111110": {next: 1, dir: left, mag: 10}
    "1111111": {next: 1, dir: left, mag: 10}
  2:
    "0000000": {next: 1, dir: forward, mag: 15}
    "0000001": {next: 1, dir: forward, mag: 15}
    "0000010": {next: 1, dir: forward, mag: 15}
    "0000011": {next: 1, dir: forward, mag: 15}
    "0000100": {next: 0, dir: forward, mag: 2, valid: false}
    "0000101": {next: 0, dir: forward, mag: 2, valid: false}
    "0000110": {next: 0, dir: forward, mag: 2, valid: false}
    "0000111": {next: 0, dir: forward, mag: 2, valid: false}
    "0001000": {next: 1, dir: forward, mag: 15}
    "0001001": {next: 1, dir: forward, mag: 15}
    "0001010": {next: 1, dir: forward, mag: 15}
    "0001011": {next: 1, dir: forward, mag: 15}
    "0001100": {next: 0, dir: forward, mag: 2, valid: false}
    "0001101": {next: 0, dir: forward, mag: 2, valid: false}
    "0001110": {next: 0, dir: forward, mag: 2, valid: false}
    "0001111": {next: 0, dir: forward, mag: 2, valid: false}
    "0010000": {next: 1, dir: forward, mag: 15}
    "0010001": {next: 1, dir: forward, mag: 15}
    "0010010": {next: 1, dir: forward, mag: 15}
    "0010011": {next: 1, dir: forward, mag: 15}
    "0010100": {next: 0, dir: forward, mag: 2, valid: false}
    "0010101": {next: 0, dir: forward, mag: 2, valid: false}
    "0010110": {next: 0, dir: forward, mag: 2, valid: false}
    "0010111": {next: 0, dir: forward, mag: 2, valid: false}
    "0011000": {next: 1, dir: forward, mag: 15}
    "0011001": {next: 1, dir: forward, mag: 15}
    "0011010": {next: 1, dir: forward, mag: 15}
    "0011011": {next: 1, dir: forward, mag: 15}
    "0011100": {next: 0, dir: forward, mag: 2, valid: false}
    "0011101": {next: 0, dir: forward, mag: 2, valid: false}
    "0011110": {next: 0, dir: forward, mag: 2, valid: false}
    "0011111": {next: 0, dir: forward, mag: 2, valid: false}
    "0100000": {next: 2, dir: left, mag: 5}
    "0100001": {next: 2, dir: left, mag: 5}
    "0100010": {next: 2, dir: left, mag: 5}
    "0100011": {next: 2, dir: left, mag: 5}
    "0100100": {next: 2, dir: left, mag: 5}
    "0100101": {next: 2, dir: left, mag: 5}
    "0100110": {next: 2, dir: left, mag: 5}
    "0100111": {next: 2, dir: left, mag: 5}
    "0101000": {next: 2, dir: left, mag: 5}
    "0101001": {next: 2, dir: left, mag: 5}
    "0101010": {next: 2, dir: left, mag: 5}
    "0101011": {next: 2, dir: left, mag: 5}
    "0101100": {next: 2, dir: left, mag: 5}
    "0101101": {next: 2, dir: left, mag: 5}
    "0101110": {next: 2, dir: left, mag: 5}
    "0101111": {next: 2, dir: left, mag: 5}
    "0110000": {next: 2, dir: left, mag: 5}
    "0110001": {next: 2, dir: left, mag: 5}
    "0110010": {next: 2, dir: left, mag: 5}
    "0110011": {next: 2, dir: left, mag: 5}
    "0110100": {next: 2, dir: left, mag: 5}
    "0110101": {next: 2, dir: left, mag: 5}
    "0110110": {next: 2, dir: left, mag: 5}
    "0110111": {next: 2, dir: left, mag: 5}
    "0111000": {next: 2, dir: left, mag: 5}
    "0111001": {next: 2, dir: left, mag: 5}
    "0111010": {next: 2, dir: left, mag: 5}
    "0111011": {next: 2, dir: left, mag: 5}
    "0111100": {next: 2, dir: left, mag: 5}
    "0111101": {next: 2, dir: left, mag: 5}
    "0111110": {next: 2, dir: left, mag: 5}
    "0111111": {next: 2, dir: left, mag: 5}
    "1000000": {next: 2, dir: left, mag: 5}
    "1000001": {next: 2, dir: left, mag: 5}
    "1000010": {next: 2, dir: left, mag: 5}
    "1000011": {next: 2, dir: left, mag: 5}
    "1000100": {next: 2, dir: left, mag: 5}
    "1000101": {next: 2, dir: left, mag: 5}
    "1000110": {next: 2, dir: left, mag: 5}
    "1000111": {next: 2, dir: left, mag: 5}
    "1001000": {next: 2, dir: left, mag: 5}
    "1001001": {next: 2, dir: left, mag: 5}
    "1001010": {next: 2, dir: left, mag: 5}
    "1001011": {next: 2, dir: left, mag: 5}
    "1001100": {next: 2, dir: left, mag: 5}
    "1001101": {next: 2, dir: left, mag: 5}
    "1001110": {next: 2, dir: left, mag: 5}
    "1001111": {next: 2, dir: left, mag: 5}
    "1010000": {next: 2, dir: left, mag: 5}
    "1010001": {next: 2, dir: left, mag: 5}
    "1010010": {next: 2, dir: left, mag: 5}
    "1010011": {next: 2, dir: left, mag: 5}
    "1010100": {next: 2, dir: left, mag: 5}
    "1010101": {next: 2, dir: left, mag: 5}
    "1010110": {next: 2, dir: left, mag: 5}
    "1010111": {next: 2, dir: left, mag: 5}
    "1011000": {next: 2, dir: left, mag: 5}
    "1011001": {next: 2, dir: left, mag: 5}
    "1011010": {next: 2, dir: left, mag: 5}
    "1011011": {next: 2, dir: left, mag: 5}
    "1011100": {next: 2, dir: left, mag: 5}
    "1011101": {next: 2, dir: left, mag: 5}
    "1011110": {next: 2, dir: left, mag: 5}
    "1011111": {next: 2, dir: left, mag: 5}
    "1100000": {next: 2, dir: left, mag: 5}
    "1100001": {next: 2, dir: left, mag: 5}
    "1100010": {next: 2, dir: left, mag: 5}
    "1100011": {next: 2, dir: left, mag: 5}
    "1100100": {next: 2, dir: left, mag: 5}
    "1100101": {next: 2, dir: left, mag: 5}
    "1100110": {next: 2, dir: left, mag: 5}
    "1100111": {next: 2, dir: left, mag: 5}
    "1101000": {next: 2, dir: left, mag: 5}
    "1101001": {next: 2, dir: left, mag: 5}
    "1101010": {next: 2, dir: left, mag: 5}
    "1101011": {next: 2, dir: left, mag: 5}
    "1101100": {next: 2, dir: left, mag: 5}
    "1101101": {next: 2, dir: left, mag: 5}
    "1101110": {next: 2, dir: left, mag: 5}
    "1101111": {next: 2, dir: left, mag: 5}
    "1110000": {next: 2, dir: left, mag: 5}
    "1110001": {next: 2, dir: left, mag: 5}
    "1110010": {next: 2, dir: left, mag: 5}
    "1110011": {next: 2, dir: left, mag: 5}
    "1110100": {next: 2, dir: left, mag: 5}
    "1110101": {next: 2, dir: left, mag: 5}
    "1110110": {next: 2, dir: left, mag: 5}
    "1110111": {next: 2, dir: left, mag: 5}
    "1111000": {next: 2, dir: left, mag: 5}
    "1111001": {next: 2, dir: left, mag: 5}
    "1111010": {next: 2, dir: left, mag: 5}
    "1111011": {next: 2, dir: left, mag: 5}
    "1111100": {next: 2, dir: left, mag: 5}
    "1111101": {next: 2, dir: left, mag: 5}
    "1111110": {next: 2, dir: left, mag: 5}
    "1111111": {next: 2, dir: left, mag: 5}
  3:
    "0000000": {next: 4, dir: left, mag: 12}
    "0000001": {next: 4, dir: left, mag: 12}
    "0000010": {next: 4, dir: left, mag: 12}
    "0000011": {next: 4, dir: left, mag: 12}
    "0000100": {next: 0, dir: forward, mag: 2, valid: false}
    "0000101": {next: 0, dir: forward, mag: 2, valid: false}
    "0000110": {next: 0, dir: forward, mag: 2, valid: false}
    "0000111": {next: 0, dir: forward, mag: 2, valid: false}
    "0001000": {next: 3, dir: forward, mag: 15}
    "0001001": {next: 3, dir: forward, mag: 15}
    "0001010": {next: 3, dir: forward, mag: 15}
    "0001011": {next: 3, dir: forward, mag: 15}
    "0001100": {next: 0, dir: forward, mag: 2, valid: false}
    "0001101": {next: 0, dir: forward, mag: 2, valid: false}
    "0001110": {next: 0, dir: forward, mag: 2, valid: false}
    "0001111": {next: 0, dir: forward, mag: 2, valid: false}
    "0010000": {next: 4, dir: left, mag: 12}
    "0010001": {next: 4, dir: left, mag: 12}
    "0010010": {next: 4, dir: left, mag: 12}
    "0010011": {next: 4, dir: left, mag: 12}
    "0010100": {next: 0, dir: forward, mag: 2, valid: false}
    "0010101": {next: 0, dir: forward, mag: 2, valid: false}
    "0010110": {next: 0, dir: forward, mag: 2, valid: false}
    "0010111": {next: 0, dir: forward, mag: 2, valid: false}
    "0011000": {next: 3, dir: forward, mag: 15}
    "0011001": {next: 3, dir: forward, mag: 15}
    "0011010": {next: 3, dir: forward, mag: 15}
    "0011011": {next: 3, dir: forward, mag: 15}
    "0011100": {next: 0, dir: forward, mag: 2, valid: false}
    "0011101": {next: 0, dir: forward, mag: 2, valid: false}
    "0011110": {next: 0, dir: forward, mag: 2, valid: false}
    "0011111": {next: 0, dir: forward, mag: 2, valid: false}
    "0100000": {next: 3, dir: right, mag: 10}
    "0100001": {next: 3, dir: right, mag: 10}
    "0100010": {next: 3, dir: right, mag: 10}
    "0100011": {next: 3, dir: right, mag: 10}
    "0100100": {next: 3, dir: right, mag: 10}
    "0100101": {next: 3, dir: right, mag: 10}
    "0100110": {next: 3, dir: right, mag: 10}
    "0100111": {next: 3, dir: right, mag: 10}
    "0101000": {next: 3, dir: right, mag: 10}
    "0101001": {next: 3, dir: right, mag: 10}
    "0101010": {next: 3, dir: right, mag: 10}
    "0101011": {next: 3, dir: right, mag: 10}
    "0101100": {next: 3, dir: right, mag: 10}
    "0101101": {next: 3, dir: right, mag: 10}
    "0101110": {next: 3, dir: right, mag: 10}
    "0101111": {next: 3, dir: right, mag: 10}
    "0110000": {next: 3, dir: right, mag: 10}
    "0110001": {next: 3, dir: right, mag: 10}
    "0110010": {next: 3, dir: right, mag: 10}
    "0110011": {next: 3, dir: right, mag: 10}
    "0110100": {next: 3, dir: right, mag: 10}
    "0110101": {next: 3, dir: right, mag: 10}
    "0110110": {next: 3, dir: right, mag: 10}
    "0110111": {next: 3, dir: right, mag: 10}
    "0111000": {next: 3, dir: right, mag: 10}
    "0111001": {next: 3, dir: right, mag: 10}
    "0111010": {next: 3, dir: right, mag: 10}
    "0111011": {next: 3, dir: right, mag: 10}
    "0111100": {next: 3, dir: right, mag: 10}
    "0111101": {next: 3, dir: right, mag: 10}
    "0111110": {next: 3, dir: right, mag: 10}
    "0111111": {next: 3, dir: right, mag: 10}
    "1000000": {next: 3, dir: right, mag: 10}
    "1000001": {next: 3, dir: right, mag: 10}
    "1000010": {next: 3, dir: right, mag: 10}
    "1000011": {next: 3, dir: right, mag: 10}
    "1000100": {next: 3, dir: right, mag: 10}
    "1000101": {next: 3, dir: right, mag: 10}
    "1000110": {next: 3, dir: right, mag: 10}
    "1000111": {next: 3, dir: right, mag: 10}
    "1001000": {next: 3, dir: right, mag: 10}
    "1001001": {next: 3, dir: right, mag: 10}
    "1001010": {next: 3, dir: right, mag: 10}
    "1001011": {next: 3, dir: right, mag: 10}
    "1001100": {next: 3, dir: right, mag: 10}
    "1001101": {next: 3, dir: right, mag: 10}
    "1001110": {next: 3, dir: right, mag: 10}
    "1001111": {next: 3, dir: right, mag: 10}
    "1010000": {next: 3, dir: right, mag: 10}
    "1010001": {next: 3, dir: right, mag: 10}
    "1010010": {next: 3, dir: right, mag: 10}
    "1010011": {next: 3, dir: right, mag: 10}
    "1010100": {next: 3, dir: right, mag: 10}
    "1010101": {next: 3, dir: right, mag: 10}
    "1010110": {next: 3, dir: right, mag: 10}
    "1010111": {next: 3, dir: right, mag: 10}
    "1011000": {next: 3, dir: right, mag: 10}
    "1011001": {next: 3, dir: right, mag: 10}
    "1011010": {next: 3, dir: right, mag: 10}
    "1011011": {next: 3, dir: right, mag: 10}
    "1011100": {next: 3, dir: right, mag: 10}
    "1011101": {next: 3, dir: right, mag: 10}
    "1011110": {next: 3, dir: right, mag: 10}
    "1011111": {next: 3, dir: right, mag: 10}
    "1100000": {next: 3, dir: right, mag: 10}
    "1100001": {next: 3, dir: right, mag: 10}
    "1100010": {next: 3, dir: right, mag: 10}
    "1100011": {next: 3, dir: right, mag: 10}
    "1100100": {next: 3, dir: right, mag: 10}
    "1100101": {next: 3, dir: right, mag: 10}
    "1100110": {next: 3, dir: right, mag: 10}
    "1100111": {next: 3, dir: right, mag: 10}
    "1101000": {next: 3, dir: right, mag: 10}
    "1101001": {next: 3, dir: right, mag: 10}
    "1101010": {next: 3, dir: right, mag: 10}
    "1101011": {next: 3, dir: right, mag: 10}
    "1101100": {next: 3, dir: right, mag: 10}
    "1101101": {next: 3, dir: right, mag: 10}
    "1101110": {next: 3, dir: right, mag: 10}
    "1101111": {next: 3, dir: right, mag: 10}
    "1110000": {next: 3, dir: right, mag: 10}
    "1110001": {next: 3, dir: right, mag: 10}
    "1110010": {next: 3, dir: right, mag: 10}
    "1110011": {next: 3, dir: right, mag: 10}
    "1110100": {next: 3, dir: right, mag: 10}
    "1110101": {next: 3, dir: right, mag: 10}
    "1110110": {next: 3, dir: right, mag: 10}
    "1110111": {next: 3, dir: right, mag: 10}
    "1111000": {next: 3, dir: right, mag: 10}
    "1111001": {next: 3, dir: right, mag: 10}
    "1111010": {next: 3, dir: right, mag: 10}
    "1111011": {next: 3, dir: right, mag: 10}
    "1111100": {next: 3, dir: right, mag: 10}
    "1111101": {next: 3, dir: right, mag: 10}
    "1111110": {next: 3, dir: right, mag: 10}
    "1111111": {next: 3, dir: right, mag: 10}
  4:
    "0000000": {next: 3, dir: forward, mag: 15}
    "0000001": {next: 3, dir: forward, mag: 15}
    "0000010": {next: 3, dir: forward, mag: 15}
    "0000011": {next: 3, dir: forward, mag: 15}
    "0000100": {next: 0, dir: forward, mag: 2, valid: false}
    "0000101": {next: 0, dir: forward, mag: 2, valid: false}
    "0000110": {next: 0, dir: forward, mag: 2, valid: false}
    "0000111": {next: 0, dir: forward, mag: 2, valid: false}
    "0001000": {next: 3, dir: forward, mag: 15}
    "0001001": {next: 3, dir: forward, mag: 15}
    "0001010": {next: 3, dir: forward, mag: 15}
    "0001011": {next: 3, dir: forward, mag: 15}
    "0001100": {next: 0, dir: forward, mag: 2, valid: false}
    "0001101": {next: 0, dir: forward, mag: 2, valid: false}
    "0001110": {next: 0, dir: forward, mag: 2, valid: false}
    "0001111": {next: 0, dir: forward, mag: 2, valid: false}
    "0010000": {next: 3, dir: forward, mag: 15}
    "0010001": {next: 3, dir: forward, mag: 15}
    "0010010": {next: 3, dir: forward, mag: 15}
    "0010011": {next: 3, dir: forward, mag: 15}
    "0010100": {next: 0, dir: forward, mag: 2, valid: false}
    "0010101": {next: 0, dir: forward, mag: 2, valid: false}
    "0010110": {next: 0, dir: forward, mag: 2, valid: false}
    "0010111": {next: 0, dir: forward, mag: 2, valid: false}
    "0011000": {next: 3, dir: forward, mag: 15}
    "0011001": {next: 3, dir: forward, mag: 15}
    "0011010": {next: 3, dir: forward, mag: 15}
    "0011011": {next: 3, dir: forward, mag: 15}
    "0011100": {next: 0, dir: forward, mag: 2, valid: false}
    "0011101": {next: 0, dir: forward, mag: 2, valid: false}
    "0011110": {next: 0, dir: forward, mag: 2, valid: false}
    "0011111": {next: 0, dir: forward, mag: 2, valid: false}
    "0100000": {next: 4, dir: right, mag: 5}
    "0100001": {next: 4, dir: right, mag: 5}
    "0100010": {next: 4, dir: right, mag: 5}
    "0100011": {next: 4, dir: right, mag: 5}
    "0100100": {next: 4, dir: right, mag: 5}
    "0100101": {next: 4, dir: right, mag: 5}
    "0100110": {next: 4, dir: right, mag: 5}
    "0100111": {next: 4, dir: right, mag: 5}
    "0101000": {next: 4, dir: right, mag: 5}
    "0101001": {next: 4, dir: right, mag: 5}
    "0101010": {next: 4, dir: right, mag: 5}
    "0101011": {next: 4, dir: right, mag: 5}
    "0101100": {next: 4, dir: right, mag: 5}
    "0101101": {next: 4, dir: right, mag: 5}
    "0101110": {next: 4, dir: right, mag: 5}
    "0101111": {next: 4, dir: right, mag: 5}
    "0110000": {next: 4, dir: right, mag: 5}
    "0110001": {next: 4, dir: right, mag: 5}
    "0110010": {next: 4, dir: right, mag: 5}
    "0110011": {next: 4, dir: right, mag: 5}
    "0110100": {next: 4, dir: right, mag: 5}
    "0110101": {next: 4, dir: right, mag: 5}
    "0110110": {next: 4, dir: right, mag: 5}
    "0110111": {next: 4, dir: right, mag: 5}
    "0111000": {next: 4, dir: right, mag: 5}
    "0111001": {next: 4, dir: right, mag: 5}
    "0111010": {next: 4, dir: right, mag: 5}
    "0111011": {next: 4, dir: right, mag: 5}
    "0111100": {next: 4, dir: right, mag: 5}
    "0111101": {next: 4, dir: right, mag: 5}
    "0111110": {next: 4, dir: right, mag: 5}
    "0111111": {next: 4, dir: right, mag: 5}
    "1000000": {next: 4, dir: right, mag: 5}
    "1000001": {next: 4, dir: right, mag: 5}
    "1000010": {next: 4, dir: right, mag: 5}
    "1000011": {next: 4, dir: right, mag: 5}
    "1000100": {next: 4, dir: right, mag: 5}
    "1000101": {next: 4, dir: right, mag: 5}
    "1000110": {next: 4, dir: right, mag: 5}
    "1000111": {next: 4, dir: right, mag: 5}
    "1001000": {next: 4, dir: right, mag: 5}
    "1001001": {next: 4, dir: right, mag: 5}
    "1001010": {next: 4, dir: right, mag: 5}
    "1001011": {next: 4, dir: right, mag: 5}
    "1001100": {next: 4, dir: right, mag: 5}
    "1001101": {next: 4, dir: right, mag: 5}
    "1001110": {next: 4, dir: right, mag: 5}
    "1001111": {next: 4, dir: right, mag: 5}
    "1010000": {next: 4, dir: right, mag: 5}
    "1010001": {next: 4, dir: right, mag: 5}
    "1010010": {next: 4, dir: right, mag: 5}
    "1010011": {next: 4, dir: right, mag: 5}
    "1010100": {next: 4, dir: right, mag: 5}
    "1010101": {next: 4, dir: right, mag: 5}
    "1010110": {next: 4, dir: right, mag: 5}
    "1010111": {next: 4, dir: right, mag: 5}
    "1011000": {next: 4, dir: right, mag: 5}
    "1011001": {next: 4, dir: right, mag: 5}
    "1011010": {next: 4, dir: right, mag: 5}
    "1011011": {next: 4, dir: right, mag: 5}
    "1011100": {next: 4, dir: right, mag: 5}
    "1011101": {next: 4, dir: right, mag: 5}
    "1011110": {next: 4, dir: right, mag: 5}
    "1011111": {next: 4, dir: right, mag: 5}
    "1100000": {next: 4, dir: right, mag: 5}
    "1100001": {next: 4, dir: right, mag: 5}
    "1100010": {next: 4, dir: right, mag: 5}
    "1100011": {next: 4, dir: right, mag: 5}
    "1100100": {next: 4, dir: right, mag: 5}
    "1100101": {next: 4, dir: right, mag: 5}
    "1100110": {next: 4, dir: right, mag: 5}
    "1100111": {next: 4, dir: right, mag: 5}
    "1101000": {next: 4, dir: right, mag: 5}
    "1101001": {next: 4, dir: right, mag: 5}
    "1101010": {next: 4, dir: right, mag: 5}
    "1101011": {next: 4, dir: right, mag: 5}
    "1101100": {next: 4, dir: right, mag: 5}
    "1101101": {next: 4, dir: right, mag: 5}
    "1101110": {next: 4, dir: right, mag: 5}
    "1101111": {next: 4, dir: right, mag: 5}
    "1110000": {next: 4, dir: right, mag: 5}
    "1110001": {next: 4, dir: right, mag: 5}
    "1110010": {next: 4, dir: right, mag: 5}
    "1110011": {next: 4, dir: right, mag: 5}
    "1110100": {next: 4, dir: right, mag: 5}
    "1110101": {next: 4, dir: right, mag: 5}
    "1110110": {next: 4, dir: right, mag: 5}
    "1110111": {next: 4, dir: right, mag: 5}
    "1111000": {next: 4, dir: right, mag: 5}
    "1111001": {next: 4, dir: right, mag: 5}
    "1111010": {next: 4, dir: right, mag: 5}
    "1111011": {next: 4, dir: right, mag: 5}
    "1111100": {next: 4, dir: right, mag: 5}
    "1111101": {next: 4, dir: right, mag: 5}
    "1111110": {next: 4, dir: right, mag: 5}
    "1111111": {next: 4, dir: right, mag: 5}
