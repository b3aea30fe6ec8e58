# A blind wanderer: three full steps ahead, then a small left turn, forever.
layer: wander
states: 4
inputs: []
notes: A lowest layer that always has something to say, so a layer above has something to suppress.
table:
  0: {any: {next: 1, dir: forward, mag: 15}}
  1: {any: {next: 2, dir: forward, mag: 15}}
  2: {any: {next: 3, dir: forward, mag: 15}}
  3: {any: {next: 0, dir: left, mag: 2}}
