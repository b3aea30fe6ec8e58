# One layer: the paper's hand-designed 12-state avoider drives the motors directly.
stack: paper-avoider
notes: The paper's Fig. 4 machine as a stack of one. Shows a layer file, sensor wires and an actuator.
sensors: {LS: 1, RS: 1}
actuators: {motors: motor}        # motor = dir[2] + mag[4]
layers:
  avoider: {file: ../layers/avoider_paper.yaml}
wires:
  - LS -> avoider.LS
  - RS -> avoider.RS
  - avoider -> motors
