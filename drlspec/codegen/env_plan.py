"""What goes into a generated environment module, as plain data for ``env.py.j2``.

The environment's vector holds the state variables, then the dynamics outputs (a kinematic
chain's tool position), then the derived quantities, so every function works on one array.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, field

from drlspec.codegen.casadi_python import function_to_python
from drlspec.codegen.pycode import Layout, expression, local, number, wrap_statement
from drlspec.envs.kinematics import forward_kinematics, joint_variables
from drlspec.resolved import SIMULATORS, names_in
from drlspec.resolved import variable_ranges as resolved_ranges
from drlspec.spec.build import LoadedSpec
from drlspec.spec.problem import EquationsDynamics, KinematicChainDynamics, SimulatorDynamics

MAX_RESET_ATTEMPTS = 10_000


@dataclass
class Function:
    """A generated function: its signature pieces, docstring and body lines."""

    name: str
    args: str
    doc: str
    body: list[str] = field(default_factory=list)
    returns: str = ""
    compiled: bool = True
    """Rendered with ``@njit``; False for plain Python (a function that calls a pymunk world)."""

    def lines(self) -> list[str]:
        """The body, with over-long statements wrapped."""
        return [piece for line in self.body for piece in wrap_statement(line)]


def _outputs(loaded: LoadedSpec) -> list[str]:
    dynamics = loaded.spec.dynamics
    return list(dynamics.tool) if isinstance(dynamics, KinematicChainDynamics) else []


def vector_layout(loaded: LoadedSpec) -> Layout:
    """State, then outputs, then derived quantities (a simulator's vector is all its variables)."""
    spec = loaded.spec
    if isinstance(spec.dynamics, SimulatorDynamics):
        return Layout((*SIMULATORS[spec.dynamics.name].variables, *spec.derived))
    return Layout((*spec.state, *_outputs(loaded), *spec.derived))


def variable_ranges(loaded: LoadedSpec) -> dict[str, tuple[float, float]]:
    """The range of every state variable, derived quantity and kinematic-chain tool output."""
    return resolved_ranges(loaded.spec)


def action_layout(loaded: LoadedSpec) -> Layout:
    """The action vector: one entry per action dimension, in declaration order."""
    return Layout(tuple(loaded.spec.actions.dimensions))


def _free(texts: Iterable[str | None]) -> set[str]:
    names: set[str] = set()
    for text in texts:
        names |= names_in(text)
    return names


def _derived_lines(loaded: LoadedSpec) -> list[str]:
    """Outputs and derived quantities from the (new) state held in local variables."""
    lines: list[str] = []
    dynamics = loaded.spec.dynamics
    if isinstance(dynamics, KinematicChainDynamics):
        joints = [local(name) for name in joint_variables(dynamics)]
        tool = [local(name) for name in dynamics.tool]
        lines += function_to_python(forward_kinematics(dynamics), [joints], [tool])
    for name, derived in loaded.spec.derived.items():
        lines.append(f"{local(name)} = {expression(derived.expr)}")
    return lines


def _reset(loaded: LoadedSpec, layout: Layout) -> Function:
    spec = loaded.spec
    lines = [f"{local(name)} = {expression(text)}" for name, text in spec.problem.reset.items()]
    lines += _derived_lines(loaded)
    fn = Function("reset", "s, rng", "Draw the initial state into ``s`` (spec: problem.reset).")
    if spec.problem.accept_reset:
        fn.body.append(f"for _attempt in range({MAX_RESET_ATTEMPTS}):")
        fn.body += [f"    {line}" for line in lines]
        fn.body += [f"    if {expression(spec.problem.accept_reset)}:", "        break"]
    else:
        fn.body += lines
    fn.body += layout.pack("s")
    return fn


def _step(loaded: LoadedSpec, layout: Layout) -> Function:
    spec, actions = loaded.spec, action_layout(loaded)
    fn = Function("step", "s, a, rng, s_next", "Advance one step (spec: dynamics); write ``s_next``.")
    dynamics = spec.dynamics
    if isinstance(dynamics, EquationsDynamics):
        texts = [text for step in dynamics.update for text in step.values()]
        used = _free([*texts, *(d.expr for d in spec.derived.values())])
        fn.body += Layout(tuple(spec.state)).unpack("s", used | set(spec.state))
        fn.body += actions.unpack("a", used)
        for step in dynamics.update:
            ((target, text),) = step.items()
            fn.body.append(f"{local(target)} = {expression(text)}")
    elif isinstance(dynamics, KinematicChainDynamics):
        fn.body += Layout(tuple(spec.state)).unpack("s")
        fn.body += actions.unpack("a", set(dynamics.actuation.values()))
        for joint, action in dynamics.actuation.items():
            low, high = spec.state[joint].range
            fn.body.append(f"{local(joint)} = clip({local(joint)} + {local(action)}, {number(low)}, {number(high)})")
    fn.body += _derived_lines(loaded)
    fn.body += layout.pack("s_next")
    return fn


def condition(name: str, text: str | None, doc: str, layout: Layout) -> Function:
    """A boolean function of the post-step vector."""
    fn = Function(name, "s", doc, returns="bool")
    if text is None:
        fn.body.append("return False")
        return fn
    fn.body += layout.unpack("s", names_in(text))
    fn.body.append(f"return {expression(text)}")
    return fn


def reward_function(name: str, texts: list[str], doc: str, loaded: LoadedSpec) -> Function:
    """Write one reward per entry of ``texts`` into ``r`` (post-step vector and actions)."""
    fn = Function(name, "s, a, s_next, r", doc)
    used = _free(texts)
    fn.body += vector_layout(loaded).unpack("s_next", used)
    fn.body += action_layout(loaded).unpack("a", used)
    fn.body += _reward_lines(texts)
    return fn


def _reward_lines(texts: list[str]) -> list[str]:
    """``r[i] = …`` per reward; a reward shared by several learners is computed once into a local."""
    shared = [text for text in dict.fromkeys(texts) if texts.count(text) > 1]
    names = {text: "reward" if len(shared) == 1 else f"reward_{k}" for k, text in enumerate(shared, 1)}
    lines = [f"{names[text]} = {expression(text)}" for text in shared]
    return lines + [f"r[{i}] = {names.get(text) or expression(text)}" for i, text in enumerate(texts)]


def _simulator_call(loaded: LoadedSpec, layout: Layout, name: str) -> Function:
    """``reset``/``step`` of a simulator world: the simulator's function, then the derived quantities."""
    spec = loaded.spec
    args, doc = {
        "reset": ("s, rng", "Draw the initial state into ``s`` (the simulator's), then the derived quantities."),
        "step": ("s, a, rng, s_next", "Advance one step (the simulator's), then the derived quantities of ``s_next``."),
    }[name]
    vector = "s" if name == "reset" else "s_next"
    fn = Function(name, args, doc, compiled=getattr(spec.dynamics, "world", "kinematic") != "pymunk")
    fn.body.append(f"simulator_{name}({args})")
    derived = list(spec.derived)
    used = _free(d.expr for d in spec.derived.values()) - set(derived)
    fn.body += layout.unpack(vector, used)
    fn.body += _derived_lines(loaded)
    fn.body += layout.pack(vector, derived)
    return fn


def env_functions(loaded: LoadedSpec) -> list[Function]:
    """reset, step, success and failure of the problem (shared by every scheme)."""
    layout = vector_layout(loaded)
    terminal = loaded.spec.problem.terminal
    functions = []
    if isinstance(loaded.spec.dynamics, SimulatorDynamics):
        functions += [_simulator_call(loaded, layout, "reset"), _simulator_call(loaded, layout, "step")]
    else:
        functions += [_reset(loaded, layout), _step(loaded, layout)]
    functions += [
        condition("success", terminal.success, "The episode succeeded (spec: problem.terminal.success).", layout),
        condition("failure", terminal.failure, "The episode failed (spec: problem.terminal.failure).", layout),
    ]
    return functions


HELPERS = ("clip", "wrap_angle", "wrap_deg", "sign", "deg", "rad", "round_half_away")


def imports_for(functions: list[Function]) -> tuple[bool, list[str]]:
    """Whether the bodies use ``math``, and which expression helpers they call."""
    body = "\n".join(line for fn in functions for line in fn.body)
    return "math." in body, [name for name in HELPERS if re.search(rf"\b{name}\(", body)]
