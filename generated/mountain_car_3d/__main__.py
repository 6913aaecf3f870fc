"""Train the schemes of this package: `python -m mountain_car_3d --help`."""

from drlspec.experiments.cli import main

if __name__ == "__main__":
    main(__package__)
