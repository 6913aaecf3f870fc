# Run-level coordination set per agent; SARSA with λ/traces; softmax forms that need leniency.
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
goals: {common: x >= 1 and y >= 1}
rewards: {global: 0 if x >= 1 and y >= 1 else -1}
agents:
  vx: {controls: [ux], model: {coordination: {kappa: 5}, learning: {lambda: 0.9}}}
  vy: {controls: [uy], model: {algorithm: sarsa_lambda, learning: {traces: none}}}
model:
  algorithm: sarsa
  features: {kind: tabular, cells: {x: 11, y: 11}}
  exploration: {kind: softmax, temperature: 1, form: lenient}
  learning: {alpha: 0.1, traces: replacing}
  coordination: {kind: lenient, kappa: 2, beta: 0.9}
experiment:
  episodes: 10
  performance: {kind: return}
