# Step 3: a wall follower over the frozen avoid and seek, on a fixed sample of 20 worlds of all
# five families; a separate validation set (seed 32) picks the champion. No test world is named here.
#   subsume evolve examples/navigate/stack.yaml --layer follow --config examples/navigate/evolve_follow.yaml \
#       --workers 2 --write examples/navigate/stack_evolved.yaml --force
evolve: navigate-follow
train:
  generate: {family: [clutter, baffles, doors, rooms, u-trap], count: 20, seed: 31}
  resample: 0                    # one sample: parents keep their scores
  starts: 2
validation:
  generate: {family: [clutter, baffles, doors, rooms, u-trap], count: 30, seed: 32}   # large: 20 scenarios let a lucky table win
  starts: 2
layer:
  states: 5                      # free; following a wall on the right (+ just turned); the same on the left
  inputs: [F, FC, RS, LS, P, GL, GR, LB, RB]
  valid: stored                  # follow speaks only while it follows a wall
  directions: [forward, left, right]
  magnitude: [2, 15]
  init: stack                    # individual 0 = the hand-designed follower (make_follow.py)
# 25,600 genes: at the paper's 0.01 a child would differ from its parent in 256 places, which
# wrecks a table that already works; 0.00025 is about six
ga: {selection: vasconcelos, population: 40, crossover: 0.8, mutation: 0.00025}
fitness: {K1: 10, K2: 300, K3: 30, K4: 1, K5: 0, K6: 20, max_steps: 400, noise_draws: 1}
curriculum:
  - {name: families, generations: 12}
