"""The walk-through's first stages: the problem and its state, 4.1 actions, the dynamics."""

from __future__ import annotations

import math
import re
from functools import partial
from typing import Any

from drlspec.teach import texts
from drlspec.teach.checks import expression, free_text, identifier, integer_in, number, plain, yes_no
from drlspec.teach.draft import Draft
from drlspec.teach.session import Invalid, Session, Stop

MAX_ACTION_VALUES = 1000
EXCLUSIVE_SET = "one_at_a_time"


def _taken(draft: Draft) -> set[str]:
    return set(draft.state) | set(draft.parameters) | set(draft.dimensions)


def problem_stage(s: Session, d: Draft) -> None:
    """Name, state variables, parameters, initial values and the episode limit."""
    s.heading("Problem — the world the agents act in")
    s.explain(texts.PROBLEM)
    s.say()
    d.name = s.ask("Name of the problem (letters, digits, _)", identifier, "my_problem")
    d.title = s.ask("A title for people", free_text, d.name.replace("_", " "))

    def add_state(line: str) -> None:
        text, _, note = line.partition("#")
        parts = re.sub(r"[\[\],:]", " ", text).split()
        hidden = bool(parts) and parts[-1].lower() == "hidden"
        parts = parts[:-1] if hidden else parts
        if len(parts) != 3:
            raise Invalid("write `name low high`, e.g. `x -1.2 0.6` (optionally `hidden`)")
        name = identifier(parts[0], _taken(d), "state variable name")
        low, high = number(parts[1], "lower bound"), number(parts[2], "upper bound")
        if not low < high:
            raise Invalid(f"the range must have low < high (got {low:g} and {high:g})")
        var: dict[str, Any] = {"range": [plain(low), plain(high)]}
        if hidden:
            var["observable"] = False
        if note.strip():
            var["description"] = free_text(note.strip())
        d.state[name] = var

    def state_done() -> None:
        if not d.state:
            raise Invalid("declare at least one state variable")
        if not d.observable:
            raise Invalid("every variable is hidden: at least one must be observable")

    s.ask_lines(
        "State variables, one per line as `name low high` (append `hidden` if no agent "
        "can observe it, `# text` to describe it); an empty line ends the list.",
        add_state,
        state_done,
        label="state",
    )

    def add_parameter(line: str) -> None:
        name, eq, value = line.partition("=")
        if not eq:
            raise Invalid("write `name = number`, e.g. `gravity = 0.0025`")
        key = identifier(name.strip(), _taken(d), "parameter name")
        d.parameters[key] = plain(number(value.strip(), "parameter value"))

    s.ask_lines(
        "Named constants, one per line as `name = number` (an empty line ends; "
        "press Enter right away if there are none).",
        add_parameter,
        lambda: None,
        label="parameter",
    )
    for name, var in d.state.items():
        low, high = var["range"]
        default = "0" if low <= 0 <= high else f"{(low + high) / 2:g}"
        scope = set(d.parameters) | set(d.reset)
        d.reset[name] = s.ask(
            f"Initial value of {name} (an expression; uniform(lo, hi) draws at random)",
            partial(_initial, scope=scope),
            default,
        )
    d.max_steps = s.ask("Most steps per episode", integer_in(1, 100_000_000, "step limit"), "1000")
    s.conclude(
        f"{len(d.state)} state variable(s) [{', '.join(d.state)}], "
        f"{len(d.parameters)} constant(s); episodes last at most {d.max_steps:,} steps."
    )


def _initial(text: str, scope: set[str]) -> str | int | float:
    """An initial-value expression; a plain number is kept as a number."""
    expression(text, scope, what="initial value")
    try:
        value = float(text)
    except ValueError:
        return text
    return plain(value) if math.isfinite(value) else text


