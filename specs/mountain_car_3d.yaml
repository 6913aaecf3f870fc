# 3D mountain car (thesis §4 worked example, §5.2 experiments, Tables 5.1–5.3).
# Everything about the problem is declared here; nothing is hand-written Python.
drlspec: 1

problem:
  name: mountain_car_3d
  title: 3D mountain car
  description: >
    An under-powered car on a 3D surface must reach the north-east summit (x ≥ 0.5 and
    y ≥ 0.5). Taylor and Stone's extension of the classic mountain car; the 9-action
    version lets both force components act in the same step, which makes it decentralizable.
  source: Leottau (2017), thesis §4 and §5.2; Taylor & Stone (2005)
  time_step: 1
  max_steps: 5000
  reset:
    x: -pi / 6
    x_dot: 0
    y: -pi / 6
    y_dot: 0
  terminal:
    success: x >= goal_position and y >= goal_position

parameters:
  goal_position: 0.5
  power: 0.001
  gravity: 0.0025
  friction: 0.999

state:
  x: {range: [-1.2, 0.6], description: position along the east-west axis}
  x_dot: {range: [-0.07, 0.07], description: velocity along x}
  y: {range: [-1.2, 0.6], description: position along the south-north axis}
  y_dot: {range: [-0.07, 0.07], description: velocity along y}

dynamics:
  kind: equations
  update:
    # Diagonal pushes are rescaled to unit length (|f| = 1 in every direction).
    - heading: atan2(fy, fx)
    - force_x: abs(fx) * cos(heading)
    - force_y: abs(fy) * sin(heading)
    - x_dot: clip(friction * (x_dot + power * force_x - gravity * cos(3 * x)), -0.07, 0.07)
    - y_dot: clip(friction * (y_dot + power * force_y - gravity * cos(3 * y)), -0.07, 0.07)
    - x: x + x_dot
    - y: y + y_dot
    - x_dot: 0 if x <= -1.2 or x >= 0.6 else x_dot
    - y_dot: 0 if y <= -1.2 or y >= 0.6 else y_dot
    - x: clip(x, -1.2, 0.6)
    - y: clip(y, -1.2, 0.6)

# Stage 4.1 — two force components that can act in the same step.
actions:
  parallel: true
  dimensions:
    fx: {kind: discrete, values: [-1, 0, 1], labels: [West, Neutral, East]}
    fy: {kind: discrete, values: [-1, 0, 1], labels: [South, Neutral, North]}
  exclusive:
    # The original 3DMC: one push per step (CRL-5a), not decentralizable.
    five_actions:
      Neutral: {fx: 0, fy: 0}
      West: {fx: -1, fy: 0}
      East: {fx: 1, fy: 0}
      South: {fx: 0, fy: -1}
      North: {fx: 0, fy: 1}

# Stage 4.2 — reach the north-east summit; each agent owns one half of it.
goals:
  common: x >= goal_position and y >= goal_position
  individual:
    agent_x: x >= goal_position
    agent_y: y >= goal_position

# Stage 4.3 — −1 per step until the (half-)goal is reached.
rewards:
  global: 0 if x >= goal_position and y >= goal_position else -1
  individual:
    agent_x: 0 if x >= goal_position else -1
    agent_y: 0 if y >= goal_position else -1

# Stage 4.4 — one agent per force component; the base scheme observes the joint state (ObsF).
agents:
  agent_x: {controls: [fx], state: joint, reward: individual, goal: individual}
  agent_y: {controls: [fy], state: joint, reward: individual, goal: individual}

# Stage 4.5 — RBF SARSA(λ) with ε-greedy exploration, ε ← 0.99·ε after every episode.
model:
  algorithm: sarsa_lambda
  features:
    kind: rbf
    cores: {x: 9, x_dot: 6, y: 9, y_dot: 6}
    width: half_spacing
  exploration:
    kind: epsilon_greedy
    epsilon: 0.06
    decay: {kind: multiplicative, rate: 0.99}
  learning:
    alpha: 0.2
    gamma: 0.99
    lambda: 0.95
    traces: accumulating
    trace_update: results_era_double

