# A robot for navigation in unseen worlds: min-reduced regions, so a box corner is seen.
# Why min: a region *mean* is blind to corners. A corner fills a few rays of a wide region,
# the far readings beside it lift the mean above the threshold, and the robot pushes against
# the corner for hundreds of ticks. The nearest reading (min) sees it; with 682 rays and
# 1 cm range noise a single short reading is rare enough that min needs no quantile guard.
robot: nav
diameter: 0.10                 # m; the laser sits at the centre
laser:
  rays: 682                    # Hokuyo URG-04LX: 682 steps of 360/1024 deg = 239.8 deg
  step_deg: 0.3515625
  max_range: 4.0
motion:
  advance: 0.10                # m at magnitude 15
  turn_deg: 90
noise:                         # the lab simulator's settings
  range: {type: gaussian, scale: 0.01}
  advance: {type: uniform, scale: 0.004}
  turn: {type: uniform, scale: 0.039}
goal_sensor: {ahead_deg: 15, behind_deg: 135, closer_m: 0.03}
inputs:
  F: {degrees: [-25, 25], threshold: 0.22, reduce: min}     # something within one full step ahead
  L: {degrees: [30, 100], threshold: 0.20, reduce: min}     # a wall beside, left
  R: {degrees: [-100, -30], threshold: 0.20, reduce: min}   # a wall beside, right
  GL: goal_left
  GR: goal_right
  AT: at_goal
  # for wall following: a narrow band square to the side, so a door in the wall beside reads
  # as open (a wide region still sees the door's edges while the robot passes it)
  LS: {degrees: [80, 100], threshold: 0.20, reduce: min}
  RS: {degrees: [-100, -80], threshold: 0.20, reduce: min}
  FC: {degrees: [-60, 60], threshold: 0.09, reduce: min}   # close by ahead or half to the side: a
                               # corner that F's cone misses but a forward step would hit
  # which way a wall ahead is shorter: the mean range half to the side (40..90 deg) is long
  # where the wall ends or a gap opens; a mean, because one long ray is not a way round
  LB: {degrees: [40, 90], threshold: 0.5, reduce: mean}
  RB: {degrees: [-90, -40], threshold: 0.5, reduce: mean}
  P: goal_closer               # nearer the goal than ever before in this episode, by 3 cm
