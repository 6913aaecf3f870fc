"""Every field of the spec models is consumed or refused, and the table below says which.

``COVERAGE`` maps each field path (``*`` a mapping key, ``[]`` a list item, ``<kind>`` the
member of a tagged union) to what consumes it:

- ``codegen``: rendered into the generated package (environment or scheme module);
- ``experiment``: read from the generated ``EXPERIMENT`` by the runner and the summary;
- ``validator``: used only by validation, with the rule that reads it and why that is enough;
- ``doc``: documentation, shown where stated or kept for the reader; no behaviour;
- ``refused``: the runtime does not implement it; the named rule says so where it is written
  (and ``drlspec run`` refuses the scheme before training);
- ``tag``: the ``kind`` of a tagged union (which member the rest of the mapping is).

A new model field without an entry fails :func:`test_table_covers_exactly_the_model_fields`;
the mutation tests prove, for a sample of entries, that changing the field changes the
generated code (or the findings) as the table claims.
"""

from __future__ import annotations

import types
import typing
from pathlib import Path
from typing import Any

import pytest
import yaml
from pydantic import BaseModel

from drlspec.codegen.render import build_package
from drlspec.spec.build import SourceMap, build_spec
from drlspec.spec.learning import Model
from drlspec.spec.models import Spec
from drlspec.validate import RULES, check

ROOT = Path(__file__).resolve().parents[2]

_DOC = "doc: documentation for the reader; no behaviour"

