"""The compared schemes of specs/scara_rtg.yaml, one module each (see the package's SCHEMES)."""
