"""Generated environments' runtime: the Gymnasium/PettingZoo views, the simulators, kinematics."""

from __future__ import annotations


def register_all() -> list[str]:
    """Register every shipped problem and variant with Gymnasium (``drlspec/MountainCar3D-v0`` …); the ids."""
    from drlspec.envs import gym

    return gym.register_all()
