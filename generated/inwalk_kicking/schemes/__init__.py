"""The compared schemes of specs/inwalk_kicking.yaml, one module each (see the package's SCHEMES)."""
