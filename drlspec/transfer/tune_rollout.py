"""``drlspec tune-source --method rollouts``: a linear source's gains from an NLP over short rollouts (casadi, IPOPT).

No saved policy is needed.  K start states are drawn (seeded) from episodes of the shipped source
itself in the variant's compiled world; from each, the source drives the smooth symbolic world of
:mod:`drlspec.transfer.smooth_dribbling` for H steps.  The decision variables are the source's gains
(one per input and action dimension) and, where the source declares one, its offset; the source
inside the NLP is the spec's linear controller relaxed as :mod:`drlspec.transfer.tune_controller`
says (smooth clipping, continuous velocities instead of the snap to the agents' action grid).

The objective is a smooth surrogate of the spec's fitness F = (100 − %SFmax + %TFS)/2 (lower is
better; docs/code-facts.md §6.5) over each short rollout:

* %SFmax, the robot's mean forward speed as % of the gait's full scale, becomes
  ``100·(x_H − x_0)/(H·Ts·100 mm/s)`` — progress of the robot along x over the window (the
  success-only gating of %SFmax has no meaning over a few steps and is dropped);
* %TFS, the % of steps whose ground truth leaves the fault thresholds (ρ > ρ_th or |γ| > γ_th or
  |φ| > φ_th, the simulator's ``fault_thresholds``), becomes ``100·mean_t(1 − Π_j(1 − σ_j))`` with
  ``σ_j = sigmoid((x_j − th_j)/w_j)`` (a smooth "any threshold exceeded"), ``w = (Surrogate.rho_width,
  Surrogate.angle_width)``.

So the NLP asks for what the index rewards: keep ρ small and γ, φ near zero while the robot moves
forward.  Gains stay within a box around the shipped ones (``±3·max(|K|, 1)``; offsets within half
the dimension's range) and a tiny proximal term keeps flat directions at the shipped values.
"""

from __future__ import annotations

import importlib
import time
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

import casadi
import numpy as np

from drlspec.errors import UsageError
from drlspec.runtime.results import run_seed
from drlspec.spec.build import LoadedSpec
from drlspec.spec.problem import SimulatorDynamics
from drlspec.transfer.smooth_dribbling import OBSERVED, WORLD_STATE, Relaxation, smooth_abs, step_function
from drlspec.transfer.tune import FittedDimension, linear_sources
from drlspec.transfer.tune_controller import SUPPORTED, LinearController, input_kind


@dataclass(frozen=True)
class Surrogate:
    """Widths of the smooth fault indicator (see the module docstring)."""

    rho_width: float = 20.0
    """mm"""
    angle_width: float = 1.5
    """degrees"""


@dataclass(frozen=True)
class RolloutSettings:
    """The NLP's size and solver budget."""

    horizon: int = 25
    """H: steps per rollout."""
    starts: int = 48
    """K: start states."""
    start_episodes: int = 4
    """Episodes of the shipped source the start states are drawn from."""
    max_iterations: int = 400
    """IPOPT's iteration limit."""
    relaxation: Relaxation = field(default_factory=Relaxation)
    surrogate: Surrogate = field(default_factory=Surrogate)


@dataclass(frozen=True)
class RolloutFit:
    """The NLP's outcome."""

    fitted: list[FittedDimension]
    starts: int
    """K: the start states drawn."""
    surrogate_before: float
    surrogate_after: float
    """The surrogate F (mean over the K rollouts) at the shipped and at the fitted gains."""
    status: str
    iterations: int
    seconds: float


def check_supported(loaded: LoadedSpec) -> None:
    """Refuse a problem, world or source input the smooth world does not model (a usage error)."""
    dynamics = loaded.spec.dynamics
    if not isinstance(dynamics, SimulatorDynamics) or dynamics.name != "biped_dribbling":
        raise UsageError(f"{loaded.variant}: {SUPPORTED}; this spec's world is not biped_dribbling")
    if dynamics.world != "kinematic":
        raise UsageError(f"{loaded.variant}: {SUPPORTED}; this variant runs the {dynamics.world} world")
    for _, source in linear_sources(loaded).values():
        for name in source.inputs:
            input_kind(loaded, name)


def env_module(scheme: ModuleType) -> ModuleType:
    """The generated env module a scheme module imports its world from."""
    return importlib.import_module(scheme.__name__.rsplit(".schemes.", 1)[0] + ".env")


def snap(v: np.ndarray, grids: list[np.ndarray]) -> np.ndarray:
    """Each velocity to its dimension's nearest action (ties to the larger one, as the original rounds)."""
    out = np.empty_like(v)
    for j, values in enumerate(grids):
        middles = (values[1:] + values[:-1]) / 2.0
        out[j] = values[np.searchsorted(middles, v[j], side="right")]
    return out


