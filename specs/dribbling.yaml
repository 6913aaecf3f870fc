# Ball-dribbling with a biped robot (thesis §5.4, Tables 5.1 and 5.7; DRL+Transfer after §6.3).
# Facts of the code that produced the stored results: docs/code-facts.md §6 ("results era",
# Dec 2015 – May 2016). Where the thesis text and that code differ, the code is written and the
# text noted; the simulator itself (gait, kicks, noise) is the registered `biped_dribbling`.
drlspec: 1

problem:
  name: ball_dribbling
  title: Biped ball-dribbling
  description: >
    A humanoid robot has to walk the ball 6 m down the field as fast as it can without losing
    it. The omnidirectional gait takes a velocity request (v_x, v_y, v_theta); one agent learns
    each component, with its own sub-task: pushing the ball forward, keeping the robot on the
    ball-target line, and keeping the ball in front of the feet.
  source: Leottau (2017), thesis §5.4; Leottau & Ruiz-del-Solar, AAAI workshop (2015) for DRL+Transfer
  time_step: 0.2
  # The stored runs stop an episode after 1000 s (docs/code-facts.md §6.2; HEAD uses 200 s).
  max_time: 1000
  # The start is fixed (robot at the own goal facing the target, ball 247.5 mm ahead) and is
  # owned by the simulator (`ball_start`), so no reset expressions are needed.
  terminal:
    # The original tests the perceived ball x for success and the ground truth for failure.
    success: perceived_ball_x > goal_line
    # Losing the ball (angles), leaving the field, or the robot overtaking the goal line.
    failure: >-
      abs(robot_y) > side_limit or abs(ball_y) > side_limit
      or robot_x > goal_line or robot_x < 0 or ball_x < 0
      or abs(true_gamma) > 90 or abs(true_phi) > 150

parameters:
  # Fault-state thresholds [ρ_th, γ_th, φ_th] of §5.4.1 and the "fast enough" speed 0.9·v_max.
  rho_th: 250
  gamma_th: 15
  phi_th: 15
  vx_fast: 90
  # The v_y and v_theta agents use tighter angles: the code uses 0.3·15 = 4.5°, the text γ_th/3.
  fine_angle: 4.5
  goal_line: 6000
  side_limit: 3000

state:
  # Ranges of the results-era tabular grid (docs/code-facts.md §6.1); Table 5.6 lists wider RBF ranges
  # (ρ ≤ 800, ±60°) that the stored runs did not use. The perceived values leave them once the ball
  # gets away (the truth times the perception draw, unclipped): the grid clips them by itself, the
  # Gymnasium/PettingZoo views clip what they return to these ranges (so their Boxes hold), and the
  # rewards read them as they are (§6.3). Widening the ranges would change the grid the runs learnt on.
  rho: {range: [0, 600], unit: mm, description: robot–ball distance}
  gamma: {range: [-40, 40], unit: deg, description: ball bearing in the robot frame}
  phi: {range: [-40, 40], unit: deg, description: robot–ball–target alignment angle}
  # Hidden: read only by the terminal conditions. Their ranges are the live region of the
  # field, not clipping bounds (the terminal tests must see values beyond them).
  robot_x: {range: [0, 6000], unit: mm, observable: false}
  robot_y: {range: [-3000, 3000], unit: mm, observable: false}
  ball_x: {range: [0, 6000], unit: mm, observable: false}
  ball_y: {range: [-3000, 3000], unit: mm, observable: false}

derived:
  # Inputs of the linear transfer source only (the learners never observe them).
  abs_gamma: {expr: abs(gamma), range: [0, 40], unit: deg, observable: false}
  abs_phi: {expr: abs(phi), range: [0, 40], unit: deg, observable: false}

dynamics:
  kind: simulator
  name: biped_dribbling
  parameters:
    noise: 0.1
    target: [8000, 0]
    ball_start: [247.5, 0]
    ball_friction: 150
    contact_radius: 30
    max_speed: [100, 40, 40]
    # max_speed × [1/3, 1/3, 1/2] per step: 100/3, 40/3, 20.
    max_acceleration: [33.333333333333336, 13.333333333333334, 20]
    # The fault-state thresholds [ρ_th, γ_th, φ_th] of the fitness's %TFS (ground truth, §6.5).
    fault_thresholds: [250, 15, 15]

