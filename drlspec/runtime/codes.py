"""The one source of the runtime's integer codes and packed-table column layouts.

The compiled kernel reads options as small integers; every module (packing, kernel, policy,
traces, updates, the reference loop) imports them from here, so a code means one thing.

Option codes (values written by :mod:`.packing` from the config's strings):

* feature kinds ``KIND_*``; trace forms ``TRACE_*``; schedules ``SCHED_*``; softmax forms
  ``SM_*``; greedy tie-breaking ``TIES_*``; coordination ``COORD`` (name → code).

Column layouts of the packed tables (see :mod:`.packing`): feature groups ``G_*``, feature
dimensions ``D_*``, learner ints ``L_*`` and floats ``F_*``, run-level ints ``P_*`` and
floats ``Q_*``.
"""

from __future__ import annotations

KIND_RBF, KIND_TAB = 0, 1
TRACE_ACC, TRACE_REPL, TRACE_NONE = 0, 1, 2
SCHED_MULT, SCHED_EXP, SCHED_PCT5 = 0, 1, 2
SM_PLAIN, SM_MAXABS, SM_LENIENT_RBF, SM_LENIENT_TAB = 0, 1, 2, 3
TIES_RANDOM, TIES_FIRST = 0, 1
COORD_IND, COORD_CADEC, COORD_CAINC, COORD_LENIENT = 0, 1, 2, 3

COORD = {"ind": COORD_IND, "cadec": COORD_CADEC, "cainc": COORD_CAINC, "lenient": COORD_LENIENT}
"""Built-in coordination schemes the compiled kernel knows."""
TRACE = {"accumulating": TRACE_ACC, "replacing": TRACE_REPL, "none": TRACE_NONE}
SCHED = {"multiplicative": SCHED_MULT, "exp": SCHED_EXP, "pct5": SCHED_PCT5}
SMFORM = {"plain": SM_PLAIN, "maxabs": SM_MAXABS, "lenient_rbf": SM_LENIENT_RBF, "lenient_tabular": SM_LENIENT_TAB}
TIES = {"random": TIES_RANDOM, "first": TIES_FIRST}

OUTCOME_SUCCESS, OUTCOME_FAILURE = 1, 2
"""Bits of an episode's recorded outcome: success(s) and failure(s) of its last state."""

# feature-group columns
G_KIND, G_NDIM, G_DOFF, G_NFEAT, G_FOFF = range(5)
# feature-dimension columns
D_STATE, D_NCENT, D_COFF, D_STRIDE = range(4)
# learner int columns
(
    L_GROUP,
    L_NACT,
    L_WOFF,
    L_FOFF,
    L_AOFF,
    L_NCTRL,
    L_COFF,
    L_TRACE,
    L_DOUBLE,
    L_EXPL,
    L_SMFORM,
    L_TIES,
    L_SCHED,
    L_MAXSUB,
    L_FIRST,
    L_FSCHED,
    L_FIXFIRST,
) = range(17)
# learner float columns
(F_ALPHA, F_GAMMA, F_LAM, F_X0, F_RATE, F_SMOFF, F_SMSCALE, F_QINIT, F_FX0, F_FRATE, F_RAMP0, F_RAMPK) = range(12)
# run-level ints
(
    P_COORD,
    P_LAG,
    P_BIAS,
    P_CAPROB,
    P_SYNC,
    P_BUDGET,
    P_MAXSTEPS,
    P_LENPOST,
    P_LENREJ,
    P_LENALLNEG,
    P_CUTSTEPS,
) = range(11)
# run-level floats
(Q_CAT, Q_CAOFF, Q_CALO, Q_CAHI, Q_CA0, Q_LENK, Q_LENBETA, Q_CUTOFF, Q_TRTOL, Q_ABORT, Q_CUTAFTER) = range(11)
