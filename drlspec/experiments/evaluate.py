"""The greedy test of a trained scheme: a stored policy run without exploration or learning.

Ball-pushing as the thesis tests it (docs/code-facts.md §4.6): the best run's policy (best by
its learning-phase index, the mean over the spec's final window), 1000 episodes from the
simulator's greedy-test start distribution (``test_start``), % goals over episodes 10 … N.
Other problems: the spec's performance index, averaged over the N greedy episodes.  The
result is printed and written to ``<results>/<variant>/evaluation.json``.

``world`` tests the policy in another fidelity of its simulator (``kinematic`` or ``pymunk``):
the trained variant is generated again from its spec with ``dynamics.world`` switched (the
kinematic world's contact parameters dropped, as pymunk refuses them), and the stored
policy acts on that world's reset, step, rewards and terminal tests.  The spec must still
generate the code that trained the policy (else the policy is refused as stale): ``spec``,
else the copy kept with the results, else the one the generated package records.  That
result goes to ``evaluation_<world>.json``.
"""

from __future__ import annotations

import copy
import re
import sys
from dataclasses import asdict, dataclass
from pathlib import Path
from types import ModuleType, SimpleNamespace
from typing import Any

import numpy as np

from drlspec.errors import UsageError
from drlspec.experiments.metrics import episode_columns
from drlspec.experiments.policies import (
    GreedyAgent,
    PolicyError,
    greedy_episode,
    import_trained_scheme,
    load_policy,
    policy_file,
)
from drlspec.experiments.store import DamagedRun, printable, read_run, write_json
from drlspec.experiments.summary import final_window
from drlspec.experiments.trusted import data_scheme, stored_spec

LABEL = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")
"""A variant name as specs spell it (:data:`drlspec.spec.common.Label`), so never a path."""
TEST_FIRST_EPISODE = 10
"""The thesis's greedy test counts goals from episode 10 on (the original's ``10:end``)."""
DEFAULT_TEST_EPISODES = 1000
"""Greedy episodes of the pushing test (and the default elsewhere)."""


@dataclass(frozen=True)
class Evaluation:
    """What ``evaluation.json`` holds."""

    label: str
    run: int
    """1-based run whose policy was tested."""
    chosen: str
    """``best`` (by ``learning_index``) or ``given``."""
    learning_index: float
    episodes: int
    first_counted: int
    """1-based first episode counted in ``value``."""
    test_start: bool
    """Whether the episodes started from the simulator's greedy-test distribution."""
    seed: int
    index: str
    value: float
    mean_steps: float
    world: str = "kinematic"
    """The simulator fidelity the greedy episodes ran in (``kinematic`` for problems without a simulator)."""

    def text(self) -> str:
        """One line for the terminal."""
        start = "test start" if self.test_start else "training start"
        return (
            f"{self.label}: greedy {self.index} = {self.value:.2f} over episodes {self.first_counted}–{self.episodes} "
            f"({start}, {self.world} world; run {self.run}, {self.chosen}, learning-phase {self.learning_index:.2f}; "
            f"mean {self.mean_steps:.1f} steps)"
        )


def variant_folder(results: Path, variant: str) -> Path:
    """``results/<variant>``, refusing a missing results folder, an unknown variant or one outside ``results``.

    A variant is a spec label (no path separators, no leading dot), and its folder must really be
    inside ``results`` (not a link elsewhere): ``evaluation.json`` is written into it.
    """
    if not results.is_dir():
        raise UsageError(f"{results}: no such results folder; train with `drlspec run SPEC --out {results}`")
    if not LABEL.fullmatch(variant):
        raise UsageError(f"{printable(variant)!r} is not a variant name (letters, digits, _ . + -)")
    folder = results / variant
    if not (folder / "runs").is_dir():
        known = sorted(printable(p.name) for p in results.iterdir() if (p / "runs").is_dir())
        raise UsageError(f"unknown variant {variant!r} in {results}; known: {', '.join(known) or 'none'}")
    if folder.is_symlink() or folder.resolve().parent != results.resolve():
        raise UsageError(f"{folder} links outside the results folder {results}; refused")
    return folder