# Stage 4.1 — the gait's velocity request splits into three components acting together.
# 17 values each (docs/code-facts.md §6.1); Table 5.6 gives ±50 mm/s and ±45 °/s, the code ±40 for both.
actions:
  parallel: true
  dimensions:
    v_x: {kind: continuous, range: [0, 100], step: 6.25, unit: mm/s, description: forward speed}
    v_y: {kind: continuous, range: [-40, 40], step: 5, unit: mm/s, description: lateral speed}
    v_theta: {kind: continuous, range: [-40, 40], step: 5, unit: deg/s, description: turning speed}

# Stage 4.2 — the common goal is to keep possession while advancing; the three sub-tasks
# (ball-pushing, alignment, ball-turning) are the individual goals (§5.4.1).
goals:
  common: rho <= rho_th and abs(gamma) <= gamma_th and abs(phi) <= phi_th
  individual:
    agent_x: rho <= rho_th and abs(gamma) <= gamma_th and abs(phi) <= phi_th
    agent_y: abs(phi) <= fine_angle
    agent_theta: abs(gamma) <= fine_angle and abs(phi) <= fine_angle

# Stage 4.3 — individual rewards (Eq. 5.2 as coded, docs/code-facts.md §6.3).
rewards:
  # Used only by the CRL variant: like r_x of Eq. 5.2 with the tighter angles (§5.4.2).
  global: >-
    1 if rho < rho_th and abs(gamma) < gamma_th / 3 and abs(phi) < phi_th / 3 and v_x >= vx_fast
    else -1
  individual:
    # Outside the "controlled and fast" region the penalty combines the shortfall in speed with
    # the exceeded thresholds. The code divides the vector of exceeded values by the threshold
    # vector (a MATLAB right-division, i.e. a least-squares scalar), not term by term; this
    # reading is the one that reproduces the stored runs.
    agent_x: >-
      v_x / vx_fast
      if rho <= rho_th and abs(gamma) <= gamma_th and abs(phi) <= phi_th and v_x >= vx_fast
      else -((1 - v_x / vx_fast)
             + ((rho_th * rho if rho > rho_th else 0)
                + (gamma_th * abs(gamma) if abs(gamma) > gamma_th else 0)
                + (phi_th * abs(phi) if abs(phi) > phi_th else 0))
             / (rho_th**2 + gamma_th**2 + phi_th**2))
    # Shaped bonuses inside the fine band, −1 outside (results era; HEAD shapes the tails too).
    agent_y: 1 + (1 - abs(phi) / fine_angle) if abs(phi) <= fine_angle else -1
    agent_theta: >-
      1 + (1 - abs(gamma) / fine_angle) + (1 - abs(phi) / fine_angle)
      if abs(gamma) <= fine_angle and abs(phi) <= fine_angle
      else -1

# Stage 4.4 — all three variables are needed by every agent, so the modelling is not fully
# decentralizable (§5.4.1): each agent observes the joint state [ρ, γ, φ].
agents:
  agent_x: {controls: [v_x], state: joint, reward: individual, goal: individual, description: ball-pushing}
  agent_y: {controls: [v_y], state: joint, reward: individual, goal: individual, description: alignment}
  agent_theta: {controls: [v_theta], state: joint, reward: individual, goal: individual, description: ball-turning}

# Stage 4.5 — tabular SARSA(λ) with replacing traces over a 13 × 9 × 9 grid (50 mm, 10°).
# Boltzmann selection with τ = 1 + T (the code never lets τ drop below 1) and T decayed to 5 %
# of T0 after E/dec episodes; the first action of an episode is ε-greedy with ε on the same
# schedule from 1. The thesis text writes the decay as exp(−dec·i/E).
model:
  algorithm: sarsa_lambda
  features:
    kind: tabular
    cells: {rho: 13, gamma: 9, phi: 9}
  exploration:
    kind: softmax
    temperature: 70
    offset: 1
    decay: {kind: five_percent, rate: 6}
    first_action_epsilon: {kind: five_percent, rate: 6}
  learning:
    alpha: 0.5
    gamma: 0.99
    lambda: 0.9
    traces: replacing
    q_init: 0

# §5.4.3: global fitness F = ((100 − %SFmax) + %TFS)/2 from the simulator, lower is better;
# 35 % is the time-to-threshold level of Table 5.7. 25 runs × 2000 episodes. Table 5.7's values
# are the last 30 % of the stored runs (the code's interval 0.7), not the last 10 % of §5.1.
experiment:
  runs: 25
  episodes: 2000
  seed: 2015
  performance: {kind: simulator, name: fitness, aggregate: global, higher_is_better: false, threshold: 35}
  final_window: 0.3

