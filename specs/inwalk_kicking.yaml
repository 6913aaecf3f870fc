# In-walk kicking with a biped robot, accelerated by knowledge transfer (thesis §6.4.1,
# Tables 6.1–6.3; 2D-simulator experiments). Facts of the original code: docs/code-facts.md §8,
# §10.3 for CoSh/NeASh, and ../shared/research/kicking-facts.md (the `shooting` code of
# c20bbb5…10bc1a5 that produced Table 6.3's test log). Where the thesis text and that code
# differ, the code is written and the text noted.
drlspec: 1

problem:
  name: inwalk_kicking
  title: Biped in-walk kicking
  description: >
    A humanoid robot walks up to a ball 1.5 m in front of the goal and scores by pushing it
    with the inertia of its gait, without a dedicated kick motion. One agent learns each
    component of the gait's velocity request. Two hand-tuned controllers of the linear form of
    Eq. (6.5), a good one and a poor one, serve as sources of knowledge for control sharing (CoSh) and nearby action
    sharing (NeASh).
  source: Leottau (2017), thesis §6.4.1; Leottau, Lobos-Tsunekawa, Jaramillo & Ruiz-del-Solar (submitted)
  time_step: 0.2
  # The thesis's 200 s time-out (§6.4.1): the code ends an episode once its time exceeds 200 s,
  # i.e. after 1001 steps of 0.2 s.
  max_steps: 1001
  # The start is the simulator's: the robot placed about 1 m from the ball and roughly facing
  # it (x ∈ [400, 2400], y ∈ [−1200, 1200], accepted if 950 ≤ ρ ≤ 1050, |φ| < 90°, |γ| < 30°).
  terminal:
    # The code's goal test: the true ball at x ≤ 0 with |y| < 1500 (the post-to-post distance
    # used as a half-width), checked every step, rolling included.
    success: goal > 0
    # docs/code-facts.md §8 and kicking-facts fact 4: the ball at rest after a kick (state 3); only the upper
    # field bounds; the robot walking behind the goal line. The angle tests are the code's but
    # never fire: they read γ and φ clipped to ±70° / ±90°.
    failure: >-
      ball_state == 3 or robot_x > 4500 or ball_x > 4500 or robot_y > 3000 or ball_y > 3000
      or robot_x < 0 or abs(gamma) > 120 or abs(phi) > 160

parameters:
  # Normalisers of the approach penalty as coded; Eq. (6.2) prints [2000 mm, 90°, 90°].
  rho_max: 800
  gamma_max: 70
  phi_max: 90
  # Goal bonus 200·exp(−|y|/500) by how central the ball enters the goal (docs/code-facts.md §8).
  goal_bonus: 200
  goal_spread: 500
  vx_max: 120

state:
  # Table 6.2 (ψ is listed there but is not an input of the learners).
  rho: {range: [0, 800], unit: mm, description: robot–ball distance}
  gamma: {range: [-70, 70], unit: deg, description: ball bearing in the robot frame}
  phi: {range: [-90, 90], unit: deg, description: robot–ball–target alignment angle}
  # Hidden: read only by the terminal conditions and the reward. The pose ranges are the live
  # region of the field, not clipping bounds (the terminal tests must see values beyond them).
  robot_x: {range: [0, 4500], unit: mm, observable: false}
  robot_y: {range: [-3000, 3000], unit: mm, observable: false}
  ball_x: {range: [0, 4500], unit: mm, observable: false}
  ball_y: {range: [-3000, 3000], unit: mm, observable: false}
  goal: {range: [0, 1], observable: false, description: 1 once the ball is in the goal}
  # 10·((1 + |x_b − 500|/500)² − 1) + 4·exp(−|y_b|/250) while the ball is in the cone.
  shot_reward: {range: [0, 34], observable: false, description: shaping term of the kicked ball}
  ball_state:
    range: [0, 3]
    observable: false
    description: 0 at rest before a kick, 1 kicked, 2 slowing down, 3 stopped after it moved
  request_executed:
    range: [0, 1]
    observable: false
    description: 1 if the step executed the agents' request (the ball was at rest when it began)