COVERAGE: dict[str, str] = {
    "drlspec": "validator: schema (the format version; only 1 exists)",
    "problem.name": "codegen: package name (render.build_package)",
    "problem.title": "codegen: module docstrings and README title",
    "problem.description": "codegen: env.py docstring",
    "problem.source": "doc: explain prints it",
    "problem.time_step": "codegen: max_steps = max_time / time_step (problem-episode-limit checks they agree); "
    "a simulator's SIMULATOR_PARAMETERS['time_step']",
    "problem.max_steps": "codegen: MAX_STEPS and RunConfig.max_steps",
    "problem.max_time": "codegen: max_steps when max_steps is not given",
    "problem.reset.*": "codegen: env reset()",
    "problem.accept_reset": "codegen: env reset() redraw loop",
    "problem.terminal.success": "codegen: env success()",
    "problem.terminal.failure": "codegen: env failure()",
    "parameters.*": "codegen: module constants used by the expressions",
    "state.*.range": "codegen: feature grids and observation bounds (not clipped)",
    "state.*.unit": "doc: explain's state table",
    "state.*.observable": "codegen: the joint state vector and each agent's state_idx",
    "state.*.description": _DOC,
    "derived.*.expr": "codegen: env step()/reset() compute it",
    "derived.*.range": "codegen: feature grids and observation bounds (not clipped)",
    "derived.*.unit": _DOC,
    "derived.*.observable": "codegen: the joint state vector",
    "derived.*.description": _DOC,
    "dynamics<equations>.kind": "tag: selects the dynamics",
    "dynamics<equations>.update[].*": "codegen: env step()",
    "dynamics<kinematic_chain>.kind": "tag: selects the dynamics",
    "dynamics<kinematic_chain>.joints[].variable": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.joints[].type": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.joints[].theta": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.joints[].d": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.joints[].a": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.joints[].alpha": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.base": "codegen: forward kinematics (casadi)",
    "dynamics<kinematic_chain>.actuation.*": "codegen: env step() joint increments",
    "dynamics<kinematic_chain>.tool": "codegen: names of the tool outputs in the vector",
    "dynamics<simulator>.kind": "tag: selects the dynamics",
    "dynamics<simulator>.name": "codegen: env imports the simulator",
    "dynamics<simulator>.parameters.*": "codegen: SIMULATOR_PARAMETERS (validated by dynamics-builtin)",
    "dynamics<simulator>.world": "codegen: env imports the kinematic or the pymunk world",
    "actions.parallel": "validator: prop1-parallel-actions (Proposition 1)",
    "actions.dimensions.*<discrete>.kind": "tag: selects the dimension",
    "actions.dimensions.*<discrete>.values[]": "codegen: action tables",
    "actions.dimensions.*<discrete>.labels[]": _DOC,
    "actions.dimensions.*<discrete>.unit": "doc: explain's action table",
    "actions.dimensions.*<discrete>.description": _DOC,
    "actions.dimensions.*<continuous>.kind": "tag: selects the dimension",
    "actions.dimensions.*<continuous>.range": "codegen: action tables (discretized)",
    "actions.dimensions.*<continuous>.step": "codegen: action tables (discretized)",
    "actions.dimensions.*<continuous>.unit": "doc: explain's action table",
    "actions.dimensions.*<continuous>.description": _DOC,
    "actions.exclusive.*.*.*": "codegen: the action table of an agent with actions: <set>",
    "goals.common": "validator: prop2-full-decentralization, goals-imply-common (stage 4.2 analysis)",
    "goals.individual.*": "validator: prop2-full-decentralization, goals-imply-common (stage 4.2 analysis)",
    "rewards.global": "codegen: rewards() of agents with reward: global; joint_reward()",
    "rewards.individual.*": "codegen: rewards() of agents with reward: individual",
    "agents.*.controls[]": "codegen: each learner's controls and action table",
    "agents.*.actions": "codegen: the learner's action table (product or an exclusive set)",
    "agents.*.state": "codegen: the learner's state_idx (joint)",
    "agents.*.state[]": "codegen: the learner's state_idx",
    "agents.*.reward": "codegen: which reward rewards() writes for the learner",
    "agents.*.goal": "validator: prop2-full-decentralization (which goal the agent's state must serve)",
    "agents.*.model.*": "codegen: per-agent model overrides (run-level keys: model-run-level)",
    "agents.*.description": _DOC,
    "model.*": "codegen: the shared stage-4.5 model (fields below)",
    "model.algorithm": "codegen: sarsa / sarsa_lambda (learning-algorithm), fuzzy_q (FuzzyQConfig; its "
    "softmax, random ties, other traces, coordination refused: runtime-unsupported); q_learning refused: "
    "runtime-unsupported",
    "model.features<rbf>.kind": "tag: selects the features",
    "model.features<rbf>.cores.*": "codegen: RBFGrid",
    "model.features<rbf>.cores.*.centres[]": "codegen: RBFGrid",
    "model.features<rbf>.cores.*.widths": "codegen: RBFGrid",
    "model.features<rbf>.cores.*.widths[]": "codegen: RBFGrid",
    "model.features<rbf>.width": "codegen: RBFGrid of evenly spaced axes (learning-algorithm)",
    "model.features<rbf>.cutoff": "codegen: RunConfig.rbf_cutoff (run-level: model-run-level)",
    "model.features<tabular>.kind": "tag: selects the features",
    "model.features<tabular>.cells.*": "codegen: TabularGrid",
    "model.exploration<epsilon_greedy>.kind": "tag: selects the exploration",
    "model.exploration<epsilon_greedy>.epsilon": "codegen: Exploration schedule",
    "model.exploration<epsilon_greedy>.decay.kind": "codegen: Exploration schedule",
    "model.exploration<epsilon_greedy>.decay.rate": "codegen: Exploration schedule",
    "model.exploration<epsilon_greedy>.ties": "codegen: Exploration ties",
    "model.exploration<epsilon_greedy>.synchronized": "codegen: RunConfig.sync_exploration (run-level)",
    "model.exploration<epsilon_greedy>.first_action.*": "codegen: Exploration.fixed_first (an action of the agent: "
    "learning-rules-agents)",
    "model.exploration<greedy>.kind": "tag: selects the exploration",
    "model.exploration<greedy>.ties": "codegen: Exploration ties",
    "model.exploration<greedy>.synchronized": "codegen: RunConfig.sync_exploration (run-level)",
    "model.exploration<softmax>.kind": "tag: selects the exploration",
    "model.exploration<softmax>.temperature": "codegen: Exploration schedule",
    "model.exploration<softmax>.offset": "codegen: Exploration offset (plain, max_normalized and lenient forms)",
    "model.exploration<softmax>.form": "codegen: Exploration form (lenient needs lenient coordination: "
    "learning-algorithm)",
    "model.exploration<softmax>.decay.kind": "codegen: Exploration schedule",
    "model.exploration<softmax>.decay.rate": "codegen: Exploration schedule",
    "model.exploration<softmax>.synchronized": "codegen: RunConfig.sync_exploration (run-level)",
    "model.exploration<softmax>.first_action_epsilon.kind": "refused: runtime-unsupported",
    "model.exploration<softmax>.first_action_epsilon.rate": "refused: runtime-unsupported",
    "model.learning.alpha": "codegen: LearnerConfig.alpha",
    "model.learning.gamma": "codegen: LearnerConfig.gamma",
    "model.learning.lambda": "codegen: LearnerConfig.lam (sarsa refuses λ ≠ 0: learning-algorithm)",
    "model.learning.traces": "codegen: LearnerConfig.trace (learning-algorithm)",
    "model.learning.trace_update": "codegen: LearnerConfig.trace_update",
    "model.learning.q_init": "codegen: LearnerConfig.q_init",
    "model.learning.update_gate.when": "codegen: the scheme's update_gate() (learning-rules-conditions)",
    "model.learning.update_gate.on_terminal": "codegen: the scheme's update_gate()",
    "model.learning.alpha_ramp.start": "codegen: LearnerConfig.ramp_start",
    "model.learning.alpha_ramp.keep": "codegen: LearnerConfig.ramp_keep",
    "model.learning.bootstrap_terminal": "refused: runtime-unsupported (false is not implemented)",
    "model.coordination<none>.kind": "tag: selects the coordination",
    "model.coordination<lenient>.kind": "codegen: Coordination kind (run-level: model-run-level)",
    "model.coordination<lenient>.kappa": "codegen: Coordination.lenient_k",
    "model.coordination<lenient>.beta": "codegen: Coordination.lenient_beta",
    "model.coordination<lenient>.test": "codegen: Coordination.lenient_test",
    "model.coordination<lenient>.trace_on_reject": "codegen: Coordination.lenient_trace_on_reject",
    "model.coordination<lenient>.accept_all_negative": "codegen: Coordination.lenient_accept_all_negative",
    "model.coordination<cadec|cainc>.kind": "codegen: Coordination kind (run-level: model-run-level)",
    "model.coordination<cadec|cainc>.bias": "codegen: Coordination.ca_bias",
    "model.coordination<cadec|cainc>.probability_of": "codegen: Coordination.ca_prob",
    "model.coordination<cadec|cainc>.temperature": "codegen: Coordination.ca_temperature",
    "model.coordination<cadec|cainc>.offset": "codegen: Coordination.ca_offset",
    "model.coordination<cadec|cainc>.clip": "codegen: Coordination.ca_clip_lo/hi",
    "model.coordination<cadec|cainc>.lag": "codegen: Coordination.ca_lag",
    "model.coordination<cadec|cainc>.initial": "codegen: Coordination.ca_start",
    "model.transfer<none>.kind": "tag: selects the transfer",
    "model.transfer<cosh|neash>.kind": "codegen: RunConfig.action_source and TransferConfig.kind",
    "model.transfer<cosh|neash>.source<expression>.kind": "tag: selects the source",
    "model.transfer<cosh|neash>.source<expression>.actions.*": "codegen: the scheme's source() (casadi → njit)",
    "model.transfer<cosh|neash>.source<linear>.kind": "tag: selects the source",
    "model.transfer<cosh|neash>.source<linear>.inputs[]": "codegen: the scheme's source() (casadi → njit)",
    "model.transfer<cosh|neash>.source<linear>.gains.*[]": "codegen: the scheme's source() (casadi → njit)",
    "model.transfer<cosh|neash>.source<linear>.offset.*": "codegen: the scheme's source() (casadi → njit)",
    "model.transfer<cosh|neash>.source<policy>.kind": "tag: selects the source",
    "model.transfer<cosh|neash>.source<policy>.path": "codegen: SavedPolicySource(path, file digest) in TransferConfig "
    "(transfer-source: the file must exist)",
    "model.transfer<cosh|neash>.probability": "codegen: TransferConfig.schedule x0 (p0)",
    "model.transfer<cosh|neash>.decay.kind": "codegen: TransferConfig.schedule",
    "model.transfer<cosh|neash>.decay.rate": "codegen: TransferConfig.schedule",
    "model.transfer<cosh|neash>.noise_scale": "codegen: TransferConfig.noise_scale (NeASh's ϱ)",
    "model.transfer<cosh|neash>.noise": "codegen: TransferConfig.noise",
    "model.transfer<cosh|neash>.synchronized": "codegen: TransferConfig.synchronized",
    "model.transfer<cosh|neash>.clip_inputs": "codegen: input clipping in the scheme's source()",
    "model.transfer<cosh|neash>.space": "codegen: RunConfig.action_source neash_index and TransferConfig.space "
    "(transfer-space: NeASh only, one dimension per agent)",
    "model.transfer<cosh|neash>.index_noise.source": "codegen: TransferConfig.index_steps[0]",
    "model.transfer<cosh|neash>.index_noise.target": "codegen: TransferConfig.index_steps[1]",
    "model.transfer<cosh|neash>.index_noise.epsilon": "codegen: TransferConfig.epsilon x0",
    "model.transfer<cosh|neash>.index_noise.epsilon_decay.kind": "codegen: TransferConfig.epsilon",
    "model.transfer<cosh|neash>.index_noise.epsilon_decay.rate": "codegen: TransferConfig.epsilon",
    "model.transfer<cosh|neash>.index_noise.ties": "codegen: TransferConfig.index_ties",
    "experiment.runs": "experiment: runner (runs per scheme)",
    "experiment.episodes": "experiment: runner (episodes per run)",
    "experiment.seed": "experiment: runner (SeedSequence root)",
    "experiment.performance.kind": "experiment: metrics.episode_columns (a simulator index must be one the "
    "simulator computes, success_rate needs a success test: experiment-performance)",
    "experiment.performance.name": "experiment: CSV column and plot axis (default: the kind)",
    "experiment.performance.aggregate": "experiment: metrics.episode_columns (global needs global rewards: "
    "experiment-performance)",
    "experiment.performance.higher_is_better": "experiment: summary (solved runs, threshold crossings)",
    "experiment.performance.threshold": "experiment: summary (solved runs, threshold crossings)",
    "experiment.final_window": "experiment: summary final window",
    "experiment.performance.curve_window": "experiment: metrics.run_curves (plots and threshold measures)",
    "experiment.performance.threshold_strict": "experiment: summary threshold measures (> instead of ≥)",
    "experiment.performance.threshold_count": "experiment: summary time to threshold of the mean curve",
    "experiment.early_abort.after": "codegen: RunConfig.early_abort_after",
    "experiment.early_abort.unless": "codegen: the scheme's abort_unless() (learning-rules-conditions)",
    "experiment.early_abort.steps": "codegen: RunConfig.early_abort_steps",
    "experiment.run_step_budget": "codegen: RunConfig.run_step_budget",
    "variants.*.description": "codegen: scheme module docstring",
    "variants.*.scheme": "codegen: centralize() derives the CRL agent (prop1-decentralized-scheme)",
    "variants.*.joint_actions": "codegen: the central agent's action table (prop1-decentralized-scheme)",
    "variants.*.reference.table": _DOC,
    "variants.*.reference.value": "codegen: REFERENCE (report's thesis column)",
    "variants.*.reference.note": _DOC,
    "variants.*.overrides.*": (
        "codegen: the variant's spec (deep merge); keys no variant honours (nested variants, a centralized "
        "variant's agents and individual goals and rewards) are refused by the loader (variant-overrides)"
    ),
}


