# Shape is fine; the meaning is not (names, observability, ranges, goals).
drlspec: 1
problem:
  name: plane
  max_steps: 100
  reset: {x: 0, y: 0}
  terminal: {success: x >= goal and y >= goal}
parameters:
  goal: 1
state:
  x: {range: [0, 1]}
  y: {range: [0, 1]}
dynamics:
  kind: equations
  update:
    - x: x + 0.1 * ux
    - y: y + 0.1 * uy
actions:
  dimensions:
    ux: {kind: discrete, values: [0, 1]}
    uy: {kind: discrete, values: [0, 1]}
goals:
  common: x >= goal and y >= goal
  individual:
    vx: x >= goal
    vy: x >= goal
rewards:
  individual:
    vx: 0 if x >= goal else -1
    vy: 0 if y >= gaol else -1
agents:
  vx: {controls: [ux], state: [x], model: {learning: {lambda: 1.5}}}
  vy: {controls: [uy], state: [x]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: 10, y: 10}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 1.5, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: return}
