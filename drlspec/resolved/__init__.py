"""The resolved view of a spec, below validation, code generation and the walk-through.

A checked spec still leaves questions open that every later stage asks the same way: which
agent controls, observes and is rewarded by what (:mod:`.view`), who influences whom through
the dynamics (:mod:`.graph`), what range each quantity of the vector has (:mod:`.ranges`),
and what a built-in simulator offers (:mod:`.simulators`). They are answered here once.
``drlspec.validate``, ``drlspec.codegen`` and ``drlspec.teach`` import this package; it
imports none of them (a test enforces the direction).
"""

from drlspec.resolved.graph import ProblemGraph, names_in
from drlspec.resolved.ranges import variable_ranges
from drlspec.resolved.simulators import SIMULATORS, SimulatorInfo
from drlspec.resolved.view import ResolvedSpec, SpecView

__all__ = ["SIMULATORS", "ProblemGraph", "ResolvedSpec", "SimulatorInfo", "SpecView", "names_in", "variable_ranges"]
