# Step 2: an avoid layer over the frozen seek layer, in the cluttered world. avoid speaks only
# when its stored valid bit says so; then it suppresses seek on the motor wire.
#   subsume evolve examples/layered/seek_avoid.yaml --layer avoid --config examples/layered/evolve_avoid.yaml --write
evolve: layered-avoid
world: world.yaml
layer:
  states: 4
  inputs: [LS, RS]               # the front halves, 0..45 deg each side (the paper's 2-input robot)
  valid: stored                  # word = next (2) + dir (2) + mag (4) + valid (1) = 9 bits
  directions: [forward, left, right]
  magnitude: [8, 15]
ga: {selection: vasconcelos, population: 100, crossover: 0.8, mutation: 0.01}
fitness: {K1: 10, K2: 300, K3: 3, K4: 1, K5: 1, max_steps: 250, noise_draws: 2}
curriculum:
  - {name: clutter, generations: 20}
