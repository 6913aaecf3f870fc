"""Action selection and exploration schedules (docs/code-facts.md §2.1–§2.3, §9).

All functions are njit helpers over plain arrays; none allocates.

Schedules (episode index ``i`` = 0 for the first episode, ``E`` episodes per run):

* ``SCHED_MULT``  x_i = x0 · rate^i         (3DMC, SCARA: x ← 0.99·x after every episode)
* ``SCHED_EXP``   x_i = x0 · exp(−dec·i/E)  (shooting)
* ``SCHED_PCT5``  x_i = x0 · 0.05^(dec·i/E) (dribbling, pushing, passing)

Softmax forms (``SM_*``), with T the decayed schedule value and Tmin = min_b T_b(s) the
lenient temperature of the state (RBF- or table-interpolated):

* ``SM_PLAIN``        P ∝ exp((Q − max Q)/(offset + T))          (pushing 1e−5, dribbling 1,
  SCARA 0.1, passing 1e−11; max-subtraction can be switched off)
* ``SM_MAXABS``       P ∝ exp(((Q − max Q)/max(|Q|, 1e−6))/T)     (shooting)
* ``SM_LENIENT_RBF``  P ∝ exp((Q − max Q)/(offset + scale·Tmin))   (RBF lenient offset 0.01,
  scale 1; passing/shooting scale k)
* ``SM_LENIENT_TAB``  P ∝ exp((Q − max Q)·scale·(offset + 1 − Tmin)) (tabular lenient,
  offset 1e−5, scale k)

If the normaliser is 0 or not finite the distribution falls back to uniform (as coded).
"""

from __future__ import annotations

import numpy as np

from ._jit import hot
from .codes import SCHED_EXP, SCHED_MULT, SM_LENIENT_RBF, SM_MAXABS, SM_PLAIN, TIES_FIRST


@hot
def schedule_value(kind, x0, rate, i, n_episodes):
    """Value of a decayed exploration parameter for 0-based episode ``i``."""
    if kind == SCHED_MULT:
        return x0 * rate**i
    if kind == SCHED_EXP:
        return x0 * np.exp(-rate * i / n_episodes)
    return x0 * 0.05 ** (rate * i / n_episodes)


@hot
def rand_index(rng, n):
    """Uniform integer in [0, n)."""
    k = int(rng.random() * n)
    return k if k < n else n - 1


@hot
def greedy(q, m, n, ties, rng):
    """argmax of q[m, :n]; ties broken uniformly at random or by the first index."""
    best = q[m, 0]
    count = 1
    for a in range(1, n):
        if q[m, a] > best:
            best = q[m, a]
            count = 1
        elif q[m, a] == best:
            count += 1
    if count == 1 or ties == TIES_FIRST:
        for a in range(n):
            if q[m, a] == best:
                return a
    pick = rand_index(rng, count)
    for a in range(n):
        if q[m, a] == best:
            if pick == 0:
                return a
            pick -= 1
    return 0


@hot
def egreedy(q, m, n, eps, u, ties, rng):
    """ε-greedy on q[m, :n] with the test number ``u`` supplied (allows synchronisation)."""
    if u < eps:
        return rand_index(rng, n)
    return greedy(q, m, n, ties, rng)


@hot
def softmax_probs(q, m, n, form, temp, offset, scale, tmin, max_subtract, out):
    """Write softmax probabilities of q[m, :n] into out[:n] for the given form."""
    qmax = q[m, 0]
    qabs = abs(q[m, 0])
    for a in range(1, n):
        qmax = max(qmax, q[m, a])
        qabs = max(qabs, abs(q[m, a]))
    ref = qmax if max_subtract else 0.0
    if form == SM_PLAIN:
        mult = 1.0 / (offset + temp)
    elif form == SM_MAXABS:
        mult = 1.0 / (max(qabs, 1e-6) * temp)
    elif form == SM_LENIENT_RBF:
        mult = 1.0 / (offset + scale * tmin)
    else:
        mult = scale * (offset + 1.0 - tmin)
    total = 0.0
    for a in range(n):
        out[a] = np.exp((q[m, a] - ref) * mult)
        total += out[a]
    if not (total > 0.0) or not np.isfinite(total):
        for a in range(n):
            out[a] = 1.0 / n
        return
    for a in range(n):
        out[a] /= total


@hot
def sample(p, n, u):
    """Index drawn from probabilities p[:n] with the uniform number u (inverse CDF)."""
    acc = 0.0
    for a in range(n):
        acc += p[a]
        if u < acc:
            return a
    return n - 1
