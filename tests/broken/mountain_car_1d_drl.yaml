# The 1-D mountain car has one action dimension: it is not decentralizable (thesis §4.1).
drlspec: 1
problem:
  name: mountain_car_1d
  max_steps: 500
  reset: {x: -0.5, x_dot: 0}
  terminal: {success: x >= 0.45}
state:
  x: {range: [-1.5, 0.6]}
  x_dot: {range: [-0.07, 0.07]}
dynamics:
  kind: equations
  update:
    - x_dot: clip(0.999 * (x_dot + 0.001 * force - 0.0025 * cos(3 * x)), -0.07, 0.07)
    - x: max(x + x_dot, -1.5)
actions:
  dimensions:
    force: {kind: discrete, values: [-1, 0, 1], labels: [West, Neutral, East]}
goals: {common: x >= 0.45}
rewards: {global: 0 if x >= 0.45 else -1}
agents:
  west: {controls: [force]}
  east: {controls: [force]}
model:
  algorithm: sarsa_lambda
  features: {kind: rbf, cores: {x: 12, x_dot: 8}}
  exploration: {kind: epsilon_greedy, epsilon: 0.03}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 200
  performance: {kind: return}