def run_files(folder: Path) -> list[Path]:
    """The finished run files of a variant folder, in run order."""
    files = sorted(p for p in (folder / "runs").glob("run_*.npz") if not p.name.endswith(".policy.npz"))
    if not files:
        raise UsageError(f"{folder}: no finished runs; train it with `drlspec run`")
    return files


def learning_index(scheme: ModuleType, run_file: Path) -> float:
    """A run's learning-phase index: its performance index averaged over the spec's final window."""
    try:
        returns, steps, _ = read_run(run_file)
    except DamagedRun as err:
        raise UsageError(f"{run_file} is damaged ({err}); train the run again") from None
    with np.load(run_file, allow_pickle=False) as data:
        extra = {name: data[name][None] if name in data.files else None for name in ("outcomes", "terms")}
    columns = episode_columns(scheme, returns[None], steps[None], extra["outcomes"], extra["terms"])
    performance = columns[scheme.EXPERIMENT["performance"]["name"]][0]
    return float(performance[final_window(performance.size, scheme.EXPERIMENT["final_window"])].mean())


def choose_run(
    folder: Path, run: int | None, scheme: ModuleType | None = None, spec: str | None = None
) -> tuple[int, Path, ModuleType, float]:
    """(1-based run, its file, the scheme, its learning-phase index) of ``run`` or of the best run.

    Without ``scheme`` the one that trained the runs is used: from the code cache, else generated
    from ``spec`` or the results' spec copy (:func:`~drlspec.experiments.policies.import_trained_scheme`).
    """
    files = run_files(folder)
    chosen = files if run is None else [file for file in files if file.name == f"run_{run:03d}.npz"]
    if not chosen:
        raise UsageError(f"{folder}: no finished run {run} ({len(files)} runs are stored)")
    if scheme is None:
        policy = load_policy(policy_file(chosen[0]))
        if policy.label != folder.name:
            raise PolicyError(f"{policy.path} holds a policy of {printable(policy.label)!r}, not of {folder.name!r}")
        scheme = import_trained_scheme(policy, spec)
    higher = scheme.EXPERIMENT["performance"]["higher_is_better"]
    scores = [learning_index(scheme, f) for f in chosen]
    best = int(np.argmax(scores) if higher else np.argmin(scores))
    return int(chosen[best].stem.split("_")[1]), chosen[best], scheme, scores[best]


def evaluation_world(scheme: ModuleType) -> tuple[Any, bool]:
    """The scheme's world with the greedy-test start distribution if its simulator has one.

    Returns (world, whether the start is the test one).  The generated env module keeps the
    simulator and its parameters (``simulator``, ``SIMULATOR_PARAMETERS``); a simulator with a
    ``test_start`` parameter gets a reset built with it switched on.  That reset replaces the
    generated one, which for such a simulator (pushing) adds no derived quantities to its draw.
    """
    reset = getattr(scheme.reset, "py_func", scheme.reset)
    env = sys.modules[reset.__module__]
    parameters = getattr(env, "SIMULATOR_PARAMETERS", None)
    if not isinstance(parameters, dict) or "test_start" not in parameters:
        return scheme, False
    test_reset = env.simulator.make_reset({**parameters, "test_start": True})
    names = ("N_STATE", "N_AGENTS", "N_ACTION_DIMS", "step", "rewards", "success", "failure", "tally", "N_TERMS")
    world = SimpleNamespace(**{n: getattr(scheme, n) for n in names if hasattr(scheme, n)}, reset=test_reset)
    return world, True


WORLDS = ("kinematic", "pymunk")
"""The fidelities of the soccer simulators (``dynamics.world``)."""


def scheme_world(scheme: ModuleType) -> str:
    """The fidelity the scheme's environment runs (``kinematic`` without a pymunk simulator)."""
    reset = getattr(scheme.reset, "py_func", scheme.reset)
    simulator = getattr(sys.modules[reset.__module__], "simulator", None)
    return "pymunk" if simulator is not None and "pymunk" in simulator.__name__ else "kinematic"


