# Random draws in a derived quantity; initial values outside their ranges; pi in ranges.
drlspec: 1
problem:
  name: wheel
  max_steps: 100
  reset:
    angle: 4
    speed: uniform(-2, 2)
    bias: uniform(-pi, pi)
  terminal: {success: abs(angle) < 0.1}
state:
  angle: {range: [-pi, pi]}
  speed: {range: [-1, 1]}
  bias: {range: [-pi, pi]}
derived:
  noise: {expr: 'uniform(-1, 1)', range: [-1, 1], observable: false}
  heading: {expr: wrap_angle(angle + bias), range: [-pi, 2 * pi / 2]}
dynamics:
  kind: equations
  update:
    - speed: clip(speed + 0.1 * push, -1, 1)
    - angle: wrap_angle(angle + speed)
actions:
  dimensions:
    push: {kind: discrete, values: [-1, 0, 1]}
    brake: {kind: discrete, values: [0, 1]}
goals: {common: abs(angle) < 0.1}
rewards: {global: -abs(angle)}
agents:
  pusher: {controls: [push]}
  braker: {controls: [brake]}
model:
  algorithm: sarsa_lambda
  features: {kind: tabular, cells: {angle: 9, speed: 5, bias: 3, heading: 3}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1, lambda: 0.9}
experiment:
  episodes: 10
  performance: {kind: return}
