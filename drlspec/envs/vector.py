"""A batched Gymnasium ``VectorEnv``: N copies of the centralized view, stepped in one compiled call.

``gymnasium.make_vec("drlspec/BallDribbling-CRL-v0", num_envs=64)`` builds it (the registered
ids' ``vector_entry_point``; ``vectorization_mode="vector_entry_point"`` names it). Each copy
behaves as :class:`~drlspec.envs.views.CentralizedEnv` made by ``gymnasium.make`` of the same
id: the same spaces, action tables, reward, terminal tests, time limit and clipped
observations. One numba call steps every copy (the compiled step, reward, ``success`` and
``failure`` of the generated module); a world that runs on the Python path (``world: pymunk``)
is stepped by the same loop in Python.

Seeding follows :class:`gymnasium.vector.SyncVectorEnv`: ``reset(seed=s)`` gives copy ``i``
the generator of ``SeedSequence(s + i)`` (a list gives one seed per copy), which is what a
single env's ``reset(seed=s + i)`` uses, so the same seeds give the same trajectories as N
single envs. Autoreset follows ``autoreset_mode`` (Gymnasium's ``NEXT_STEP`` by default,
``SAME_STEP`` and ``DISABLED`` too), announced in ``metadata["autoreset_mode"]``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from gymnasium.error import ResetNeeded
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numba import njit, typed

from drlspec.envs.schemes import SchemeView
from drlspec.envs.views import CentralizedEnv, EnvDescription

Batch = Callable[..., None]


def _compiled(function: Any) -> bool:
    return hasattr(function, "py_func")


@functools.cache
def batch_functions(reset: Any, step: Any, success: Any, failure: Any, reward: Any, draws: bool) -> tuple[Batch, Batch]:
    """``(reset_rows, step_rows)`` over a batch of vectors; compiled when the world's step is.

    ``reset_rows(states, generators, mask, steps)`` starts the masked copies;
    ``step_rows(states, spare, actions, generators, rewards, steps, limit, active, succeeded,
    terminated, truncated)`` advances the active copies by one step and fills their results.
    """
    jit = njit if _compiled(step) and _compiled(reset) else (lambda f: f)

    if draws:

        @jit
        def advance(s: np.ndarray, a: np.ndarray, rng: Any, out: np.ndarray) -> None:
            step(s, a, rng, out)

    else:

        @jit
        def advance(s: np.ndarray, a: np.ndarray, rng: Any, out: np.ndarray) -> None:
            step(s, a, 0, out)  # a step that draws nothing takes no generator (EnvDescription.step_draws)

    @jit
    def reset_rows(states: np.ndarray, generators: Any, mask: np.ndarray, steps: np.ndarray) -> None:
        for i in range(states.shape[0]):
            if mask[i]:
                states[i, :] = 0.0
                reset(states[i], generators[i])
                steps[i] = 0

    @jit
    def step_rows(
        states: np.ndarray,
        spare: np.ndarray,
        actions: np.ndarray,
        generators: Any,
        rewards: np.ndarray,
        steps: np.ndarray,
        limit: int,
        active: np.ndarray,
        succeeded: np.ndarray,
        terminated: np.ndarray,
        truncated: np.ndarray,
    ) -> None:
        for i in range(states.shape[0]):
            if not active[i]:
                continue
            advance(states[i], actions[i], generators[i], spare[i])
            reward(states[i], actions[i], spare[i], rewards[i])
            states[i, :] = spare[i, :]
            succeeded[i] = success(states[i])
            terminated[i] = succeeded[i] or failure(states[i])
            steps[i] += 1
            truncated[i] = limit > 0 and steps[i] >= limit

    return reset_rows, step_rows


def _step_limit(*limits: int | None) -> int:
    """The smallest of the given positive limits (0: none), as the single view's and ``TimeLimit``'s together."""
    given = [int(n) for n in limits if n]
    return min(given) if given else 0


class CompiledVectorEnv(VectorEnv[np.ndarray, np.ndarray, np.ndarray]):
    """``num_envs`` copies of a scheme's centralized view with batched, compiled steps."""

    def __init__(
        self,
        description: EnvDescription,
        scheme: SchemeView | None = None,
        num_envs: int = 1,
        max_episode_steps: int | None = None,
        autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP,
        render_mode: str | None = None,
    ) -> None:
        if render_mode is not None:
            raise ValueError("the compiled vector env does not render; use vectorization_mode='sync' for render_mode")
        if num_envs < 1:
            raise ValueError(f"num_envs must be at least 1, not {num_envs}")
        single = CentralizedEnv(description, scheme)
        self.description, self.num_envs = description, num_envs
        self.autoreset_mode = AutoresetMode(autoreset_mode)
        self.metadata = {**single.metadata, "autoreset_mode": self.autoreset_mode}
        self.render_mode = None
        self.single_observation_space, self.single_action_space = single.observation_space, single.action_space
        self.observation_space = batch_space(single.observation_space, num_envs)
        self.action_space = batch_space(single.action_space, num_envs)
        self._observe, self._whole = single.observe, single._core.whole
        self._agents = [(agent.controls, agent.table) for agent in single.scheme.agents.values()]
        self._limit = _step_limit(max_episode_steps, description.max_steps)
        self._reset_rows, self._step_rows = batch_functions(
            description.reset,
            description.step,
            description.success,
            description.failure,
            single.reward_function,
            description.step_draws,
        )
        width = len(description.vector_names)
        self._states, self._spare = np.zeros((num_envs, width)), np.zeros((num_envs, width))
        self._values = np.zeros((num_envs, len(description.action_values)))
        self._rewards, self._steps = np.zeros((num_envs, 1)), np.zeros(num_envs, dtype=np.int64)
        self._succeeded, self._terminated, self._truncated, self._pending = (
            np.zeros(num_envs, dtype=np.bool_) for _ in range(4)
        )
        self._generators: Any = None

    def _seed(self, seed: int | Sequence[int | None] | None) -> None:
        """Give each copy its generator (a seeded copy a new one; an unseeded one keeps its own)."""
        seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else seed
        seeds = [None] * self.num_envs if seeds is None else list(seeds)
        if len(seeds) != self.num_envs:
            raise ValueError(f"a list of seeds must have num_envs={self.num_envs} entries, not {len(seeds)}")
        fresh = self._generators is None
        if fresh:
            self._generators = typed.List() if _compiled(self._step_rows) else []
        for i, one in enumerate(seeds):
            if one is not None or fresh:
                generator, _ = seeding.np_random(one)
                if fresh:
                    self._generators.append(generator)
                else:
                    self._generators[i] = generator

    def reset(
        self, *, seed: int | Sequence[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start every copy's episode (only the ``options["reset_mask"]`` ones when given)."""
        self._seed(seed)
        mask = np.ones(self.num_envs, dtype=np.bool_)
        if options and "reset_mask" in options:
            mask = np.asarray(options["reset_mask"])
            if mask.shape != (self.num_envs,) or mask.dtype != np.bool_ or not mask.any():
                raise ValueError(
                    f"options['reset_mask'] must be a bool array of shape ({self.num_envs},), not all False"
                )
        self._reset_rows(self._states, self._generators, mask, self._steps)
        self._terminated[mask] = self._truncated[mask] = self._pending[mask] = False
        return self._observe(self._states), {}

    def _physical(self, actions: Any) -> np.ndarray:
        """Each copy's action vector from its agents' rows of their action tables."""
        choices = np.asarray(actions, dtype=np.int64).reshape(self.num_envs, len(self._agents))
        for k, (controls, table) in enumerate(self._agents):
            self._values[:, controls] = table[choices[:, k]]
        return self._values

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One step of every copy; a copy that ended is restarted as ``autoreset_mode`` says."""
        if self._generators is None:
            raise ResetNeeded("call reset() before step()")
        values = self._physical(actions)
        active = np.ones(self.num_envs, dtype=np.bool_)
        if self._pending.any():
            if self.autoreset_mode is AutoresetMode.DISABLED:
                raise RuntimeError("autoreset is disabled: reset the ended copies (options={'reset_mask': ...})")
            if self.autoreset_mode is AutoresetMode.NEXT_STEP:
                active = ~self._pending
                self._reset_rows(self._states, self._generators, self._pending, self._steps)
                self._rewards[self._pending] = 0.0
                self._succeeded[self._pending] = self._terminated[self._pending] = False
                self._truncated[self._pending] = False
        self._step_rows(
            self._states,
            self._spare,
            values,
            self._generators,
            self._rewards,
            self._steps,
            self._limit,
            active,
            self._succeeded,
            self._terminated,
            self._truncated,
        )
        observations = self._observe(self._states)
        ended = self._terminated | self._truncated
        infos = self._infos(active & ~ended if self.autoreset_mode is AutoresetMode.SAME_STEP else active)
        if self.autoreset_mode is AutoresetMode.SAME_STEP and ended.any():
            infos.update(self._final(observations, ended))
            self._reset_rows(self._states, self._generators, ended, self._steps)
            observations[ended] = self._observe(self._states[ended])
        self._pending = ended
        return observations, self._rewards[:, 0].copy(), self._terminated.copy(), self._truncated.copy(), infos

    def _infos(self, reported: np.ndarray) -> dict[str, Any]:
        """``{"success": …, "_success": mask}`` for the copies whose step info is reported (as SyncVectorEnv merges)."""
        if not reported.any():
            return {}
        return {"success": self._succeeded & reported, "_success": reported.copy()}

    def _final(self, observations: np.ndarray, ended: np.ndarray) -> dict[str, Any]:
        """SAME_STEP's record of the episodes that ended: their last observations and infos."""
        final_obs = np.full(self.num_envs, None, dtype=object)
        for i in np.flatnonzero(ended):
            final_obs[i] = observations[i].copy()
        return {
            "final_obs": final_obs,
            "_final_obs": ended.copy(),
            "final_info": self._infos(ended),
            "_final_info": ended.copy(),
        }

    def state(self) -> np.ndarray:
        """Every copy's whole vector (one row per copy), clipped to the single view's ``state_space``."""
        return self._whole(self._states)
