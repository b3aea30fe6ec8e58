# The paper's experiment (section VI): the avoider evolved as an 8-state, 4-input layer.
#   subsume evolve examples/paper/stack.yaml --layer avoider --config examples/paper/evolve.yaml --seed 1
evolve: paper
notes: |
  Paper: 8 states, inputs 2 front + left + right, 128 words x 9 bits; population 100,
  crossover 0.8, mutation 0.01, 20 generations, Vasconcelos GA; first individuals that go
  straight, then starts in different positions in front of the obstacle.
  Our choices (docs/genetics.md): the world is the paper world's arena and obstacle with
  the goal at the end of the upper passage (world_evolve.yaml: the layer has no goal or
  heading sense); genes are constrained to full-scale moves (10 cm / 90 deg) and no
  backing up, which takes the chromosome from 128 x 9 to 128 x 5 bits; K2 makes reaching
  the goal (and reaching it quickly) count.
world: world_evolve.yaml
robot: paper
layer:
  states: 8                      # N_b = 3
  inputs: [FL, FR, L, R]         # FL, FR: 0..30 deg each side of the heading; L, R: the sides
  outputs: motor                 # dir[2] + mag[4]: the memory word stays 3 + 6 = 9 bits
  directions: [forward, left, right]
  fixed: {mag: 15}
ga:
  selection: vasconcelos
  population: 100
  crossover: 0.8
  mutation: 0.01                 # per bit
fitness:                         # K1/(DistDest+1) + K2/nSteps + K3/(nStuck+1) + K4/(nBack+1) + K5*Path
  K1: 10
  K2: 200
  K3: 3
  K4: 0.5
  K5: 1
  max_steps: 100
curriculum:
  - name: straight               # first, individuals that go straight: the upper passage, nothing in the way
    generations: 5
    starts: [[0.4, 1.75, 0.0]]
  - name: obstacle               # then the world's starts, in different positions in front of the obstacle
    generations: 15
    noise_draws: 5               # 5 starts x 5 noise seeds = 25 episodes per individual
