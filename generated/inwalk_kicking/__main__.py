"""Train the schemes of this package: `python -m inwalk_kicking --help`."""

from drlspec.experiments.cli import main

if __name__ == "__main__":
    main(__package__)
