"""Knowledge transfer from a declared source (thesis ch. 6): the source as casadi and as generated code
(:mod:`.source`, :mod:`.codegen`), a saved run as a source (:mod:`.policy`), and fitting a linear source
to a saved policy (:mod:`.tune`) or by an NLP over short rollouts of a smooth copy of the dribbling world
(:mod:`.tune_rollout`, :mod:`.tune_controller`, :mod:`.smooth_dribbling`).  The action-selection rules
themselves (CoSh, NeASh) live in the runtime (:mod:`drlspec.runtime.sources`,
:mod:`drlspec.runtime.kernel_transfer`); running a source alone is :mod:`drlspec.experiments.source_eval`."""
