# SCARA real-time trajectory generation (thesis §5.5, Tables 5.1 and 5.8).
# The facts of the original code are in docs/code-facts.md §7; where the thesis text and the
# code that produced Table 5.8 disagree, the code's behaviour is written and the text noted.
drlspec: 1

problem:
  name: scara_rtg
  title: SCARA real-time trajectory generation
  description: >
    A four-joint SCARA arm must bring its end effector to a goal point that is drawn anew
    every episode. Each joint is moved by its own agent in small increments; all agents see
    only which side of the goal the tool is on along x, y and z, and share one reward. The
    learners therefore have to build an implicit inverse-kinematics model from experience.
  source: Leottau (2017), thesis §5.5; Martín & De Lope (2007)
  time_step: 1
  # A trial that has not reached the goal after 400 steps counts as failed (§5.5.1, stage 4.5).
  max_steps: 400
  reset:
    # Every episode starts from the same configuration, tool at (40, 0, 2) (docs/code-facts.md §7.1) ...
    t1: 0
    t2: 0
    t3: 0
    d4: 2
    # ... and draws a new goal from one angle and one radius (docs/code-facts.md §7.2).
    goal_angle: uniform(-pi, pi)
    goal_radius: uniform(20, 38)
  terminal:
    # Success needs both the tolerance and the "elbow" posture without penalty (Eq. 5.3).
    success: error <= tolerance and t2 >= 0

parameters:
  tolerance: 1
  goal_height: 2

state:
  # The learners never see the joints: only the three error signs below are observed.
  t1: {range: [-3.141592653589793, 3.141592653589793], unit: rad, observable: false, description: base joint}
  t2: {range: [-3.141592653589793, 3.141592653589793], unit: rad, observable: false, description: elbow joint}
  t3: {range: [-3.141592653589793, 3.141592653589793], unit: rad, observable: false, description: wrist rotation}
  d4: {range: [0, 2], observable: false, description: prismatic joint (tool height)}
  # The goal stays fixed within an episode: in a kinematic chain only the joints move.
  goal_angle:
    range: [-3.141592653589793, 3.141592653589793]
    unit: rad
    observable: false
    description: angle the goal is drawn from
  goal_radius: {range: [20, 38], observable: false, description: radius the goal is drawn from}

derived:
  # The absolute values fold every goal into the first quadrant, as the original code does.
  goal_x: {expr: abs(goal_radius * cos(goal_angle)), range: [0, 38], observable: false}
  goal_y: {expr: abs(goal_radius * sin(goal_angle)), range: [0, 38], observable: false}
  goal_z: {expr: goal_height, range: [0, 4], observable: false}
  error:
    expr: sqrt((goal_x - tool_x)**2 + (goal_y - tool_y)**2 + (goal_z - tool_z)**2)
    range: [0, 80]
    observable: false
    description: Euclidean distance from the tool to the goal (eDist of Eq. 5.3)
  # Stage 4.4: the whole observation is three error signs shared by every agent (3³ = 27 states).
  sign_x: {expr: sign(goal_x - tool_x), range: [-1, 1], description: side of the goal along x}
  sign_y: {expr: sign(goal_y - tool_y), range: [-1, 1], description: side of the goal along y}
  sign_z: {expr: sign(goal_z - tool_z), range: [-1, 1], description: side of the goal along z}

dynamics:
  kind: kinematic_chain
  # Denavit–Hartenberg rows of docs/code-facts.md §7.1; the flip alpha = π on the elbow makes z = 4 − d4.
  joints:
    - {variable: t1, type: revolute, a: 20, alpha: 0}
    - {variable: t2, type: revolute, a: 20, alpha: 3.141592653589793}
    - {variable: t3, type: revolute}
    - {variable: d4, type: prismatic}
  base: [0, 0, 4]
  actuation: {t1: u1, t2: u2, t3: u3, d4: u4}
  tool: [tool_x, tool_y, tool_z]

# Stage 4.1 — four joints act in the same step; a centralized learner would face 5⁴ = 625
# joint actions, which is why the thesis ran no CRL scheme for this problem.
actions:
  parallel: true
  dimensions:
    u1: {kind: discrete, values: [-0.02, -0.01, 0, 0.01, 0.02], unit: rad, description: increment of t1}
    u2: {kind: discrete, values: [-0.02, -0.01, 0, 0.01, 0.02], unit: rad, description: increment of t2}
    u3: {kind: discrete, values: [-0.02, -0.01, 0, 0.01, 0.02], unit: rad, description: increment of t3}
    u4: {kind: discrete, values: [-0.02, -0.01, 0, 0.01, 0.02], description: increment of d4}

