# The paper's robot with every input either of its robots had, plus goal sensors.
robot: paper
notes: |
  Ray i points at (i - 340.5) x 0.3515625 deg from the heading: ray 0 is the rightmost,
  ray 681 the leftmost. An input region bit is 1 when the mean of its rays is below the
  threshold (paper: S_a(i) = mean of s_j over the region). LS/RS are the paper's 2-input
  robot (left and right halves of a 90 deg front), FL/FR/L/R its 4-input robot (two 30 deg
  front regions and two side regions); a stack uses the bits it declares as sensors.
diameter: 0.10                 # m; the laser sits at the centre
laser:
  rays: 682                    # Hokuyo URG-04LX: 682 steps of 360/1024 deg = 239.8 deg
  step_deg: 0.3515625
  max_range: 4.0               # m (specified range; 5.6 m measured)
motion:                        # magnitude 15 = full scale, linear below (give 16 values to calibrate)
  advance: 0.10                # m
  turn_deg: 90
noise:                         # the lab simulator's settings
  range: {type: gaussian, scale: 0.01}     # each reading, sigma in m
  advance: {type: uniform, scale: 0.004}   # +-m on every translation
  turn: {type: uniform, scale: 0.039}      # +-rad on every rotation
goal_sensor: {ahead_deg: 15, behind_deg: 135}
inputs:
  LS: {region: [341, 128], threshold: 0.25}   # 0 .. +45 deg: left half of the front
  RS: {region: [213, 128], threshold: 0.25}   # -45 .. 0 deg: right half of the front
  FL: {region: [341, 85], threshold: 0.25}    # 0 .. +30 deg
  FR: {region: [256, 85], threshold: 0.25}    # -30 .. 0 deg
  L: {region: [512, 128], threshold: 0.20}    # +60 .. +105 deg: left side
  R: {region: [42, 128], threshold: 0.20}     # -105 .. -60 deg: right side
  GL: goal_left       # goal bearing more than 15 deg to the left (with GR: behind, > 135 deg)
  GR: goal_right
  AT: at_goal         # within the world's goal tolerance
