# Agents pointing at individual rewards and goals that are not declared.
drlspec: 1
problem:
  name: plane
  max_steps: 100
  reset: {x: 0, y: 0}
  terminal: {success: x >= 1 and y >= 1}
state:
  x: {range: [0, 1]}
  y: {range: [0, 1]}
dynamics:
  kind: equations
  update:
    - x: clip(x + 0.1 * ux, 0, 1)
    - y: clip(y + 0.1 * uy, 0, 1)
actions:
  dimensions:
    ux: {kind: discrete, values: [0, 1]}
    uy: {kind: discrete, values: [0, 1]}
goals:
  common: x >= 1 and y >= 1
  individual: {vx: x >= 1}
rewards:
  individual: {vx: 0 if x >= 1 else -1}
agents:
  vx: {controls: [ux], state: [x], reward: individual, goal: individual}
  vy: {controls: [uy], state: [y], reward: individual, goal: individual}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: 11, y: 11}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: return, aggregate: global}