def _dimension(line: str, taken: set[str]) -> tuple[str, dict[str, Any]]:
    parts = line.replace(",", " ").split()
    if len(parts) < 2:
        raise Invalid("write `name v1 v2 …` (e.g. `fx -1=West 0 1=East`) or `name continuous low high step`")
    name = identifier(parts[0], taken, "action dimension name")
    if parts[1].lower() == "continuous":
        if len(parts) != 5:
            raise Invalid("write `name continuous low high step`, e.g. `u continuous -1 1 0.25`")
        low, high, step = (number(p, "bound") for p in parts[2:])
        if not low < high or step <= 0:
            raise Invalid("need low < high and a positive step")
        if (high - low) / step + 1 > MAX_ACTION_VALUES:
            raise Invalid(f"that step gives more than {MAX_ACTION_VALUES} actions; use a larger one")
        return name, {"kind": "continuous", "range": [plain(low), plain(high)], "step": plain(step)}
    values: list[float] = []
    labels: list[str] = []
    for token in parts[1:]:
        value, eq, label = token.partition("=")
        values.append(plain(number(value, "action value")))
        if eq:
            labels.append(label)
    if len(values) < 2:
        raise Invalid("an action dimension needs at least two values to choose from")
    if len(set(values)) != len(values):
        raise Invalid("the values of a dimension must be different")
    if labels and len(labels) != len(values):
        raise Invalid("label every value (`-1=West 0=Neutral 1=East`) or none")
    dim: dict[str, Any] = {"kind": "discrete", "values": values}
    if labels:
        dim["labels"] = labels
    return name, dim


def actions_stage(s: Session, d: Draft) -> None:
    """Stage 4.1: the action dimensions, whether they act in parallel, and the agents."""
    s.heading("Stage 4.1 — Is the problem decentralizable?")
    s.explain(texts.ACTIONS)
    s.say()

    def add(line: str) -> None:
        name, dim = _dimension(line, _taken(d))
        d.dimensions[name] = dim

    def done() -> None:
        if not d.dimensions:
            raise Invalid("declare at least one action dimension")

    s.ask_lines(
        "Action dimensions, one per line: `name v1 v2 …` (values may carry labels, "
        "`-1=West`) or `name continuous low high step`; an empty line ends.",
        add,
        done,
        label="action",
    )
    dims = list(d.dimensions)
    if len(dims) == 1:
        why = f"the action space has a single dimension ('{dims[0]}')"
        _centralized(s, d, why, exclusive=False)
        return
    d.parallel = s.ask(
        f"Can {', '.join(dims)} all act in the same step (yes), or only one per step (no)?",
        yes_no,
        "yes",
    )
    if not d.parallel:
        why = f"the actions {', '.join(dims)} are mutually exclusive (one per step)"
        _centralized(s, d, why, exclusive=True)
        return
    s.conclude(
        f"Proposition 1 holds: M = {len(dims)} action dimensions act in parallel, so the "
        f"problem is decentralizable into up to {len(dims)} agents."
    )
    _split(s, d)


def _centralized(s: Session, d: Draft, why: str, *, exclusive: bool) -> None:
    s.conclude(f"Proposition 1 does not hold: {why}; the problem is not decentralizable.")
    s.say(texts.NOT_DECENTRALIZABLE)
    s.say()
    if not s.ask("Continue with one centralized agent", yes_no, "yes"):
        raise Stop(1, "Stopped at stage 4.1 as asked: no spec was written.")
    name = s.ask("Name of the agent", identifier, "agent")
    agent: dict[str, Any] = {"controls": list(d.dimensions)}
    if exclusive:
        d.exclusive = {EXCLUSIVE_SET: _one_at_a_time(d.dimensions)}
        agent["actions"] = EXCLUSIVE_SET
        members = ", ".join(d.exclusive[EXCLUSIVE_SET])
        s.conclude(
            f"One agent '{name}' chooses one of the joint actions {{{members}}} "
            f"(declared as the exclusive set '{EXCLUSIVE_SET}')."
        )
    else:
        s.conclude(f"One agent '{name}' controls {', '.join(d.dimensions)}.")
    d.agents = {name: agent}


