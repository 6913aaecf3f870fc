"""Train the schemes of this package: `python -m ball_dribbling --help`."""

from drlspec.experiments.cli import main

if __name__ == "__main__":
    main(__package__)