def _members(annotation: Any) -> list[Any]:
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _members(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        return [member for arg in typing.get_args(annotation) for member in _members(arg)]
    return [] if annotation is type(None) else [annotation]


def field_paths(model: type[BaseModel], prefix: str = "") -> set[str]:
    """Every leaf field path of ``model``, recursively."""
    paths: set[str] = set()
    for name, field in model.model_fields.items():
        key = field.alias or name
        paths |= _annotation_paths(field.annotation, f"{prefix}.{key}" if prefix else key)
    return paths


def _annotation_paths(annotation: Any, path: str) -> set[str]:
    members = _members(annotation)
    models = [m for m in members if isinstance(m, type) and issubclass(m, BaseModel)]
    paths: set[str] = set()
    for member in members:
        if member in models:
            continue
        origin = typing.get_origin(member)
        if origin is dict:
            paths |= _annotation_paths(typing.get_args(member)[1], f"{path}.*")
        elif origin is list:
            paths |= _annotation_paths(typing.get_args(member)[0], f"{path}[]")
        else:
            paths.add(path)
    for model in models:
        kind = model.model_fields.get("kind")
        tags = "|".join(typing.get_args(kind.annotation)) if kind is not None and len(models) > 1 else ""
        paths |= field_paths(model, f"{path}<{tags}>" if tags else path)
    return paths


def test_table_covers_exactly_the_model_fields() -> None:
    fields = field_paths(Spec) | field_paths(Model, "model")
    assert sorted(fields - set(COVERAGE)) == [], "new fields need an entry in COVERAGE"
    assert sorted(set(COVERAGE) - fields) == [], "COVERAGE lists fields the models no longer have"


def test_named_rules_exist() -> None:
    ids = {rule.id for rule in RULES} | {"schema"}
    for path, where in COVERAGE.items():
        kind = where.split(":")[0]
        assert kind in {"codegen", "experiment", "validator", "doc", "refused", "tag"}, path
        if kind == "refused":
            assert where.split(":")[1].split()[0] in ids, path
    for named in ("model-run-level", "learning-algorithm", "experiment-performance", "prop1-decentralized-scheme"):
        assert named in ids


def _spec(name: str) -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / name).read_text(encoding="utf-8"))


