# Quoted numbers and yes/no strings where numbers and booleans go: types are strict, so each is
# refused where it is written (pydantic's lax mode would have read "0.1" as 0.1 and "yes" as true).
drlspec: 1
problem:
  name: plane
  max_steps: "50"
  reset: {x: 0, y: 0}
  terminal: {success: x >= 1 and y >= 1}
state:
  x: {range: [0, 1], observable: "yes"}
  y: {range: [0, 1]}
dynamics:
  kind: equations
  update:
    - x: clip(x + 0.1 * ux, 0, 1)
    - y: clip(y + 0.1 * uy, 0, 1)
actions:
  parallel: "yes"
  dimensions:
    ux: {kind: discrete, values: [0, "1"]}
    uy: {kind: discrete, values: [0, 1]}
goals: {common: x >= 1 and y >= 1}
rewards: {global: 0 if x >= 1 and y >= 1 else -1}
agents:
  vx: {controls: [ux]}
  vy: {controls: [uy]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: "11", y: 11.0}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1, synchronized: 1}
  learning: {alpha: "0.1", lambda: 0.9}
experiment:
  episodes: 10
  seed: true
  performance: {kind: return}
