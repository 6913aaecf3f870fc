# Keys valid elsewhere but not here, a union without its kind, and a comma in a flow mapping.
drlspec: 1
problem:
  name: plane
  max_steps: 100
  reset: {x: 0, y: 0}
state:
  x: {range: [0, 1]}
  y: {range: [0, 1]}
dynamics:
  kind: simulator
  name: plane
  update:
    - x: x + 0.1 * ux
actions:
  dimensions:
    ux: {kind: discrete, values: [0, 1]}
    uy: {values: [0, 1]}
goals: {common: x >= 1 and y >= 1}
rewards: {global: max(x, y)}
agents:
  vx: {controls: [ux]}
  vy: {controls: [uy]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cores: {x: 11, y: 11}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: return}