dynamics:
  kind: simulator
  name: biped_kicking
  parameters:
    # The DRL experiments ran with noise 0.01 (HEAD has 0).
    noise: 0.01
    ball_start: [1500, 0]
    goal_width: 1500
    ball_friction: 750
    contact_radius: 50
    max_speed: [120, 70, 30]
    robot_start: [400, 2400, -1200, 1200, -180, 180]
    start_acceptance: [950, 1050, 90, 30]
    observation_limits: [800, 70, 90]

# Stage 4.1 — the gait's velocity request, split into three agents (Table 6.2: 16/15/17 actions).
actions:
  parallel: true
  dimensions:
    v_x: {kind: continuous, range: [0, 120], step: 8, unit: mm/s, description: forward speed}
    v_y: {kind: continuous, range: [-70, 70], step: 10, unit: mm/s, description: lateral speed}
    v_theta: {kind: continuous, range: [-30, 30], step: 3.75, unit: deg/s, description: turning speed}

# Stage 4.2 — score; the thesis names no individual sub-goals for kicking.
goals:
  common: goal > 0

# Stage 4.3 — one common reward (docs/code-facts.md §8): approach penalty on ρ, |γ|, |φ| plus the
# simulator's shaping term while the ball rolls inside the cone toward the goal, and a bonus
# on scoring. Eq. (6.2) states the bonus as K·exp(−ψ_error/ψ0)·exp(−α_error/α0) on the push.
rewards:
  global: >-
    goal_bonus * exp(-abs(ball_y) / goal_spread) if goal > 0
    else -(rho / rho_max + abs(gamma) / gamma_max + abs(phi) / phi_max) + shot_reward

# Stage 4.4 — every agent observes the joint state [ρ, γ, φ] (Table 6.2).
agents:
  agent_x: {controls: [v_x], state: joint, reward: global, goal: common}
  agent_y: {controls: [v_y], state: joint, reward: global, goal: common}
  agent_theta: {controls: [v_theta], state: joint, reward: global, goal: common}

# Stage 4.5 — RBF SARSA(λ), 15 × 11 × 13 cores with σ = half the spacing; ε-greedy from
# ε0 = 1 decayed as exp(−dec·i/E) (Eq. 6.3, Table 6.1). The runs behind Table 6.3 explored
# ε-greedily (their log says softmax-1), each agent with its own random number
# (kicking-facts §0).
model:
  algorithm: sarsa_lambda
  features:
    kind: rbf
    cores: {rho: 15, gamma: 11, phi: 13}
    width: half_spacing
  exploration:
    kind: epsilon_greedy
    epsilon: 1
    decay: {kind: exponential, rate: 15}
    # Every episode starts with the action index [1 1 1] = (0, −70, −30), not a chosen one.
    first_action: {v_x: 0, v_y: -70, v_theta: -30}
  learning:
    alpha: 0.2
    gamma: 0.99
    lambda: 0.9
    traces: accumulating
    q_init: 0
    # Learning across the roll (kicking-facts fact 4): the kick step is learned normally; while
    # the ball rolls the robot is held still and nothing is learned (traces not decayed); the
    # step that ends the episode (ball stopped, goal, out of the field) gives one update.
    update_gate: {when: request_executed > 0, on_terminal: true}
    # The code's per-episode factor ca: 1/N_m of α on an episode's first step, then
    # ca ← (ca + 1)/2 every step.
    alpha_ramp: {start: one_over_actions, keep: 0.5}

# Eq. (6.4): % of scored goals; the code's curve is the trailing 201-episode mean (cumulative
# before episode 201), its final value that curve at episode 2000 (= episodes 1800–2000, the
# 10 % window as MATLAB counts it), its time to threshold the first episode where the 28-run
# mean curve is above 40 %, provided at least two episodes are (readRESULTS.m).
experiment:
  # The thesis says 25 runs; every entry of the test log behind Table 6.3 is a 28-run mean
  # (optimizationFunction.m RUNS = 28), so 28 reproduces what was measured.
  runs: 28
  episodes: 2000
  seed: 2017
  performance:
    kind: success_rate
    name: scored goal rate
    aggregate: global
    higher_is_better: true
    threshold: 40
    curve_window: 201
    threshold_strict: true
    threshold_count: 2
  final_window: 0.1
  # RL.break: past half the episodes, if no episode so far left the ball within 750 mm of the
  # goal centre, every later episode ends after one step (the log's "FailedGoals: 100" runs).
  early_abort: {after: 0.5, unless: "hypot(ball_x, ball_y) <= 750", steps: 1}

