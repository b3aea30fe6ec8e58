# Step 2: an avoid layer over the frozen seek layer, on a fixed sample of 12 worlds of all five
# families; a separate validation set (seed 22) picks the champion. No test world is named here.
#   subsume evolve examples/navigate/avoid.yaml --layer avoid --config examples/navigate/evolve_avoid.yaml --workers 2 \
#       --write examples/navigate/avoid_over_seek.yaml --force
evolve: navigate-avoid
train:
  generate: {family: [clutter, baffles, doors, rooms, u-trap], count: 12, seed: 21}
  resample: 0                    # one sample: parents keep their scores (half the simulation)
  starts: 2
validation:
  generate: {family: [clutter, baffles, doors, rooms, u-trap], count: 10, seed: 22}
  starts: 2
layer:
  states: 1                      # 8 words over F, L, R: larger geometries did worse in 20 generations
  inputs: [F, L, R]
  valid: stored                  # avoid speaks only when its table says so
  directions: [forward, left, right]
  magnitude: [2, 15]
  init: stack                    # individual 0 = the stack's table (the hand-designed avoider)
ga: {selection: vasconcelos, population: 40, crossover: 0.8, mutation: 0.01}
# K3 30: the paper's K3/(nStuck+1) only separates the first hits; weighted above the reached
# bonus (K6) so that a table which bumps its way to the goal loses to one that does not
fitness: {K1: 10, K2: 300, K3: 30, K4: 1, K5: 0, K6: 20, max_steps: 400, noise_draws: 1}
curriculum:
  - {name: families, generations: 12}
