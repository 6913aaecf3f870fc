# Ball-pushing with a differential robot (thesis §5.3, Tables 5.1, 5.4 and 5.5).
# Facts of the code that produced the stored results (Oct–Dec 2015): docs/code-facts.md §4,
# and §5 for the fuzzy Q-learning agent of DRL-Hybrid. Where the thesis text and that code
# differ, the code is written and the text noted; the physics is the registered simulator.
drlspec: 1

problem:
  name: ball_pushing
  title: Ball-pushing with a differential robot
  description: >
    A small differential-drive robot (Miabot Pro) has to push a ball, placed 20 cm in front of
    an 800 × 800 mm field's goal, across the goal line between the posts. It chooses a forward
    speed and a change of its turning speed; the decentralized model gives each of the two an
    agent, both learning from the same reward.
  source: Leottau (2017), thesis §5.3; Leottau, Vatsyayan, Ruiz-del-Solar & Babuška, RoboCup 2016
  time_step: 0.2
  # 500 steps (docs/code-facts.md §4.2).
  max_time: 100
  # The start is the simulator's: robot pose uniform behind the ball (y ≥ 400), redrawn until
  # ρ ≤ 880, |γ| ≤ 49.5°, |φ| ≤ 49.5° (1.1 × the feature ranges); `test_start` switches to the
  # narrower distribution of the greedy tests.
  terminal:
    success: goal > 0
    # Robot or ball off the field, or the robot turned away from the ball or the goal. The
    # original tests the true angles: the perceived gamma, phi are clipped to ±45°.
    failure: >-
      robot_x < 0 or robot_x > field or robot_y < 0 or robot_y > field
      or ball_x < 0 or ball_x > field or ball_y < 0 or ball_y > field
      or abs(true_gamma) > 170 or abs(true_phi) > 170

parameters:
  field: 800
  # Normalisers of Eq. (5.1). The code's values; Table 5.4 lists ρ ≤ 1000 mm.
  rho_max: 800
  angle_max: 45
  # The goal bonus falls from 11 at the centre to 3 at a post 75 mm away (docs/code-facts.md §4.3).
  half_goal: 75

state:
  # Feature ranges of the code (docs/code-facts.md §4.1); Table 5.4 lists ρ ≤ 1000 mm and ω within ±10 °/s.
  rho: {range: [0, 800], unit: mm, description: robot–ball distance}
  gamma: {range: [-45, 45], unit: deg, description: ball bearing in the robot frame}
  phi: {range: [-45, 45], unit: deg, description: robot–ball–target alignment angle}
  omega: {range: [-5, 5], unit: deg/s, description: current turning speed (v_w of the thesis)}
  # Hidden: read only by the terminal conditions and the goal bonus. The pose ranges are the
  # field, not clipping bounds (the terminal tests see values beyond them; only the Gym/PettingZoo views clip).
  robot_x: {range: [0, 800], unit: mm, observable: false}
  robot_y: {range: [0, 800], unit: mm, observable: false}
  ball_x: {range: [0, 800], unit: mm, observable: false}
  ball_y: {range: [0, 800], unit: mm, observable: false}
  goal: {range: [0, 1], observable: false, description: 1 on the step the ball enters the goal}
  goal_offset: {range: [0, 75], unit: mm, observable: false, description: distance of that crossing from the goal centre}

dynamics:
  kind: simulator
  name: differential_robot_pushing
  parameters:
    noise: 0.01
    field_size: 800
    goal_width: 150
    ball_friction: 15
    contact_radius: 65
    contact_angle: 35
    max_speed: [60, 5]
    max_acceleration: [30, 2.5]
    test_start: false

# Stage 4.1 — linear speed and angular acceleration act together (Table 5.4). The thesis's
# optimisation found 7 speeds best for DRL-Ind, but the stored runs of every scheme use 5.
actions:
  parallel: true
  dimensions:
    v_x: {kind: continuous, range: [0, 60], step: 15, unit: mm/s, description: requested linear speed}
    d_omega:
      kind: discrete
      values: [-2, 0, 2]
      labels: [negative, neutral, positive]
      unit: deg/s
      description: increment of the turning speed per step

# Stage 4.2 — score a goal. The thesis names two sub-tasks (ball-shooting for v_x,
# ball-goal-aligning for ω) but rewards both agents alike, so no individual goals are declared.
goals:
  common: goal > 0

# Stage 4.3 — one reward for CRL and DRL (Eq. 5.1 as coded, docs/code-facts.md §4.3). The code divides the
# vector [ρ, |γ|, |φ|] by the row of maxima (a MATLAB right-division, a least-squares scalar):
# the angles weigh about 300 times less than the term-by-term sum of Eq. 5.1 suggests. A goal
# pays 3 … 11 by how close to the centre the ball crosses, instead of Eq. 5.1's +1.
rewards:
  global: >-
    10 * (1.1 - goal_offset / half_goal) if goal > 0
    else -(rho_max * rho + angle_max * abs(gamma) + angle_max * abs(phi))
    / (rho_max**2 + 2 * angle_max**2)

# Stage 4.4 — both agents observe the joint state, as the centralized model does. The thesis
# notes that dropping ω from the v_x agent's state would make the model fully decentralized.
agents:
  agent_v: {controls: [v_x], state: joint, reward: global, goal: common, description: ball-shooting}
  agent_w: {controls: [d_omega], state: joint, reward: global, goal: common, description: ball-goal-aligning}