def _code(data: dict[str, Any], variant: str | None) -> str:
    base = build_spec(data, SourceMap("spec.yaml", {}, {}))
    files = build_package(base, variant).files
    return "\n".join(files[name] for name in sorted(files))


def _rules(data: dict[str, Any], variant: str | None) -> set[tuple[str, str]]:
    loaded = build_spec(data, SourceMap("spec.yaml", {}, {}), variant)
    return {(f.rule, f.severity) for f in check(loaded)}


def _set(data: dict[str, Any], path: tuple[Any, ...], value: Any) -> None:
    node = data
    for part in path[:-1]:
        node = node.setdefault(part, {}) if isinstance(node, dict) else node[part]
    node[path[-1]] = value


NEASH = ("variants", "DRL+NeASh", "overrides", "model", "transfer")
INDEX_NOISE = ("variants", "DRL+Transfer", "overrides", "model", "transfer", "index_noise")
INDEX_CHANGES = [("source", 3), ("target", 0.5), ("epsilon", 0.8), ("ties", "random")]
TRANSFER_CHANGES = [
    ("noise", "triangular"),
    ("noise_scale", 7.5),
    ("synchronized", False),
    ("probability", 0.7),
    ("clip_inputs", False),
]
# (table entry, spec, variant, where in the data, new value)
CONSUMED = [
    ("model.learning.q_init", "mountain_car_3d.yaml", "DRL-ObsF-Ind", ("model", "learning", "q_init"), 5.0),
    ("model.learning.alpha", "scara_rtg.yaml", "DRL-Ind", ("model", "learning", "alpha"), 0.123),
    ("model.learning.gamma", "scara_rtg.yaml", "DRL-Ind", ("model", "learning", "gamma"), 0.9),
    ("model.learning.trace_update", "mountain_car_3d.yaml", None, ("model", "learning", "trace_update"), "single"),
    ("model.features<rbf>.cutoff", "mountain_car_3d.yaml", None, ("model", "features", "cutoff"), 3.0),
    ("model.features<rbf>.cores.*", "mountain_car_3d.yaml", None, ("model", "features", "cores", "x"), 7),
    ("model.features<tabular>.cells.*", "scara_rtg.yaml", "DRL-Ind", ("model", "features", "cells", "sign_x"), 5),
    (
        "model.exploration<epsilon_greedy>.epsilon",
        "scara_rtg.yaml",
        "DRL-Ind",
        ("model", "exploration", "epsilon"),
        0.3,
    ),
    ("model.exploration<epsilon_greedy>.ties", "scara_rtg.yaml", "DRL-Ind", ("model", "exploration", "ties"), "random"),
    (
        "model.exploration<epsilon_greedy>.synchronized",
        "scara_rtg.yaml",
        "DRL-Ind",
        ("model", "exploration", "synchronized"),
        True,
    ),
    ("model.exploration<softmax>.offset", "ball_pushing.yaml", "DRL-Ind", ("model", "exploration", "offset"), 0.25),
    (
        "model.exploration<softmax>.form",
        "ball_pushing.yaml",
        "DRL-Ind",
        ("model", "exploration", "form"),
        "max_normalized",
    ),
    (
        "model.coordination<lenient>.accept_all_negative",
        "mountain_car_3d.yaml",
        "DRL-ObsF-Lenient",
        ("variants", "DRL-ObsF-Lenient", "overrides", "model", "coordination", "accept_all_negative"),
        True,
    ),
    (
        "model.coordination<cadec|cainc>.lag",
        "mountain_car_3d.yaml",
        "DRL-ObsF-CAdec",
        ("variants", "DRL-ObsF-CAdec", "overrides", "model", "coordination", "lag"),
        2,
    ),
    ("problem.max_steps", "scara_rtg.yaml", "DRL-Ind", ("problem", "max_steps"), 300),
    *(
        (f"model.transfer<cosh|neash>.{key}", "dribbling.yaml", "DRL+NeASh", (*NEASH, key), value)
        for key, value in TRANSFER_CHANGES
    ),
    *(
        (f"model.transfer<cosh|neash>.index_noise.{key}", "dribbling.yaml", "DRL+Transfer", (*INDEX_NOISE, key), value)
        for key, value in INDEX_CHANGES
    ),
    (
        "model.transfer<cosh|neash>.index_noise.epsilon_decay.rate",
        "dribbling.yaml",
        "DRL+Transfer",
        (*INDEX_NOISE, "epsilon_decay", "rate"),
        5,
    ),
    (
        "model.transfer<cosh|neash>.kind",
        "dribbling.yaml",
        "DRL+CoSh",
        ("variants", "DRL+CoSh", "overrides", "model", "transfer", "kind"),
        "neash",
    ),
    ("problem.reset.*", "mountain_car_3d.yaml", None, ("problem", "reset", "x"), "-0.5"),
    ("parameters.*", "mountain_car_3d.yaml", None, ("parameters", "power"), 0.002),
    ("state.*.range", "mountain_car_3d.yaml", None, ("state", "x", "range"), [-1.3, 0.6]),
    ("state.*.observable", "mountain_car_3d.yaml", None, ("state", "y_dot", "observable"), False),
    ("agents.*.reward", "mountain_car_3d.yaml", "DRL-ObsF-Ind", ("agents", "agent_x", "reward"), "global"),
    ("agents.*.model.*", "scara_rtg.yaml", "DRL-Ind", ("agents", "agent_1", "model"), {"learning": {"alpha": 0.7}}),
    ("experiment.performance.name", "scara_rtg.yaml", "DRL-Ind", ("experiment", "performance", "name"), "steps to go"),
    ("experiment.run_step_budget", "scara_rtg.yaml", "DRL-Ind", ("experiment", "run_step_budget"), 1000),
    ("experiment.early_abort.after", "inwalk_kicking.yaml", "DRL-Ind", ("experiment", "early_abort", "after"), 0.25),
    ("experiment.early_abort.steps", "inwalk_kicking.yaml", "DRL-Ind", ("experiment", "early_abort", "steps"), 3),
    (
        "experiment.early_abort.unless",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("experiment", "early_abort", "unless"),
        "goal > 0",
    ),
    (
        "model.learning.update_gate.when",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("model", "learning", "update_gate", "when"),
        "goal > 0",
    ),
    (
        "model.learning.update_gate.on_terminal",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("model", "learning", "update_gate", "on_terminal"),
        False,
    ),
    (
        "model.learning.alpha_ramp.start",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("model", "learning", "alpha_ramp", "start"),
        0.5,
    ),
    (
        "model.learning.alpha_ramp.keep",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("model", "learning", "alpha_ramp", "keep"),
        0.25,
    ),
    (
        "model.exploration<epsilon_greedy>.first_action.*",
        "inwalk_kicking.yaml",
        "DRL-Ind",
        ("model", "exploration", "first_action", "v_x"),
        8,
    ),
    ("variants.*.reference.value", "scara_rtg.yaml", "DRL-Ind", ("variants", "DRL-Ind", "reference", "value"), 1.5),
    ("dynamics<kinematic_chain>.base", "scara_rtg.yaml", "DRL-Ind", ("dynamics", "base"), [0, 0, 5]),
    (
        "model.algorithm",
        "ball_pushing.yaml",
        "DRL-Ind",
        ("agents", "agent_v", "model"),
        {"algorithm": "fuzzy_q", "exploration": {"kind": "greedy", "ties": "first"}},
    ),
]


