"""The short explanations the walk-through prints before each stage's questions."""

from __future__ import annotations

PROBLEM = """\
Before any learning, describe the world the agents act in: the state variables
(each with a range: learners place their features over it and it bounds the
observation space; it is not a clipping bound, so write clip(...) in the
dynamics where the world stops), named constants, how long an episode may last and where it
starts. Nothing in this part is about agents yet."""

ACTIONS = """\
Decentralized RL splits the *action space*, not the world. Describe the action
as named dimensions (one per actuator or control input). If M ≥ 2 of them can
all be applied in the same step — two wheels, the joints of an arm, the x and
y pushes of a car — each dimension can get its own learner: M small agents
instead of one agent over every combination of actions. That is Proposition 1.
If only one of them can act per step (the actions are mutually exclusive),
there is nothing to run in parallel: the problem is not decentralizable."""

NOT_DECENTRALIZABLE = """\
Splitting such an action space would give agents that are never allowed to act
at the same time, so they could not learn in parallel. The honest model is one
centralized agent choosing among all the actions. (The original 5-action 3D
mountain car is such a case; letting both pushes act together, as its 9-action
version does, is what makes it decentralizable.)"""

DYNAMICS = """\
The validator and the generated simulator need one step of the world. Write
it as update equations, applied top to bottom: each line is `name = expression`
and may use the state, the actions, the parameters and any name assigned above
it (a name that is not a state variable is a temporary helper). Expressions
know + - * / ** %, comparisons, `a if condition else b` and functions such as
cos, sin, atan2, sqrt, abs, min, max, clip(x, lo, hi), uniform(lo, hi).
(Robot arms can instead be declared as a kinematic chain of Denavit–Hartenberg
rows, and some worlds exist as built-in simulators: edit the YAML for those.)"""

GOALS = """\
A decentralized team always has one common goal: what must be true when the
task is done. You may also give each agent a sub-goal of its own (e.g. "reach
the east top"); that makes each learner's job more specific, but the
individual goals, once all reached, must add up to the common goal. A goal is
a condition on the state: comparisons joined with and/or/not."""

REWARDS = """\
The reward tells an agent, every step, how well it is doing. With only a
common goal, all agents learn from one global reward; with individual goals,
each agent gets its own reward built on its goal. Design them as in
single-agent RL, with one firm rule: an agent must be able to observe, or to
influence through its own actions, every variable its reward uses. A reward is
a number, e.g. `0 if goal else -1` (minus one per step until the goal)."""

STATES = """\
The actions are split; can the state be split too? If not every variable
matters to every agent, each agent can get its own, smaller state vector: the
problem is then *fully* decentralizable (Proposition 2) and each learner needs
far less memory. If every agent needs everything, they all share the joint
state vector. Individual rewards do not force individual states: what an agent
needs follows from its reward, its goal and how the dynamics couple the
variables. Dropping a variable it needs makes its state ambiguous."""

MODEL = """\
Each agent now has its own states, actions and reward, so each one is an
ordinary single-agent RL problem. Pick the algorithm as you would for one
agent: tabular Q-learning or SARSA for small discrete states, SARSA(λ) with
function approximation (RBF features) for continuous states. Then decide how
it explores and how fast it learns. Here all agents share one model; in the
YAML any agent may override parts of it (its own features, parameters, even
algorithm). Last, the learners may run independently or be coordinated."""

COORDINATION = """\
Coordination: `none` — independent learners (DRL-Ind); `lenient` — early on,
an agent ignores some bad outcomes (likely caused by a teammate still
exploring), less and less as each state-action pair is visited (κ scales the
leniency, β decays it per visit); `cadec` / `cainc` — cooperative adaptation:
all agents scale their learning rate by a factor taken from the least
confident agent, shrinking (cadec) or growing (cainc) as they coordinate."""

EXPERIMENT = """\
One learning run is noisy. An experiment repeats independent runs, each with
its own seed, of a number of episodes, and averages their learning curves; an
episode is scored by its return (the sum of rewards, averaged over agents)."""

RESULT = """\
The answers are assembled into a spec and checked by the same validator as
`drlspec validate`. Its notes (info) report what the analysis concluded."""
