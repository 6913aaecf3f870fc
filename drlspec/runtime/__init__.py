"""runtime: the compiled SARSA learning kernel and its Python API.

One :func:`run_one` call runs one whole run (all episodes) of a set of learners on a
generated environment module (module-level ``@njit`` functions reset/step/rewards/success/
failure over float64 arrays, plus ``N_STATE`` and ``N_AGENTS``):

>>> from drlspec.runtime import run_one                                   # doctest: +SKIP
>>> res = run_one(env_module, config, 300, np.random.SeedSequence(0))     # doctest: +SKIP
>>> res.returns.shape, res.steps.shape, res.performance.shape             # doctest: +SKIP
((300, 2), (300,), (300,))

Configuration is plain frozen dataclasses (:class:`RunConfig`, :class:`LearnerConfig`,
:class:`Exploration`, :class:`Schedule`, :class:`Coordination`) over :class:`RBFGrid` or
:class:`TabularGrid` features.  Options that choose between thesis text and original code are
listed in ``docs/fidelity.md``.

Why one kernel rather than one learner object per module: the hot loop (features → Q →
action → coordination → trace and weight update) runs millions of times per experiment, and
every learner family shares it; packing all learners' weights, traces and temperatures into
flat arrays lets numba compile that loop once, cached on disk, with no per-step allocation
and no Python call per learner. The learner *kinds* (trace forms, exploration forms,
coordination) are options of that loop, chosen per learner by :class:`LearnerConfig`.
"""

from .api import RunResult, final_window, run_many, run_one, warm_up
from .config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from .features import DEFAULT_CUTOFF, RBFGrid, TabularGrid

__all__ = [
    "DEFAULT_CUTOFF",
    "Coordination",
    "Exploration",
    "LearnerConfig",
    "RBFGrid",
    "RunConfig",
    "RunResult",
    "Schedule",
    "TabularGrid",
    "final_window",
    "run_many",
    "run_one",
    "warm_up",
]
