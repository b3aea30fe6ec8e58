# The goal-seeking layer before evolution: it stands still. `subsume evolve ... --layer seek` fills it.
layer: seek
states: 1
inputs: [GL, GR]
table:
  0: {any: {next: 0, dir: forward, mag: 0}}
