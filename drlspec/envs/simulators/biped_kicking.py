"""The 'biped_kicking' simulator: registered, physics pending (see :mod:`drlspec.envs.simulators`)."""

from drlspec.envs.simulators import factory, unavailable_message

UNAVAILABLE = unavailable_message("biped_kicking")
"""Why this simulator cannot run (the views raise it when built)."""
make_reset, make_step = factory("biped_kicking")
