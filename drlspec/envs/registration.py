"""The views of a generated package by variant, and its Gymnasium registration.

A generated package's ``__init__`` calls these (``gym_env``, ``parallel_env``, ``env`` and
``register``), so that ``gymnasium.make("<namespace>/<Problem>-<Variant>-v0")`` builds the
centralized view of that scheme, with ``max_episode_steps`` from the spec, and
``gymnasium.make_vec`` of the same id builds its batched :class:`~drlspec.envs.vector.CompiledVectorEnv`.
"""

from __future__ import annotations

import functools
import importlib
import re
from types import ModuleType
from typing import Any

import gymnasium
from pettingzoo.utils.conversions import parallel_to_aec
from pettingzoo.utils.env import AECEnv

from drlspec.envs.schemes import scheme_environment, scheme_view
from drlspec.envs.vector import CompiledVectorEnv
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv
from drlspec.errors import UsageError

VERSION = 0
"""The version suffix of every registered id (``-v0``)."""


def _environment_and_scheme(package: str, schemes: dict[str, str], variant: str | None) -> tuple[Any, Any]:
    """The env module to build on and the scheme view (``None``: one agent per action dimension)."""
    if variant is None:
        return importlib.import_module(f"{package}.env"), None
    if variant not in schemes:
        raise UsageError(f"unknown variant {variant!r} of {package}; known: {', '.join(schemes)}")
    scheme: ModuleType = importlib.import_module(f"{package}.schemes.{schemes[variant]}")
    return scheme_environment(scheme), scheme_view(scheme)


def gym_view(package: str, schemes: dict[str, str], variant: str | None, render_mode: str | None) -> CentralizedEnv:
    """The centralized Gymnasium view of ``variant`` (the spec's base when ``None``)."""
    environment, scheme = _environment_and_scheme(package, schemes, variant)
    return CentralizedEnv(environment.DESCRIPTION, scheme, render_mode=render_mode)


def parallel_view(
    package: str, schemes: dict[str, str], variant: str | None, render_mode: str | None, max_cycles: int | None
) -> DecentralizedEnv:
    """The decentralized PettingZoo view of ``variant``: its agents, each observing its declared state."""
    environment, scheme = _environment_and_scheme(package, schemes, variant)
    return DecentralizedEnv(environment.DESCRIPTION, scheme, render_mode=render_mode, max_cycles=max_cycles)


def vector_view(
    package: str, schemes: dict[str, str], variant: str | None = None, num_envs: int = 1, **options: Any
) -> CompiledVectorEnv:
    """``num_envs`` batched copies of the centralized view of ``variant`` (``options``: the vector env's keywords)."""
    environment, scheme = _environment_and_scheme(package, schemes, variant)
    return CompiledVectorEnv(environment.DESCRIPTION, scheme, num_envs, **options)


def aec_view(parallel: DecentralizedEnv) -> AECEnv:
    """PettingZoo's AEC (turn-based) form of a decentralized view."""
    return parallel_to_aec(parallel)


def id_name(problem: str) -> str:
    """``mountain_car_3d`` → ``MountainCar3d`` (the name part of a Gymnasium id)."""
    return "".join(part[:1].upper() + part[1:] for part in problem.split("_") if part)


def variant_ids(namespace: str, name: str, labels: list[str]) -> dict[str | None, str]:
    """The registered id of the base (``None``) and of every variant label (``+`` and spaces become ``-``)."""
    ids: dict[str | None, str] = {None: f"{namespace}/{name}-v{VERSION}"}
    for label in labels:
        ids[label] = f"{namespace}/{name}-{re.sub(r'[^A-Za-z0-9_.-]+', '-', label)}-v{VERSION}"
    if len(set(ids.values())) != len(ids):
        raise UsageError(f"variants of {name} share a Gymnasium id: {', '.join(labels)}")
    return ids


def register_ids(
    ids: dict[str | None, str], entry_point: Any, vector_entry_point: Any, max_steps: int, kwargs: dict[str, Any]
) -> list[str]:
    """Register every id with ``entry_point(variant=..., **kwargs)`` and a vector entry point (again: replaced)."""
    for variant, env_id in ids.items():
        if env_id in gymnasium.registry:
            del gymnasium.registry[env_id]
        gymnasium.register(
            env_id,
            entry_point=entry_point,
            vector_entry_point=vector_entry_point,
            max_episode_steps=max_steps or None,
            kwargs={**kwargs, "variant": variant},
        )
    return list(ids.values())


def register_package(package: str, schemes: dict[str, str], namespace: str, name: str | None = None) -> list[str]:
    """Register a generated package's base and variants under ``namespace``; returns the ids."""
    problem = package.rsplit(".", 1)[-1]
    max_steps = int(importlib.import_module(f"{package}.env").MAX_STEPS)
    ids = variant_ids(namespace, name or id_name(problem), list(schemes))
    return register_ids(ids, f"{package}:gym_env", functools.partial(vector_view, package, schemes), max_steps, {})
