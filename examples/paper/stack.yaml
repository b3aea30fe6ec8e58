# The paper's hand-designed 12-state avoider on the paper robot, in the paper's world.
stack: paper-avoider
robot: paper
notes: |
  The avoider only avoids: it has no goal seeking, so it is the baseline an evolved
  layer is compared with. With the paper robot's regions (LS = left half of the front,
  RS = right half; 01 = obstacle on the right) the lab's orientation turns away from the
  obstacle, so this uses ../../layers/avoider_lab.yaml. The paper's Table I
  (avoider_paper.yaml) turns right on 01, i.e. toward the obstacle under this convention.
sensors: {LS: 1, RS: 1}
actuators: {motors: motor}
layers:
  avoider: {file: ../../layers/avoider_lab.yaml}
wires:
  - LS -> avoider.LS
  - RS -> avoider.RS
  - avoider -> motors
