# Variant overrides that would be dropped without a word: variants inside a variant, and a
# centralized variant's agents, individual goals and individual rewards (the CRL agent is derived).
drlspec: 1
problem:
  name: plane
  max_steps: 50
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
  individual: {vx: x >= 1, vy: y >= 1}
rewards:
  global: 0 if x >= 1 and y >= 1 else -1
  individual: {vx: 0 if x >= 1 else -1, vy: 0 if y >= 1 else -1}
agents:
  vx: {controls: [ux]}
  vy: {controls: [uy]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {x: 11, y: 11}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: return}
variants:
  DRL-Ind:
    overrides:
      model: {learning: {alpha: 0.2}}
      variants:
        DRL-Ind-slow: {overrides: {model: {learning: {alpha: 0.05}}}}
  CRL:
    scheme: centralized
    overrides:
      agents:
        vx: {controls: [ux, uy]}
      goals:
        individual: {vx: x >= 1 and y >= 1}
      rewards:
        global: -1 if x < 1 or y < 1 else 0
        individual: {vx: 0 if x >= 1 and y >= 1 else -1}