def start_states(scheme: ModuleType, loaded: LoadedSpec, settings: RolloutSettings, seed: int) -> np.ndarray:
    """K states (rows of the scheme's state vector) drawn from episodes of the shipped source in the compiled world.

    Seeded as drlspec seeds runs (label ``<variant>/tune-source``): one stream for the episodes, one for the picks.
    """
    world_seed, pick_seed = run_seed(seed, f"{scheme.LABEL}/tune-source", 0).spawn(2)
    rng = np.random.Generator(np.random.PCG64(world_seed))
    grids = [np.array(d.discrete_values()) for d in loaded.spec.actions.dimensions.values()]
    visited = []
    s, s_next, v = np.zeros(int(scheme.N_STATE)), np.zeros(int(scheme.N_STATE)), np.zeros(int(scheme.N_ACTION_DIMS))
    for _ in range(settings.start_episodes):
        scheme.reset(s, rng)
        for _ in range(int(scheme.RUN.max_steps)):
            visited.append(s.copy())
            scheme.RUN.transfer.source(s, v)
            scheme.step(s, snap(v, grids), rng, s_next)
            s[:] = s_next
            if scheme.success(s) or scheme.failure(s):
                break
    picks = np.random.Generator(np.random.PCG64(pick_seed))
    rows = picks.choice(len(visited), size=min(settings.starts, len(visited)), replace=False)
    return np.array([visited[i] for i in np.sort(rows)])


def rollout_cost(controller: LinearController, parameters: dict[str, Any], settings: RolloutSettings) -> Any:
    """``casadi.Function`` (θ, z0, o0) → surrogate F of one H-step rollout from world state z0 observing o0."""
    step = step_function(parameters, settings.relaxation)
    rho_th, gamma_th, phi_th = (float(t) for t in parameters["fault_thresholds"])
    dt = float(parameters["time_step"])
    w = settings.surrogate
    theta = casadi.SX.sym("theta", controller.size)
    z0, o0 = casadi.SX.sym("z0", len(WORLD_STATE)), casadi.SX.sym("o0", len(OBSERVED))
    z, o, faults = z0, o0, 0
    for _ in range(settings.horizon):
        z, o = step(z, controller.request(theta, o))
        inside = (
            (1 - _sigmoid((o[0] - rho_th) / w.rho_width))
            * (1 - _sigmoid((smooth_abs(o[1], settings.relaxation.angle) - gamma_th) / w.angle_width))
            * (1 - _sigmoid((smooth_abs(o[2], settings.relaxation.angle) - phi_th) / w.angle_width))
        )
        faults = faults + (1 - inside)
    x = WORLD_STATE.index("robot_x")
    speed_pct = 100.0 * (z[x] - z0[x]) / (settings.horizon * dt * 100.0)
    fault_pct = 100.0 * faults / settings.horizon
    return casadi.Function("rollout_cost", [theta, z0, o0], [(100.0 - speed_pct + fault_pct) / 2.0])


def _sigmoid(x: Any) -> Any:
    return 1.0 / (1.0 + casadi.exp(-x))


def fit_rollouts(scheme: ModuleType, loaded: LoadedSpec, settings: RolloutSettings, seed: int) -> RolloutFit:
    """Solve the NLP from the shipped gains; the surrogate before and after and the fitted sources."""
    check_supported(loaded)
    parameters = dict(env_module(scheme).SIMULATOR_PARAMETERS)
    starts = start_states(scheme, loaded, settings, seed)
    slots = env_module(scheme).simulator.SLOTS
    world = starts[:, [slots[n] for n in WORLD_STATE]].T
    observed = starts[:, [slots[n] for n in OBSERVED]].T
    controller = LinearController(loaded, settings.relaxation)
    cost = rollout_cost(controller, parameters, settings).map(world.shape[1])
    theta0 = controller.initial()
    clock = time.perf_counter()
    opti = casadi.Opti()
    theta = opti.variable(theta0.size)
    surrogate = casadi.sum2(cost(theta, casadi.DM(world), casadi.DM(observed))) / world.shape[1]
    scale = np.maximum(np.abs(theta0), 1.0)
    opti.minimize(surrogate + 1e-4 * casadi.sumsqr((theta - theta0) / scale))
    low, high = controller.bounds()
    opti.subject_to(opti.bounded(low, theta, high))
    opti.set_initial(theta, theta0)
    options: dict[str, Any] = {"print_level": 0, "sb": "yes", "max_iter": settings.max_iterations}
    opti.solver("ipopt", {"print_time": False}, options | {"hessian_approximation": "limited-memory"})
    try:
        solution: Any = opti.solve()
    except RuntimeError:
        solution = opti.debug
    fitted = np.atleast_1d(np.array(solution.value(theta), dtype=float))
    stats = opti.stats()
    before = float(casadi.sum2(cost(theta0, world, observed))) / world.shape[1]
    after = float(casadi.sum2(cost(fitted, world, observed))) / world.shape[1]
    return RolloutFit(
        controller.fitted(fitted),
        world.shape[1],
        before,
        after,
        str(stats.get("return_status", "")),
        int(stats.get("iter_count", 0)),
        time.perf_counter() - clock,
    )


__all__ = ["RolloutFit", "RolloutSettings", "Surrogate", "check_supported", "fit_rollouts", "start_states"]
