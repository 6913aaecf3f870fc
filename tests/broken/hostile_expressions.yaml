# Expressions are data: none of these may run.
drlspec: 1
problem:
  name: hostile
  reset: {x: 0}
state:
  x: {range: [0, 1]}
dynamics:
  kind: equations
  update:
    - x: x.__class__
actions:
  dimensions:
    u: {kind: discrete, values: [0, 1]}
    v: {kind: discrete, values: [0, 1]}
goals: {common: "__import__('os').system('touch /tmp/drlspec-pwned')"}
rewards:
  global: open('/etc/passwd')
  individual:
    a: "[c for c in ().__class__.__bases__]"
    b: "lambda: 1"
agents:
  a: {controls: [u]}
  b: {controls: [v]}
model:
  algorithm: sarsa
  features: {kind: tabular, cells: {x: 2}}
  exploration: {kind: epsilon_greedy, epsilon: 0.1}
  learning: {alpha: 0.1}
experiment:
  episodes: 10
  performance: {kind: return}