# Stage 4.5 — RBF SARSA(λ) with Boltzmann selection, τ = 1e−5 + T, T falling to 5 % of T0
# after E/dec episodes (the thesis writes exp(−dec·i/E)). The angle cores are hand-placed,
# dense near zero (docs/code-facts.md §4.4); ρ and ω cores are even with σ = half the spacing.
model:
  algorithm: sarsa_lambda
  features:
    kind: rbf
    cores:
      rho: 5
      gamma: &angle_axis
        centres: [-45, -15, 0, 15, 45]
        widths: [30, 15, 8, 15, 30]
      phi: *angle_axis
      omega: 5
    width: half_spacing
  exploration:
    kind: softmax
    temperature: 1.1
    offset: 0.00001
    decay: {kind: five_percent, rate: 10}
  learning:
    alpha: 0.3
    gamma: 0.99
    lambda: 0.9
    traces: accumulating
    trace_update: single
    q_init: 0
    # The original bootstraps on the goal step as on any other (docs/code-facts.md §9).
    bootstrap_terminal: true

# §5.3.3: % of scored goals, 25 runs × 1000 episodes. Table 5.5 reports instead a greedy test of
# each scheme's best run over 1000 episodes from the test start distribution.
experiment:
  runs: 25
  episodes: 1000
  seed: 2015
  performance: {kind: success_rate, name: scored goals, aggregate: global, higher_is_better: true}
  final_window: 0.1

# Parameters of the stored runs (docs/code-facts.md §4.5), which Table 5.1 rounds (T0 = 1.1 → 1; CAinc
# T0 = 0.5 is printed as 5). References: Table 5.5, greedy test of the best policy, % goals.
variants:
  CRL:
    description: one agent over the 5 × 3 = 15 joint actions
    scheme: centralized
    reference: {table: "5.5", value: 62.15}
    overrides:
      model:
        learning: {alpha: 0.5, lambda: 0.9}
        exploration: {temperature: 2, decay: {rate: 7}}
  DRL-Ind:
    description: independent learners, no coordination
    reference: {table: "5.5", value: 75.28}
    overrides:
      model:
        learning: {alpha: 0.3, lambda: 0.9}
        exploration: {temperature: 1.1, decay: {rate: 10}}
  # CA of the pushing code: probability of the executed softmax action at s', each agent's
  # uniform 1/N subtracted (1/5 and 1/3), +1e−6, clipped to [0, 1]; the first transition of an
  # episode has c = 0, so it is not learned (docs/code-facts.md §4.5).
  DRL-CAdec:
    description: decremental cooperative adaptation
    reference: {table: "5.5", value: 76.69}
    overrides:
      model:
        learning: {alpha: 0.4, lambda: 0.95}
        exploration: {temperature: 1.1, decay: {rate: 10}}
        coordination: {kind: cadec, probability_of: executed, bias: true, offset: 0.000001, clip: [0, 1], initial: 0}
  # The heterogeneous action sets (5 vs 3) are why the thesis sees CAinc learn slowly here;
  # the original corrects each probability by its 1/N, hence `bias: true`.
  DRL-CAinc:
    description: incremental cooperative adaptation
    reference: {table: "5.5", value: 71.24, note: "the stored greedy test of this run gives 58.1"}
    overrides:
      experiment: {runs: 29}
      model:
        learning: {alpha: 0.3, lambda: 0.95}
        exploration: {temperature: 0.5, decay: {rate: 13}}
        coordination: {kind: cainc, probability_of: executed, bias: true, offset: 0.000001, clip: [0, 1], initial: 0}
  # Two lenient runs were stored. β = 0.7 is Table 5.1's and the thesis figure's curve;
  # β = 0.6 is the one whose greedy test is close to Table 5.5. The lenient temperatures drive
  # the softmax; T0 = 2 only switches it on.
  DRL-Lenient-b0.7:
    description: lenient learners, β = 0.7
    reference: {table: "5.5", value: 75.76, note: "the stored greedy test of this run gives 37.6"}
    overrides:
      model:
        learning: {alpha: 0.3, lambda: 0.95}
        exploration: {temperature: 2, decay: {rate: 8}, form: lenient, offset: 0.01}
        coordination: {kind: lenient, kappa: 1, beta: 0.7}
  DRL-Lenient-b0.6:
    description: lenient learners, β = 0.6
    reference: {note: "not in the thesis tables; the stored greedy test gives 73.8"}
    overrides:
      model:
        learning: {alpha: 0.2, lambda: 0.95}
        exploration: {temperature: 2, decay: {rate: 8}, form: lenient, offset: 0.01}
        coordination: {kind: lenient, kappa: 1, beta: 0.6}
  # Stage 4.5 flexibility: v_x is learned by fuzzy Q-learning over three speed levels (used as
  # a continuous blend of 0, 30, 60 mm/s), ω by the usual SARSA(λ) agent. This run used 3
  # ω-cores (−5, 0, 5; σ = 2.5). The fuzzy agent acts greedily (Table 5.1), its rules taking
  # the first best speed on ties as the code's `max` does (docs/code-facts.md §5).
  DRL-Hybrid:
    description: fuzzy Q-learning for v_x alongside SARSA(λ) for ω
    reference: {table: "5.5", value: 73.97}
    overrides:
      actions:
        dimensions:
          v_x: {kind: discrete, values: [0, 30, 60], unit: mm/s, description: requested linear speed}
      agents:
        agent_v:
          model: {algorithm: fuzzy_q, exploration: {kind: greedy, ties: first}}
      model:
        features: {cores: {omega: 3}}
        learning: {alpha: 0.3, lambda: 0.95}
        exploration: {temperature: 1.1, decay: {rate: 9}}
