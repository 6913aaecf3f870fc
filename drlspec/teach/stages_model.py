"""Stage 4.5 (each agent's RL model) and the experiment, the walk-through's last questions."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from drlspec.teach import texts
from drlspec.teach.checks import choice, integer_in, number_in
from drlspec.teach.draft import DEFAULT_CORES, Draft
from drlspec.teach.session import Invalid, Session
from drlspec.teach.stages_agents import draft_notes

ALGORITHMS = ("sarsa_lambda", "sarsa", "q_learning", "fuzzy_q")
FEATURES = ("rbf", "tabular")
EXPLORATION = ("epsilon_greedy", "softmax")
COORDINATION = ("none", "lenient", "cadec", "cainc")


def _grid(variables: list[str], low: int, high: int, what: str) -> Callable[[str], dict[str, int]]:
    """A check for `name=count …`: counts for some variables, the default for the rest."""

    def check(text: str) -> dict[str, int]:
        counts = dict.fromkeys(variables, DEFAULT_CORES)
        for token in text.replace(",", " ").split():
            name, eq, value = token.partition("=")
            if not eq:
                raise Invalid(f"write `name=count`, e.g. `{variables[0]}=9` (got '{token}')")
            if name not in counts:
                raise Invalid(f"'{name}' is not an observed variable ({', '.join(variables)})")
            counts[name] = integer_in(low, high, f"number of {what} for {name}")(value)
        return counts

    return check


def model_stage(s: Session, d: Draft) -> None:
    """Stage 4.5: algorithm, features, exploration, learning parameters, coordination."""
    s.heading("Stage 4.5 — Each agent's RL model")
    s.explain(texts.MODEL)
    s.say()
    model: dict[str, Any] = {}
    model["algorithm"] = s.ask(f"Algorithm ({', '.join(ALGORITHMS)})", choice(ALGORITHMS), "sarsa_lambda")
    kind = s.ask("Features: Gaussian RBF grid or table (rbf, tabular)", choice(FEATURES), "rbf")
    variables = d.observed()
    unit, low, high = ("cores", 2, 1000) if kind == "rbf" else ("cells", 1, 100_000)
    default = " ".join(f"{name}={DEFAULT_CORES}" for name in variables)
    counts = s.ask(
        f"{unit.capitalize()} per variable (`name=count`; unnamed ones keep {DEFAULT_CORES})",
        _grid(variables, low, high, unit),
        default,
    )
    model["features"] = {"kind": kind, unit: counts}
    model["exploration"] = _exploration(s)
    learning: dict[str, Any] = {
        "alpha": s.ask("Learning rate α", number_in(0, 1, low_open=True, what="α"), "0.1"),
        "gamma": s.ask("Discount factor γ", number_in(0, 1, low_open=True, what="γ"), "0.99"),
    }
    if model["algorithm"] == "sarsa_lambda":
        learning["lambda"] = s.ask("Eligibility-trace decay λ", number_in(0, 1, high_open=True, what="λ"), "0.9")
    model["learning"] = learning
    if d.decentralized:
        s.say()
        s.say(texts.COORDINATION)
        s.say()
        model["coordination"] = _coordination(s)
    d.model = model
    for rule in ("resources-memory", "resources-action-search"):
        for note in draft_notes(d, rule):
            s.conclude(note[0].upper() + note[1:] + ".")


def _exploration(s: Session) -> dict[str, Any]:
    kind = s.ask("Exploration (epsilon_greedy, softmax)", choice(EXPLORATION), "epsilon_greedy")
    if kind == "epsilon_greedy":
        result: dict[str, Any] = {
            "kind": kind,
            "epsilon": s.ask("Exploration probability ε", number_in(0, 1, low_open=True, what="ε"), "0.1"),
        }
    else:
        result = {
            "kind": kind,
            "temperature": s.ask("Softmax temperature τ", number_in(0, None, low_open=True, what="τ"), "1"),
        }
    rate = s.ask(
        "After each episode, multiply it by (1 keeps it constant)",
        number_in(0, 1, low_open=True, what="decay factor"),
        "1",
    )
    if rate != 1:
        result["decay"] = {"kind": "multiplicative", "rate": rate}
    return result


def _coordination(s: Session) -> dict[str, Any]:
    kind = s.ask(f"Coordination ({', '.join(COORDINATION)})", choice(COORDINATION), "none")
    result: dict[str, Any] = {"kind": kind}
    if kind == "lenient":
        result["kappa"] = s.ask("Leniency coefficient κ", number_in(0, None, low_open=True, what="κ"), "3")
        result["beta"] = s.ask("Leniency decay β", number_in(0, 1, low_open=True, high_open=True, what="β"), "0.75")
    return result


def experiment_stage(s: Session, d: Draft) -> None:
    """How the scheme is evaluated."""
    s.heading("Experiment — how to evaluate it")
    s.explain(texts.EXPERIMENT)
    s.say()
    runs = s.ask("Independent runs", integer_in(1, 10_000, "number of runs"), "25")
    episodes = s.ask("Episodes per run", integer_in(1, 10_000_000, "number of episodes"), "200")
    seed = s.ask("Random seed", integer_in(0, 2**32 - 1, "seed"), "0")
    d.experiment = {
        "runs": runs,
        "episodes": episodes,
        "seed": seed,
        "performance": {"kind": "return", "aggregate": "mean_over_agents"},
    }
    s.conclude(f"{runs} runs × {episodes} episodes, scored by the return per episode.")
