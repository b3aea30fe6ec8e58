# The paper's 4-input robot (section VI): two front regions, one left, one right.
robot: paper4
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
inputs:
  FL: {region: [341, 85], threshold: 0.25}    # 0 .. +30 deg
  FR: {region: [256, 85], threshold: 0.25}    # -30 .. 0 deg
  L: {region: [512, 128], threshold: 0.20}    # +60 .. +105 deg
  R: {region: [42, 128], threshold: 0.20}     # -105 .. -60 deg
