# Scripted answers of the thesis's worked example, the 3D mountain car (Leottau 2017,
# ch. 4 and §5.2), replayed by `drlspec teach --example mountain-car-3d`.
# One entry per stage: `stage` matches the start of the stage heading, `comment` is
# printed under it, `answers` are fed one per line ("" is pressing Enter).
- stage: Problem
  comment: >
    An under-powered car on a 3D surface has to climb to the north-east summit.
    Positions lie in [-1.2, 0.6], speeds in [-0.07, 0.07]; the car starts at rest
    in the valley and an episode is cut after 5,000 steps.
  answers:
    - mountain_car_3d
    - 3D mountain car
    - "x -1.2 0.6 # position along the east-west axis"
    - "x_dot -0.07 0.07 # velocity along x"
    - "y -1.2 0.6 # position along the south-north axis"
    - "y_dot -0.07 0.07 # velocity along y"
    - ""
    - goal_position = 0.5
    - power = 0.001
    - gravity = 0.0025
    - friction = 0.999
    - ""
    - -pi / 6
    - ""
    - -pi / 6
    - ""
    - "5000"
- stage: Stage 4.1
  comment: >
    The original task has five exclusive actions (one push per step) and is not
    decentralizable. Letting the east-west and south-north pushes act together
    (nine joint actions) gives two parallel dimensions, one agent each.
  answers:
    - fx -1=West 0=Neutral 1=East
    - fy -1=South 0=Neutral 1=North
    - ""
    - "yes"
    - "agent_x: fx"
    - "agent_y: fy"
    - ""
- stage: Dynamics
  comment: >
    Each push changes its axis's speed by `power`, gravity pulls along cos(3·position),
    and friction damps the speed; diagonal pushes are scaled to unit length. At a wall
    the car stops.
  answers:
    - heading = atan2(fy, fx)
    - force_x = abs(fx) * cos(heading)
    - force_y = abs(fy) * sin(heading)
    - x_dot = clip(friction * (x_dot + power * force_x - gravity * cos(3 * x)), -0.07, 0.07)
    - y_dot = clip(friction * (y_dot + power * force_y - gravity * cos(3 * y)), -0.07, 0.07)
    - x = x + x_dot
    - y = y + y_dot
    - x_dot = 0 if x <= -1.2 or x >= 0.6 else x_dot
    - y_dot = 0 if y <= -1.2 or y >= 0.6 else y_dot
    - x = clip(x, -1.2, 0.6)
    - y = clip(y, -1.2, 0.6)
    - ""
- stage: Stage 4.2
  comment: >
    The team must reach the north-east corner; agent_x is given the east top and
    agent_y the north top, which together are exactly that corner.
  answers:
    - x >= goal_position and y >= goal_position
    - ""
    - "yes"
    - x >= goal_position
    - y >= goal_position
- stage: Stage 4.3
  comment: >
    Minus one per step until the goal: the defaults built from the goals are exactly
    the thesis's global reward and its individual rewards r^x and r^y.
  answers:
    - ""
    - ""
    - ""
- stage: Stage 4.4
  comment: >
    The base scheme (DRL-ObsF) lets both agents observe the joint state even though
    each could get by with its own axis (the DRL-ObsL variants of the spec do that).
  answers:
    - joint
    - joint
- stage: Stage 4.5
  comment: >
    SARSA(λ) over Gaussian RBF features (9 cores for positions, 6 for speeds),
    ε-greedy exploration with ε shrunk by 0.99 after every episode, γ = 0.99,
    independent learners (DRL-Ind).
  answers:
    - ""
    - ""
    - x=9 x_dot=6 y=9 y_dot=6
    - ""
    - "0.06"
    - "0.99"
    - "0.2"
    - ""
    - "0.95"
    - ""
- stage: Experiment
  comment: >
    As in the thesis: 25 independent runs of 300 episodes, scored by the return.
  answers:
    - ""
    - "300"
    - "2015"
