# Step 1: a goal-seeking layer, evolved in the open arena (nothing to avoid yet).
evolve: layered-seek
world: open.yaml
layer:
  states: 2
  inputs: [GL, GR]               # goal bearing: GL = goal to the left, GR = to the right, both = behind
ga: {selection: vasconcelos, population: 40, crossover: 0.8, mutation: 0.01}
fitness: {K1: 10, K2: 200, K3: 3, K4: 1, K5: 1, max_steps: 80, noise_draws: 2}
curriculum:
  - {name: open, generations: 10}