# Table 6.1 (2D simulator) parameters; Table 6.3 final scored-goal rates as references.
# Sources (docs/code-facts.md §8): SrcHQ (the code's "HiQ") walks at full speed and, close to the ball
# (ρ < 100 mm), steers hard on φ to line the kick up; SrcLQ ("lowQ") always uses the far-field
# gains, which reach the ball but do not aim the kick. β (the transfer probability) starts at
# 1 and decays like ε. CoSh starts pessimistic (Q0 = −3/γ), NeASh optimistic (Q0 = +3).
# NeASh's noise_scale is ϱ of Table 6.1: a perturbation of (max − min)/ϱ per dimension.
variants:
  # Table 6.1 gives DRL-Ind dec = 30; the log entry that reproduces 40.16 used 15.
  DRL-Ind:
    description: independent learners from scratch, no transfer
    reference: {table: "6.3", value: 40.16}
    overrides:
      model:
        exploration: {epsilon: 1, decay: {rate: 15}}
  DRL+CoSh-SrcHQ:
    description: control sharing from the high-quality controller
    reference: {table: "6.3", value: 50.28}
    overrides:
      model:
        exploration: {decay: {rate: 19}}
        learning: {q_init: -3.0303030303}
        transfer: {kind: cosh, probability: 1, decay: {kind: exponential, rate: 19}, synchronized: true}
      agents: &src_hq
        agent_x:
          model: {transfer: {source: {kind: expression, actions: {v_x: vx_max}}}}
        agent_y:
          model: {transfer: {source: {kind: expression, actions: {v_y: "-0.9 * phi if rho < 100 else -0.1 * phi"}}}}
        agent_theta:
          model: {transfer: {source: {kind: expression, actions: {v_theta: "-phi if rho < 100 else gamma"}}}}
  DRL+CoSh-SrcLQ:
    description: control sharing from the low-quality controller
    reference: {table: "6.3", value: 45.22}
    overrides:
      model:
        exploration: {decay: {rate: 13}}
        learning: {q_init: -3.0303030303}
        transfer: {kind: cosh, probability: 1, decay: {kind: exponential, rate: 13}, synchronized: true}
      agents: &src_lq
        agent_x:
          model: {transfer: {source: {kind: linear, inputs: [rho], gains: {v_x: [0]}, offset: {v_x: 120}}}}
        agent_y:
          model: {transfer: {source: {kind: linear, inputs: [phi], gains: {v_y: [-0.1]}}}}
        agent_theta:
          model: {transfer: {source: {kind: linear, inputs: [gamma], gains: {v_theta: [1]}}}}
  # NeASh replaces ε-greedy by its own nearby-action selection (Table 6.1 gives it no ε0);
  # the exploration schedule below only mirrors β's.
  DRL+NeASh-SrcHQ:
    description: nearby action sharing from the high-quality controller
    reference: {table: "6.3", value: 54.55}
    overrides:
      model:
        exploration: {decay: {rate: 29}}
        learning: {q_init: 3}
        transfer:
          kind: neash
          probability: 1
          decay: {kind: exponential, rate: 29}
          noise_scale: 25
          synchronized: true
      agents: *src_hq
  DRL+NeASh-SrcLQ:
    description: nearby action sharing from the low-quality controller
    reference: {table: "6.3", value: 49.63}
    overrides:
      model:
        exploration: {decay: {rate: 12}}
        learning: {q_init: 3}
        transfer:
          kind: neash
          probability: 1
          decay: {kind: exponential, rate: 12}
          noise_scale: 16
          synchronized: true
      agents: *src_lq
