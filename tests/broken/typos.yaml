# Shape errors: every one is reported, with its line and column.
drlspec: 1
problem:
  name: plane
  max_steps: 100
  reset: {x: 0, y: 0}
  terminal: {sucess: x >= 1}
state:
  x: {range: [0, 1]}
  y: {range: [1, 0]}
dynamics:
  kind: equations
  update:
    - x: x + 0.1 * ux
    - y: y + 0.1 * uy
actions:
  dimensions:
    ux: {kind: discrete, values: [0, 1]}
    uy: {kind: discreet, values: [0, 1]}
goals: {common: x >= 1 and y >= 1}
rewards: {global: -1}
agents:
  vx: {controls: [ux], model: {learning: {lambda: 1.5}}}
  vy: {controls: [uy]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: 10, y: 10}}
  exploration: {kind: epsilon_greedy, epsilon: .nan}
  learning: {alpah: 0.1}
experiment:
  episodes: 0
  performance: {kind: return}
