# Two layers: avoid (level 1) suppresses wander (level 0) on the motor wire.
stack: avoid-over-wander
notes: |
  Brooks' first two levels. wander always sends a command; avoid is silent unless a
  sensor fires, and then replaces wander's command. The suppressor holds for 2 ticks
  after avoid's last message, so wander cannot cut into an escape manoeuvre.
sensors: {LS: 1, RS: 1}
actuators: {motors: motor}
layers:
  wander: {file: ../layers/wander.yaml}
  avoid: {file: ../layers/avoid.yaml}
nodes:
  s_avoid: {type: suppress, hold: 2}
wires:
  - LS -> avoid.LS
  - RS -> avoid.RS
  - wander -> s_avoid.in
  - avoid -> s_avoid.by
  - s_avoid -> motors