def trained_spec(scheme: ModuleType, spec: str | None) -> Path:
    """``spec``, or the spec file the scheme's package was generated from (by cwd, then the repository's specs)."""
    package = sys.modules[scheme.__name__.rsplit(".schemes.", 1)[0]]
    recorded = spec or str(getattr(package, "SOURCE", ""))
    repository = Path(__file__).resolve().parents[2]
    for candidate in (Path(recorded), repository / recorded, repository / "specs" / Path(recorded).name):
        if recorded and candidate.is_file():
            return candidate
    raise UsageError(
        f"the spec that trained {package.__name__} ({recorded or 'unknown'}) is not found; pass --spec SPEC"
    )


def world_scheme(scheme: ModuleType, label: str, code: str, world: str, spec: str | None = None) -> ModuleType:
    """Scheme ``label`` generated for ``world`` from the spec that generated ``scheme`` (whose code is ``code``)."""
    from drlspec.experiments.package import code_fingerprint
    from drlspec.resolved.simulators import SIMULATORS
    from drlspec.spec.loader import load_yaml_file

    if world not in WORLDS:
        raise UsageError(f"unknown world {world!r}; known: {', '.join(WORLDS)}")
    if world == scheme_world(scheme):
        return scheme
    path = trained_spec(scheme, spec)
    document = load_yaml_file(str(path))
    if code_fingerprint(data_scheme(document.data, document, label)) != code:
        raise UsageError(f"{path} no longer generates the code that trained {label}; pass the spec it was trained with")
    data = copy.deepcopy(document.data)
    dynamics = data.get("dynamics", {})
    if dynamics.get("kind") != "simulator" or dynamics.get("name") not in SIMULATORS:
        raise UsageError(f"{label} runs no built-in simulator, so it has no {world} world")
    dynamics["world"] = world
    if world != "kinematic":
        for name in SIMULATORS[dynamics["name"]].kinematic_only:
            dynamics.get("parameters", {}).pop(name, None)
    return data_scheme(data, document, label)


def evaluate(
    results: Path,
    variant: str,
    *,
    episodes: int | None = None,
    run: int | None = None,
    seed: int = 0,
    world: str | None = None,
    spec: str | None = None,
) -> Evaluation:
    """Run the greedy test of ``variant``'s run ``run`` (default: the best run) in ``world`` and store it."""
    folder = variant_folder(results, variant)
    number, file, scheme, learning = choose_run(folder, run, spec=spec)
    policy = load_policy(policy_file(file))
    agent = GreedyAgent(scheme, policy)
    trained_world = scheme_world(scheme)
    given = spec or stored_spec(policy.path)
    tested = scheme if world is None else world_scheme(scheme, policy.label, policy.code, world, given)
    world_name = scheme_world(tested)
    played_in, test_start = evaluation_world(tested)
    n = episodes or DEFAULT_TEST_EPISODES
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    played = [greedy_episode(played_in, agent, rng) for _ in range(n)]
    returns = np.stack([e.returns for e in played])[None]
    steps = np.array([e.steps for e in played], np.int64)[None]
    outcomes = np.array([e.outcome for e in played], np.int64)[None]
    terms = np.stack([e.terms for e in played])[None]
    name = scheme.EXPERIMENT["performance"]["name"]
    values = episode_columns(scheme, returns, steps, outcomes, terms)[name][0]
    first = TEST_FIRST_EPISODE if test_start and n >= TEST_FIRST_EPISODE else 1
    evaluation = Evaluation(
        label=policy.label,
        run=number,
        chosen="given" if run is not None else "best",
        learning_index=learning,
        episodes=n,
        first_counted=first,
        test_start=test_start,
        seed=seed,
        index=name,
        value=float(values[first - 1 :].mean()),
        mean_steps=float(steps.mean()),
        world=world_name,
    )
    stored = "evaluation.json" if world_name == trained_world else f"evaluation_{world_name}.json"
    write_json(folder / stored, asdict(evaluation))
    return evaluation


__all__ = [
    "WORLDS",
    "Evaluation",
    "PolicyError",
    "choose_run",
    "evaluate",
    "evaluation_world",
    "variant_folder",
    "world_scheme",
]
