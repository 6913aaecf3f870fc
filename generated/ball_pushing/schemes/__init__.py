"""The compared schemes of specs/ball_pushing.yaml, one module each (see the package's SCHEMES)."""
