# Step 2: an avoid layer over the frozen seek layer, on worlds of every family, a fixed sample of
# 12 worlds; a separate validation set picks the champion. No test world is named here.
evolve: navigate-avoid
train:
  generate: {family: all, count: 12, seed: 21}
  resample: 0                    # one training sample: parents keep their scores (half the work)
  starts: 2
validation:
  generate: {family: all, count: 10, seed: 22}
  starts: 2
layer:
  states: 1
  inputs: [F, L, R]
  valid: stored                  # avoid speaks only when its table says so
  directions: [forward, left, right]
  magnitude: [2, 15]
ga: {selection: vasconcelos, population: 40, crossover: 0.8, mutation: 0.01}
fitness: {K1: 10, K2: 300, K3: 3, K4: 1, K5: 0, K6: 20, max_steps: 400, noise_draws: 1}
curriculum:
  - {name: families, generations: 12}
