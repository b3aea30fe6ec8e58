# The paper's hand-designed obstacle avoider (Savage et al., Fig. 4 and Table I).
layer: avoider
states: 12
inputs: [LS, RS]          # 1 = obstacle in front of that sensor; LS is the high address bit
notes: |
  States 0, 1, 2, 3 and 5 are the paper's Table I, bit for bit (tests/test_layer.py holds
  all 20 rows). Table I leaves out states 4 and 6-11; they follow the lab's public code
  (mnegretev/StochasticRobotBehaviorsHMM_IO): 3 BACK->4 TURN->0, 5 BACK->6 TURN->7 TURN->8
  FWD->9 FWD->10 TURN->11 TURN->0, states 1-11 ignoring the inputs. Table I turns state 2
  to the RIGHT, the mirror of the lab's code (which turns left there), so every turn here
  is the lab's turn mirrored the same way: 4 left, 6-7 right, 10-11 left. Turns use the
  paper's magnitude 0011; backward and forward moves use full scale 1111.
  See avoider_lab.yaml for the lab's orientation (turn away from the obstacle).
table:
  0:
    "00": {next: 0, dir: forward, mag: 15}   # clear: full step ahead
    "01": {next: 1, dir: forward, mag: 0}    # obstacle on the right: stop, then 1
    "10": {next: 3, dir: forward, mag: 0}    # obstacle on the left: stop, then 3
    "11": {next: 5, dir: forward, mag: 0}    # obstacle ahead: stop, then 5
  1: {any: {next: 2, dir: backward, mag: 15}}
  2: {any: {next: 0, dir: right, mag: 3}}
  3: {any: {next: 4, dir: backward, mag: 15}}
  4: {any: {next: 0, dir: left, mag: 3}}
  5: {any: {next: 6, dir: backward, mag: 15}}
  6: {any: {next: 7, dir: right, mag: 3}}
  7: {any: {next: 8, dir: right, mag: 3}}
  8: {any: {next: 9, dir: forward, mag: 15}}
  9: {any: {next: 10, dir: forward, mag: 15}}
  10: {any: {next: 11, dir: left, mag: 3}}
  11: {any: {next: 0, dir: left, mag: 3}}
