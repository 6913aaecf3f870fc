"""The shipped problems as Gymnasium ids: importing this module registers them.

``import drlspec.envs.gym`` (or :func:`register_all`, or the module prefix in
``gymnasium.make("drlspec.envs.gym:drlspec/MountainCar3D-v0")``) registers every spec in the
repository's ``specs/`` folder, its base and each variant::

    drlspec/MountainCar3D-v0              the base: one agent per action dimension (MultiDiscrete)
    drlspec/MountainCar3D-CRL-5a-v0       a centralized variant: its joint action set as Discrete(5)
    drlspec/MountainCar3D-DRL-ObsL-Ind-v0 a decentralized variant, centralized view

with ``max_episode_steps`` from the spec. Registration reads the specs only; the package is
generated (into the code cache, as ``drlspec run`` does) when an id is first made.
:func:`parallel_env` gives the PettingZoo view of a registered id, and
``gymnasium.make_vec(id, num_envs=N)`` its batched, compiled vector env
(:class:`~drlspec.envs.vector.CompiledVectorEnv`; ``vectorization_mode="sync"`` gives Gymnasium's own).
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

from drlspec.envs.registration import aec_view, gym_view, parallel_view, register_ids, variant_ids, vector_view
from drlspec.envs.vector import CompiledVectorEnv
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv
from drlspec.errors import UsageError

NAMESPACE = "drlspec"
SPECS = Path(__file__).resolve().parents[2] / "specs"
"""The shipped specs (beside the package in the repository)."""
SHIPPED = {
    "mountain_car_3d.yaml": "MountainCar3D",
    "scara_rtg.yaml": "ScaraRTG",
    "ball_pushing.yaml": "BallPushing",
    "dribbling.yaml": "BallDribbling",
    "inwalk_kicking.yaml": "InwalkKicking",
}
"""Spec file → the name part of its Gymnasium ids."""
_REGISTERED: dict[str, tuple[str, str | None]] = {}
"""Registered id → (spec file, variant)."""


@functools.cache
def _package(spec_file: str) -> tuple[str, dict[str, str]]:
    """The spec generated into the code cache and imported: (package name, its SCHEMES)."""
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_package
    from drlspec.experiments.package import import_package
    from drlspec.spec.build import load_spec

    folder, name = cached_package(build_package(load_spec(str(SPECS / spec_file))))
    return name, dict(import_package(folder, name).SCHEMES)


def shipped_env(spec: str, variant: str | None = None, render_mode: str | None = None) -> CentralizedEnv:
    """The Gymnasium entry point of every registered id: the centralized view of ``variant``."""
    package, schemes = _package(spec)
    return gym_view(package, schemes, variant, render_mode)


def shipped_vector_env(spec: str, variant: str | None = None, num_envs: int = 1, **options: Any) -> CompiledVectorEnv:
    """The Gymnasium vector entry point of every registered id: ``num_envs`` batched copies of ``variant``."""
    package, schemes = _package(spec)
    return vector_view(package, schemes, variant, num_envs, **options)


def parallel_env(env_id: str, render_mode: str | None = None, max_cycles: int | None = None) -> DecentralizedEnv:
    """The PettingZoo view of a registered id (``drlspec/MountainCar3D-DRL-ObsL-Ind-v0``)."""
    if env_id not in _REGISTERED:
        raise UsageError(f"{env_id!r} is not a registered drlspec id; known: {', '.join(_REGISTERED)}")
    spec, variant = _REGISTERED[env_id]
    package, schemes = _package(spec)
    return parallel_view(package, schemes, variant, render_mode, max_cycles)


def aec_env(env_id: str, render_mode: str | None = None, max_cycles: int | None = None) -> Any:
    """The PettingZoo AEC view of a registered id."""
    return aec_view(parallel_env(env_id, render_mode, max_cycles))


def register_all(specs: Path = SPECS) -> list[str]:
    """Register the base and every variant of each shipped spec found in ``specs``; returns the ids."""
    from drlspec.codegen.env_module import max_steps
    from drlspec.spec.build import load_spec

    registered: list[str] = []
    for spec_file, name in SHIPPED.items():
        if not (specs / spec_file).exists():
            continue
        loaded = load_spec(str(specs / spec_file))
        ids = variant_ids(NAMESPACE, name, list(loaded.spec.variants))
        registered += register_ids(ids, shipped_env, shipped_vector_env, max_steps(loaded), {"spec": spec_file})
        _REGISTERED.update({env_id: (spec_file, variant) for variant, env_id in ids.items()})
    return registered


def registered_ids() -> list[str]:
    """Every id :func:`register_all` registered."""
    return list(_REGISTERED)


register_all()