# Table 5.1 parameters (checked against the stored runs, docs/code-facts.md §6.4); Table 5.7 as references.
variants:
  DRL-Ind:
    description: independent learners, no coordination
    reference: {table: "5.7", value: 23.29, note: "the stored run's last 10 % is 22.51"}
    overrides:
      model:
        learning: {alpha: 0.5, lambda: 0.9}
        exploration: {temperature: 70, decay: {rate: 6}, first_action_epsilon: {rate: 6}}
  # Table 5.7's CAdec value is the May 2016 run (file `…_MA1_alpha0.2_lambda0.8_softmax11_decay7`,
  # docs/code-facts.md §6.4): the probability of the executed Boltzmann action, no 1/17 bias, no
  # offset, c clipped to [0.001, 1]. The thesis figure's earlier run (Dec 2015: α 0.1, λ 0.9,
  # T0 21, dec 8, bias 1/17, +1e−3, clip [0, 1]) is not what the table reports; with drlspec it
  # levels off near F = 27.6 against that file's 19.6, which we report but do not train by default.
  DRL-CAdec:
    description: decremental cooperative adaptation
    reference:
      table: "5.7"
      value: 20.44
      note: "the last-30 % value of the May 2016 run; its last 10 % is 20.3"
    overrides:
      model:
        learning: {alpha: 0.2, lambda: 0.8}
        exploration: {temperature: 11, decay: {rate: 7}, first_action_epsilon: {rate: 7}}
        coordination: {kind: cadec, probability_of: executed, bias: false, offset: 0, clip: [0.001, 1]}
  # No stored run; the CA form is assumed to be the Dec 2015 one (bias 1/17, +1e−3, clip [0, 1]),
  # the only one of that period.
  DRL-CAinc:
    description: incremental cooperative adaptation (did not converge within 2000 episodes)
    reference: {table: "5.7", value: 61.34}
    overrides:
      model:
        learning: {alpha: 0.3, lambda: 0.9}
        exploration: {temperature: 70, decay: {rate: 11}, first_action_epsilon: {rate: 11}}
        coordination: {kind: cainc, probability_of: executed, bias: true, offset: 0.001, clip: [0, 1]}
  # Leniency replaces the decaying temperature in action selection (tabular lenient softmax,
  # docs/code-facts.md §2.3); T0 and dec only keep the Boltzmann mode on.
  DRL-Lenient:
    description: lenient learners
    reference: {table: "5.7", value: 17.78}
    overrides:
      model:
        learning: {alpha: 0.1, lambda: 0.9}
        exploration: {form: lenient, offset: 0.00001}
        coordination: {kind: lenient, kappa: 1.5, beta: 0.9}
  # Table 5.7's 16.36 is the last 10 % of the original's RC-2015/results/resultsFull_NASh-v2-20runs-
  # Noise01-expl8.mat (20 runs, made 2015-05-26 by the code of commits a2f59d7/b2fa352, 2015-05-25/26).
  # From that code: NeASh over action indices (space: index, docs/code-facts.md §10.3), the source's
  # index nudged by 2·n·(1 − p) and the greedy index (first of equals) by n′·ε, n and n′ two
  # draws, one test number per agent; p and ε from 1 decayed to 5 % after E/8 episodes (file name
  # "expl8"); α 0.5, λ 0.9, γ = 1; the source reads the perceived state unclipped; a γ, φ grid of
  # ±30° (13 × 7 × 7). Assumed: Q0 = +5 (the NeASh runs committed around it use 5) and the
  # controller of the Dec 2015 code, V_x = 2ρ − ½|γ| − ½|φ|, V_y = −φ, V_θ = γ − 0.3φ: the run's
  # own controller is not in any commit (alone it scored F ≈ 16.4 in the file's first episode; this
  # one scores ≈ 41 here). Not reproduced: that code kept the eligibility traces from one episode to
  # the next, and chose each episode's first action ε-greedily, not by the transfer rule.
  DRL+Transfer:
    description: independent learners accelerated by nearby action sharing from a linear controller
    reference: {table: "5.7", value: 16.36, note: "last 10 % of the May 2015 file; its last 30 % is 16.29"}
    overrides:
      state:
        gamma: {range: [-30, 30]}
        phi: {range: [-30, 30]}
      model:
        features: {cells: {rho: 13, gamma: 7, phi: 7}}
        learning: {alpha: 0.5, lambda: 0.9, gamma: 1, q_init: 5}
        exploration: {first_action_epsilon: {kind: five_percent, rate: 8}}
        transfer:
          kind: neash
          probability: 1
          decay: {kind: five_percent, rate: 8}
          space: index
          index_noise: {source: 2, target: 1, epsilon: 1, epsilon_decay: {kind: five_percent, rate: 8}}
          synchronized: false
          clip_inputs: false
      agents:
        agent_x:
          model:
            transfer:
              source:
                kind: linear
                inputs: [rho, abs_gamma, abs_phi]
                gains: {v_x: [2, -0.5, -0.5]}
        agent_y:
          model:
            transfer:
              source: {kind: linear, inputs: [phi], gains: {v_y: [-1]}}
        agent_theta:
          model:
            transfer:
              source: {kind: linear, inputs: [gamma, phi], gains: {v_theta: [1, -0.3]}}
  # Table 6.4 (thesis §6.4.2): DRL-Ind against DRL+CoSh and DRL+NeASh from a source of about 45 %
  # fitness. The thesis ran them in the SimRobot 3D simulator (1000 episodes, 10 runs, RBF
  # features); here they run on this 2D world with its tabular grid, 2000 episodes and 25 runs.
  # Table 6.1's parameters: α 0.2, λ 0.9, γ 0.99, ε-greedy from ε0 = 1 (DRL-Ind dec 20, CoSh dec
  # 30), NeASh ϱ 5 with β0 = 0.5 and dec 10; "configured in the same way as for the kicking
  # problem", so ε and β decay as exp(−dec·i/E) (Eq. 6.3; the dribbling code decays both to 5 %
  # instead, docs/code-facts.md §6.6). The source is the later code's controller
  # (V_x = 1.3ρ − ½|γ| − ½|φ|, V_y = −9φ, V_θ = 5(γ − 0.4φ)), Q0 = −5 for CoSh and +5 for NeASh,
  # and one test number (and noise draw) per step shared by the agents (HEAD code, §6.6).
  DRL-Ind-T6.4:
    description: independent learners from scratch with Table 6.1's parameters (Table 6.4's baseline)
    reference: {table: "6.4", value: 29.19, note: "3D simulator, 10 runs; time to F < 30: 845 episodes"}
    overrides:
      model:
        exploration: {kind: epsilon_greedy, epsilon: 1, decay: {kind: exponential, rate: 20}}
        learning: {alpha: 0.2, lambda: 0.9}
  DRL+CoSh:
    description: control sharing from the linear controller
    reference: {table: "6.4", value: 22.40, note: "3D simulator, 10 runs; time to F < 30: 267 episodes"}
    overrides:
      model:
        exploration: {kind: epsilon_greedy, epsilon: 1, decay: {kind: exponential, rate: 30}}
        learning: {alpha: 0.2, lambda: 0.9, q_init: -5}
        transfer: {kind: cosh, probability: 1, decay: {kind: exponential, rate: 30}, synchronized: true}
      agents: &head_source
        agent_x:
          model:
            transfer:
              source:
                kind: linear
                inputs: [rho, abs_gamma, abs_phi]
                gains: {v_x: [1.3, -0.5, -0.5]}
        agent_y:
          model:
            transfer:
              source: {kind: linear, inputs: [phi], gains: {v_y: [-9]}}
        agent_theta:
          model:
            transfer:
              source: {kind: linear, inputs: [gamma, phi], gains: {v_theta: [5, -2]}}
  # NeASh selects by its own rule (Algorithm 6.1); the ε schedule below only mirrors β's.
  DRL+NeASh:
    description: nearby action sharing from the linear controller
    reference: {table: "6.4", value: 22.04, note: "3D simulator, 10 runs; time to F < 30: 225 episodes"}
    overrides:
      model:
        exploration: {kind: epsilon_greedy, epsilon: 1, decay: {kind: exponential, rate: 10}}
        learning: {alpha: 0.2, lambda: 0.9, q_init: 5}
        transfer:
          kind: neash
          probability: 0.5
          decay: {kind: exponential, rate: 10}
          noise_scale: 5
          synchronized: true
      agents: *head_source
  # §5.4.2: only five actions per dimension gave a learnable CRL, and only on a noiseless model
  # with ground-truth observations; ε-greedy with Table 5.1's ε = 0.3, dec = 10. The thesis gives
  # the count, not the values: an even 5-point grid over each range is assumed.
  CRL:
    description: one agent over 5 × 5 × 5 = 125 joint actions, noiseless simulator
    scheme: centralized
    reference: {table: "5.7", value: 34.93}
    overrides:
      dynamics: {parameters: {noise: 0}}
      actions:
        dimensions:
          v_x: {step: 25}
          v_y: {step: 20}
          v_theta: {step: 20}
      model:
        learning: {alpha: 0.5, lambda: 0.9}
        exploration: {kind: epsilon_greedy, epsilon: 0.3, decay: {kind: five_percent, rate: 10}}