experiment:
  runs: 25
  episodes: 300
  seed: 2015
  performance: {kind: return, aggregate: mean_over_agents, higher_is_better: true, threshold: -400}
  final_window: 0.1
  run_step_budget: 600000

# Table 5.1 parameters (hill-climbing results); Table 5.3 final performances as references.
variants:
  CRL-5a:
    description: original modeling, one agent over the 5 mutually exclusive actions
    scheme: centralized
    joint_actions: five_actions
    reference: {table: "5.3", value: -217.58}
    overrides:
      model: {learning: {alpha: 0.25, lambda: 0.95}, exploration: {epsilon: 0.06}}
  CRL-9a:
    description: extended modeling, one agent over all 9 force combinations
    scheme: centralized
    reference: {table: "5.3", value: -219.72}
    overrides:
      model: {learning: {alpha: 0.2, lambda: 0.95}, exploration: {epsilon: 0.06}}
  DRL-ObsF-Ind:
    description: independent learners, joint state
    reference: {table: "5.3", value: -207.35}
    overrides:
      model: {learning: {alpha: 0.2, lambda: 0.95}, exploration: {epsilon: 0.06}}
  DRL-ObsF-CAdec:
    description: decremental cooperative adaptation, joint state
    reference: {table: "5.3", value: -190.19}
    overrides:
      model:
        learning: {alpha: 0.2, lambda: 0.95}
        exploration: {epsilon: 0.05}
        coordination: {kind: cadec, probability_of: sampled, temperature: 1.00001, offset: 0.000001}
  DRL-ObsF-CAinc:
    description: incremental cooperative adaptation, joint state
    reference: {table: "5.3", value: -216.64}
    overrides:
      model:
        learning: {alpha: 0.3, lambda: 0.95}
        exploration: {epsilon: 0.02}
        coordination: {kind: cainc, probability_of: sampled, temperature: 1.00001, offset: 0.000001}
  DRL-ObsF-Lenient:
    description: lenient learners, joint state
    reference: {table: "5.3", value: -196.00}
    overrides:
      model:
        learning: {alpha: 0.15, lambda: 0.95}
        exploration: {epsilon: 0.10}
        coordination: {kind: lenient, kappa: 3.0, beta: 0.75}
  DRL-ObsL-Ind:
    description: independent learners, each observing only its own axis (fully decentralized)
    reference: {table: "5.3", value: -856.60}
    overrides:
      agents: &own_axis
        agent_x: {state: [x, x_dot]}
        agent_y: {state: [y, y_dot]}
      model: {learning: {alpha: 0.25, lambda: 0.80}, exploration: {epsilon: 0.06}}
  DRL-ObsL-CAdec:
    description: decremental cooperative adaptation, own-axis states
    reference: {table: "5.3", value: -231.30, note: "the thesis table swaps the ObsL CAdec/CAinc values; the stored runs give -187.2 for CAdec"}
    overrides:
      agents: *own_axis
      model:
        learning: {alpha: 0.15, lambda: 0.90}
        exploration: {epsilon: 0.05}
        coordination: {kind: cadec, probability_of: sampled, temperature: 1.00001, offset: 0.000001}
  DRL-ObsL-CAinc:
    description: incremental cooperative adaptation, own-axis states
    reference: {table: "5.3", value: -186.59, note: "the stored runs give -231.3 for CAinc (see CAdec)"}
    overrides:
      agents: *own_axis
      model:
        learning: {alpha: 0.20, lambda: 0.80}
        exploration: {epsilon: 0.06}
        coordination: {kind: cainc, probability_of: sampled, temperature: 1.00001, offset: 0.000001}
  DRL-ObsL-Lenient:
    description: lenient learners, own-axis states
    reference: {table: "5.3", value: -197.12}
    overrides:
      agents: *own_axis
      model:
        learning: {alpha: 0.10, lambda: 0.95}
        exploration: {epsilon: 0.04}
        coordination: {kind: lenient, kappa: 3.5, beta: 0.80}
