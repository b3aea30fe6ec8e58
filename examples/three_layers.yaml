# Three layers: arrive over avoid over seek, two suppressors in a chain.
stack: arrive-avoid-seek
notes: |
  seek (level 0) turns toward the goal bearing; avoid (level 1) takes over near
  obstacles; arrive (level 2) stops the robot at the goal. Every layer decides in the
  same tick: the suppressor chain is combinational, so the stack's latency is one tick
  however many layers it has.
sensors: {LS: 1, RS: 1, GL: 1, GR: 1, AT: 1}
actuators: {motors: motor}
layers:
  seek: {file: ../layers/seek.yaml}
  avoid: {file: ../layers/avoid.yaml}
  arrive: {file: ../layers/arrive.yaml}
nodes:
  s_avoid: {type: suppress, hold: 2}
  s_arrive: {type: suppress, hold: 0}
wires:
  - GL -> seek.GL
  - GR -> seek.GR
  - LS -> avoid.LS
  - RS -> avoid.RS
  - AT -> arrive.AT
  - seek -> s_avoid.in
  - avoid -> s_avoid.by
  - s_avoid -> s_arrive.in
  - arrive -> s_arrive.by
  - s_arrive -> motors
