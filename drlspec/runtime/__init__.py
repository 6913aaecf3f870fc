"""runtime: multi-agent SARSA(λ) learning — a compiled kernel, a reference loop, and seams.

One :func:`run_one` call runs one whole run (all episodes) of a set of learners on a world
(a generated environment module: functions reset/step/rewards/success/failure over float64
arrays, plus ``N_STATE``, ``N_AGENTS`` and ``N_ACTION_DIMS``):

>>> from drlspec.runtime import run_one                                   # doctest: +SKIP
>>> res = run_one(env_module, config, 300, np.random.SeedSequence(0))     # doctest: +SKIP
>>> res.returns.shape, res.steps.shape, res.performance.shape             # doctest: +SKIP
((300, 2), (300,), (300,))

Configuration is plain frozen dataclasses (:class:`RunConfig`, :class:`LearnerConfig`,
:class:`Exploration`, :class:`Schedule`, :class:`Coordination`) over :class:`RBFGrid` or
:class:`TabularGrid` features.  Options that choose between thesis text and original code are
listed in ``docs/fidelity.md``.

Two paths run the same algorithm:

* the **reference loop** (:mod:`.reference`) — plain Python over the protocols of
  :mod:`.protocols` (world, learner, coordination scheme, action source).  It reads top to
  bottom as the algorithm's statement, is the test oracle of the kernel, and runs any piece
  registered in :mod:`.registry`: a world numba cannot compile (pymunk), a learner that is
  not SARSA, a new coordination scheme, an action source that replaces the agents' actions
  (knowledge transfer).  Each is one module plus a registration; built-in pieces live in
  :mod:`.learners`, :mod:`.coordination` and :mod:`.sources`.
* the **compiled kernel** (:mod:`.kernel`) — the fast path, used automatically when every
  piece has a compiled form (numba world, SARSA-family learners, built-in coordination, the
  ``own_policy`` source; :func:`has_compiled_form`).  The hot loop (features → Q → action →
  coordination → trace and weight update) runs millions of times per experiment; packing
  all learners' weights, traces and temperatures into named flat-array records
  (:mod:`.packing`, :mod:`.workspace`; integer codes in :mod:`.codes`) lets numba compile it
  once, cached on disk, with no per-step allocation and no Python call per learner.

:func:`run_many` runs several runs with the seeding convention of ``drlspec run``
(:func:`run_seed`).
"""

from . import coordination, learners, sources
from .api import has_compiled_form, run_many, run_one, warm_up
from .config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from .features import DEFAULT_CUTOFF, RBFGrid, TabularGrid
from .reference import run_reference
from .registry import COORDINATIONS, LEARNERS, SOURCES, WORLDS
from .results import RunResult, final_window, run_seed

__all__ = [
    "COORDINATIONS",
    "DEFAULT_CUTOFF",
    "LEARNERS",
    "SOURCES",
    "WORLDS",
    "Coordination",
    "Exploration",
    "LearnerConfig",
    "RBFGrid",
    "RunConfig",
    "RunResult",
    "Schedule",
    "TabularGrid",
    "coordination",
    "final_window",
    "has_compiled_form",
    "learners",
    "run_many",
    "run_one",
    "run_reference",
    "run_seed",
    "sources",
    "warm_up",
]
