"""What the examples share: the repository's folders, the output folder, matplotlib without a display."""
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display

REPO = pathlib.Path(__file__).resolve().parent.parent
MODELS = REPO / "models"
SCENARIOS = REPO / "scenarios"
OUTPUT = pathlib.Path(os.environ.get("MONOTOWER_EXAMPLES_OUTPUT", REPO / "output" / "examples"))


def output(name):
    """A file in the examples' output folder (created)."""
    OUTPUT.mkdir(parents=True, exist_ok=True)
    return OUTPUT / name


def say(*args):
    print(*args, file=sys.stdout, flush=True)
