"""The compared schemes of specs/mountain_car_3d.yaml, one module each (see the package's SCHEMES)."""