@pytest.mark.parametrize(("entry", "spec", "variant", "path", "value"), CONSUMED, ids=[c[0] for c in CONSUMED])
def test_consumed_fields_change_the_generated_code(
    entry: str, spec: str, variant: str | None, path: tuple[Any, ...], value: Any
) -> None:
    assert COVERAGE[entry].startswith(("codegen", "experiment"))
    data = _spec(spec)
    before = _code(data, variant)
    _set(data, path, value)
    assert _code(data, variant) != before


# (table entry, spec, variant, where in the data, new value, rule that must now speak)
REFUSED = [
    (
        "model.learning.bootstrap_terminal",
        "mountain_car_3d.yaml",
        None,
        ("model", "learning", "bootstrap_terminal"),
        False,
        "runtime-unsupported",
    ),
    (
        "model.transfer<cosh|neash>.source<policy>.path",
        "mountain_car_3d.yaml",
        None,
        ("model", "transfer"),
        {"kind": "cosh", "source": {"kind": "policy", "path": "runs/run_001.policy.npz"}},
        "transfer-source",
    ),
    ("model.algorithm", "mountain_car_3d.yaml", None, ("model", "algorithm"), "q_learning", "runtime-unsupported"),
    ("model.learning.lambda", "scara_rtg.yaml", None, ("model", "learning", "lambda"), 0.5, "learning-algorithm"),
    (
        "experiment.performance.kind",
        "mountain_car_3d.yaml",
        None,
        ("experiment", "performance", "kind"),
        "simulator",
        "experiment-performance",
    ),
    (
        "agents.*.model.*",
        "mountain_car_3d.yaml",
        None,
        ("agents", "agent_x", "model"),
        {"coordination": {"kind": "lenient", "kappa": 1, "beta": 0.5}},
        "model-run-level",
    ),
]


@pytest.mark.parametrize(("entry", "spec", "variant", "path", "value", "rule_id"), REFUSED, ids=[r[0] for r in REFUSED])
def test_refused_fields_are_reported(
    entry: str, spec: str, variant: str | None, path: tuple[Any, ...], value: Any, rule_id: str
) -> None:
    assert rule_id in COVERAGE[entry]
    data = _spec(spec)
    assert not {r for r, _ in _rules(data, variant)} & {rule_id}
    _set(data, path, value)
    assert rule_id in {r for r, _ in _rules(data, variant)}


def test_validator_only_fields_change_the_findings() -> None:
    data = _spec("mountain_car_3d.yaml")
    before = _rules(data, None)
    data["actions"]["parallel"] = False
    assert ("prop1-parallel-actions", "error") in _rules(data, None) - before
    data = _spec("mountain_car_3d.yaml")
    data["goals"]["individual"]["agent_y"] = "x >= goal_position"
    assert ("goals-imply-common", "warning") in _rules(data, None)