def _one_at_a_time(dimensions: dict[str, dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Joint actions in which one dimension acts and every other rests at its neutral value."""
    values = {name: _values(dim) for name, dim in dimensions.items()}
    rest = {name: (0.0 if 0.0 in vals else vals[0]) for name, vals in values.items()}
    members: dict[str, dict[str, float]] = {"idle": {k: plain(v) for k, v in rest.items()}}
    for name, dim in dimensions.items():
        labels = dim.get("labels") or [None] * len(values[name])
        for index, (value, label) in enumerate(zip(values[name], labels, strict=True)):
            if value == rest[name]:
                continue
            key = label if label and _usable(label, members) else f"{name}_{index}"
            members[key] = {k: plain(v) for k, v in {**rest, name: value}.items()}
    return members


def _usable(label: str, members: dict[str, Any]) -> bool:
    try:
        identifier(label, members)
    except Invalid:
        return False
    return True


def _values(dim: dict[str, Any]) -> list[float]:
    if dim["kind"] == "discrete":
        return [float(v) for v in dim["values"]]
    low, high = dim["range"]
    count = round((high - low) / dim["step"]) + 1
    return [round(low + k * dim["step"], 12) for k in range(count)]


def _split(s: Session, d: Draft) -> None:
    """Which agent controls which dimensions (Enter: one agent per dimension)."""
    owner: dict[str, str] = {}
    agents: dict[str, list[str]] = {}

    def add(line: str) -> None:
        name, colon, rest = line.partition(":")
        if not colon:
            raise Invalid("write `agent: dimension …`, e.g. `agent_x: fx`")
        agent = identifier(name.strip(), agents, "agent name")
        controls = rest.replace(",", " ").split()
        if not controls:
            raise Invalid(f"say which dimension(s) {agent} controls")
        for dim in controls:
            if dim not in d.dimensions:
                raise Invalid(f"'{dim}' is not an action dimension (they are {', '.join(d.dimensions)})")
            if dim in owner or controls.count(dim) > 1:
                raise Invalid(
                    f"'{dim}' already has an agent ({owner.get(dim, agent)}); "
                    "each dimension is controlled by exactly one agent"
                )
        agents[agent] = controls
        owner.update(dict.fromkeys(controls, agent))

    def done() -> None:
        if not agents:
            for index, dim in enumerate(d.dimensions, 1):
                name = f"agent_{dim}" if len(dim) <= 42 else f"agent{index}"
                agents[name] = [dim]
            return
        missing = [dim for dim in d.dimensions if dim not in owner]
        if missing:
            raise Invalid(f"no agent controls {', '.join(missing)} yet; add a line for it")

    defaults = ", ".join(f"agent_{dim}: {dim}" for dim in d.dimensions)
    s.ask_lines(
        f"Agents, one per line as `agent: dimension …` (Enter right away for one agent "
        f"per dimension: {defaults}); an empty line ends.",
        add,
        done,
        label="agent",
    )
    d.agents = {name: {"controls": controls} for name, controls in agents.items()}
    shown = "; ".join(f"{name} controls {', '.join(c)}" for name, c in agents.items())
    if len(agents) == 1:
        s.conclude(f"A single agent: {shown}. That is a centralized model over every combination of the dimensions.")
    else:
        s.conclude(f"{len(agents)} agents: {shown}.")


def dynamics_stage(s: Session, d: Draft) -> None:
    """The update equations of one step."""
    s.heading("Dynamics — one step of the world")
    s.explain(texts.DYNAMICS)
    s.say()
    assigned: list[str] = []

    def add(line: str) -> None:
        match = re.fullmatch(r"\s*([^=\s]+)\s*=(?!=)\s*(.*)", line)
        if not match:
            raise Invalid("write `name = expression`, e.g. `x = x + x_dot`")
        target = match.group(1)
        if target in d.parameters or target in d.dimensions:
            raise Invalid(f"cannot assign to '{target}': it is a parameter or an action")
        if target not in d.state and target not in assigned:
            identifier(target, (), "name")
        scope = set(d.parameters) | set(d.state) | set(d.dimensions) | set(assigned)
        expression(match.group(2), scope, what="right-hand side")
        d.update.append({target: match.group(2).strip()})
        assigned.append(target)

    def done() -> None:
        if not d.update:
            raise Invalid("write at least one update equation")

    s.ask_lines("Update equations, one per line as `name = expression`; an empty line ends.", add, done, label="step")
    fixed = [name for name in d.state if name not in assigned]
    graph = d.view().graph
    idle = [dim for dim in d.dimensions if not graph.influenced_by([dim])]
    s.conclude(f"{len(d.update)} update step(s).")
    if fixed:
        s.say(f"  note: {', '.join(fixed)} never change(s): kept at the initial value.")
    if idle:
        s.say(f"  note: {', '.join(idle)} appear(s) in no equation: that action does nothing.")
