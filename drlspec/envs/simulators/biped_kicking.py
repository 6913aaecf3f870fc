"""The 'biped_kicking' simulator: registered, physics pending (see :mod:`drlspec.envs.simulators`)."""

from drlspec.envs.simulators import factory

make_reset, make_step = factory("biped_kicking")
