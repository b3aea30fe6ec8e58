# The paper's 2-input robot (Fig. 3, Table I): left and right halves of the front.
robot: paper2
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
  LS: {region: [341, 128], threshold: 0.25}   # 0 .. +45 deg
  RS: {region: [213, 128], threshold: 0.25}   # -45 .. 0 deg
