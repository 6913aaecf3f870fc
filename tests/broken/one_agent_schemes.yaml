# One agent over one action dimension, with variants that claim to be decentralized.
drlspec: 1
problem:
  name: line
  max_steps: 100
  reset: {x: 0}
  terminal: {success: x >= 1}
state:
  x: {range: [0, 1]}
dynamics:
  kind: equations
  update:
    - x: clip(x + 0.1 * u, 0, 1)
actions:
  dimensions:
    u: {kind: discrete, values: [-1, 0, 1]}
goals: {common: x >= 1}
rewards: {global: 0 if x >= 1 else -1}
agents:
  mover: {controls: [u]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: 11}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: steps, higher_is_better: false}
variants:
  DRL-Ind: {}
  DRL-Lenient:
    scheme: decentralized
    overrides: {model: {coordination: {kind: lenient, kappa: 2, beta: 0.9}}}
  DRL-CAdec:
    overrides: {model: {coordination: {kind: cadec}}}
  CRL-Lenient:
    scheme: centralized
    overrides: {model: {coordination: {kind: lenient, kappa: 2, beta: 0.9}}}
