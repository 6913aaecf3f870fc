# In-walk kicking with a biped robot, accelerated by knowledge transfer (thesis §6.4.1,
# Tables 6.1–6.3; 2D-simulator experiments). Facts of the original code: docs/code-facts.md §8
# (the 2017 `shooting` code, of which only logs were committed) and §10.3 for CoSh/NeASh.
# Where the thesis text and that code differ, the code is written and the text noted.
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
  # The thesis's 200 s time-out (§6.4.1).
  max_time: 200
  # The start is the simulator's: the robot placed about 1 m from the ball and roughly facing
  # it (x ∈ [400, 2400], y ∈ [−1200, 1200], accepted if 950 ≤ ρ ≤ 1050, |φ| < 90°, |γ| < 30°).
  terminal:
    success: goal > 0
    # Facts §8: only the upper field bounds are tested, plus the robot walking behind the goal
    # line. The code also ends the episode once the kicked ball comes to rest, which the
    # registered simulator does not expose as a variable.
    failure: >-
      robot_x > 4500 or ball_x > 4500 or robot_y > 3000 or ball_y > 3000 or robot_x < 0
      or abs(gamma) > 120 or abs(phi) > 160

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
  # 10·((1 + |x_b − 500|/500)² − 1) + 4·exp(−|y_b|/250) while the ball rolls in the cone.
  shot_reward: {range: [0, 34], observable: false, description: shaping term of the rolling ball}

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
# ε0 = 1 decayed as exp(−dec·i/E) (Eq. 6.3, Table 6.1). The 2017 code selects with a softmax
# over max-normalised Q differences instead (docs/code-facts.md §2.3), a form the schema has no field for.
model:
  algorithm: sarsa_lambda
  features:
    kind: rbf
    cores: {rho: 15, gamma: 11, phi: 13}
    width: half_spacing
  exploration:
    kind: epsilon_greedy
    epsilon: 1
    decay: {kind: exponential, rate: 30}
  learning:
    alpha: 0.2
    gamma: 0.99
    lambda: 0.9
    traces: accumulating
    q_init: 0

# Eq. (6.4): % of scored goals over a window of the last 10 % of 2000 episodes; 25 runs in
# the thesis (the committed test log has 28). 40 % is Table 6.3's time-to-threshold level.
experiment:
  runs: 25
  episodes: 2000
  seed: 2017
  performance: {kind: success_rate, name: scored goal rate, aggregate: global, higher_is_better: true, threshold: 40}
  final_window: 0.1

# Table 6.1 (2D simulator) parameters; Table 6.3 final scored-goal rates as references.
# Sources (docs/code-facts.md §8): SrcHQ (the code's "HiQ") walks at full speed and, close to the ball
# (ρ < 100 mm), steers hard on φ to line the kick up; SrcLQ ("lowQ") always uses the far-field
# gains, which reach the ball but do not aim the kick. β (the transfer probability) starts at
# 1 and decays like ε. CoSh starts pessimistic (Q0 = −3/γ), NeASh optimistic (Q0 = +3).
# NeASh's noise_scale is ϱ of Table 6.1: a perturbation of (max − min)/ϱ per dimension.
variants:
  DRL-Ind:
    description: independent learners from scratch, no transfer
    reference: {table: "6.3", value: 40.16}
    overrides:
      model:
        exploration: {epsilon: 1, decay: {rate: 30}}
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
