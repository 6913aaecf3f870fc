"""The compared schemes of specs/dribbling.yaml, one module each (see the package's SCHEMES)."""