# Stage 4.2 — one common goal; the thesis identifies no individual sub-goals here.
goals:
  common: error <= tolerance and t2 >= 0

# Stage 4.3 — a global reward (Eq. 5.3, docs/code-facts.md §7.3): a large bonus inside the tolerance,
# otherwise a penalty growing with the fifth power of the distance, ten times (and more)
# larger when the elbow is bent the wrong way. Eq. (5.3) writes 10 + 0.1·θ2; the code uses
# the magnitude of θ2 in degrees. The distance is spelled out instead of using `error`
# because the reward-observability rule does not look through derived quantities.
rewards:
  global: >-
    1e8 / (1 + (goal_x - tool_x)**2 + (goal_y - tool_y)**2 + (goal_z - tool_z)**2)
    if (goal_x - tool_x)**2 + (goal_y - tool_y)**2 + (goal_z - tool_z)**2 <= tolerance**2 and t2 >= 0
    else -(10 + 0.1 * abs(deg(t2)) if t2 < 0 else 1)
    * ((goal_x - tool_x)**2 + (goal_y - tool_y)**2 + (goal_z - tool_z)**2)**2.5 / 1e4

# Stage 4.4 — one agent per joint, all observing the same sign vector and sharing the reward.
# Not fully decentralizable (§5.5.1): the signs mix the contributions of every joint.
agents:
  agent_1: {controls: [u1], state: [sign_x, sign_y, sign_z], reward: global, goal: common}
  agent_2: {controls: [u2], state: [sign_x, sign_y, sign_z], reward: global, goal: common}
  # t3 only spins the tool about its own axis; the original code still gave it an agent.
  agent_3: {controls: [u3], state: [sign_x, sign_y, sign_z], reward: global, goal: common}
  agent_4: {controls: [u4], state: [sign_x, sign_y, sign_z], reward: global, goal: common}

# Stage 4.5 — tabular SARSA(0) as in Martín & De Lope; ε ← 0.99·ε after every episode.
# Greedy ties go to the first (most negative) increment, as the original code does (docs/code-facts.md §2.1).
model:
  algorithm: sarsa
  features:
    kind: tabular
    cells: {sign_x: 3, sign_y: 3, sign_z: 3}
  exploration:
    kind: epsilon_greedy
    epsilon: 0.01
    decay: {kind: multiplicative, rate: 0.99}
    ties: first
  learning:
    alpha: 0.3
    gamma: 1
    lambda: 0
    traces: none
    q_init: 0

# §5.5.2: steps per episode, 400 is the worst case; Table 5.8 averages the last 10 % of 100
# episodes over 25 runs. 230 steps is the level the thesis uses to compare learning speed.
experiment:
  runs: 25
  episodes: 100
  seed: 2015
  performance: {kind: steps, aggregate: global, higher_is_better: false, threshold: 230}
  final_window: 0.1

# Table 5.1 parameters (α = 0.3, ε = 0.01 for every scheme); Table 5.8 final steps as references.
variants:
  DRL-Ind:
    description: independent learners, no coordination
    reference: {table: "5.8", value: 184.77}
    overrides:
      model: {coordination: {kind: none}}
  # CA in the original: the probability is that of an action sampled from a Boltzmann
  # distribution over Q(s', ·) with T = 0.1 + k (the executed action is ε-greedy), minus the
  # uniform 1/5, clipped to [0, 1], and applied two updates later (docs/code-facts.md §7.4, §10.1).
  DRL-CAdec:
    description: decremental cooperative adaptation (k = 0.6)
    reference: {table: "5.8", value: 209.57}
    overrides:
      model:
        coordination:
          kind: cadec
          probability_of: sampled
          temperature: 0.7
          bias: true
          clip: [0, 1]
          lag: 2
  DRL-CAinc:
    description: incremental cooperative adaptation (k = 1.6)
    reference: {table: "5.8", value: 170.70}
    overrides:
      model:
        coordination:
          kind: cainc
          probability_of: sampled
          temperature: 1.7
          bias: true
          clip: [0, 1]
          lag: 2
  DRL-Lenient:
    description: lenient learners; leniency acts on the updates only (actions stay ε-greedy)
    reference:
      table: "5.8"
      value: 159.05
      note: >
        Table 5.1 lists κ = 2.0; the stored run used κ = 2.1. The original kept 25 of 29 runs.
    overrides:
      model:
        coordination: {kind: lenient, kappa: 2.1, beta: 0.8}
