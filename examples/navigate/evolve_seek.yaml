# Step 1: goal seeking in open arenas (nothing to avoid yet), new arenas every generation.
evolve: navigate-seek
train:
  generate: {family: clutter, count: 6, seed: 11, params: {density: 0.0, blocked: 0.0}}
  resample: 1
  starts: 2
validation:
  generate: {family: clutter, count: 6, seed: 12, params: {density: 0.0, blocked: 0.0}}
layer:
  states: 2
  inputs: [GL, GR]
  directions: [forward, left, right]
ga: {selection: vasconcelos, population: 40, crossover: 0.8, mutation: 0.02}
fitness: {K1: 10, K2: 200, K3: 3, K4: 1, K5: 0, K6: 20, max_steps: 80, noise_draws: 1}
curriculum:
  - {name: open, generations: 8}
