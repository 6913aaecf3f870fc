"""Teaching the methodology: the five-stage ``explain`` report and the ``teach`` walk-through.

Both read a spec through its resolved view (:mod:`drlspec.resolved`) and the validator's
findings, so what they tell a user is what the validator and the generator will do.
"""
