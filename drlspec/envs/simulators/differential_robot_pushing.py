"""The 'differential_robot_pushing' simulator: registered, physics pending (see :mod:`drlspec.envs.simulators`)."""

from drlspec.envs.simulators import factory

make_reset, make_step = factory("differential_robot_pushing")
