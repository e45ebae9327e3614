"""Shared by the tests of the Python module (tests/py/api, run by CTest with pytest).

CTest sets PYTHONPATH to build/python, MONOTOWER_BINARY to the executable and MONOTOWER_CACHE to the
tests' private hydro cache; the working directory is the repository."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def binary():
    return os.environ["MONOTOWER_BINARY"]


def run_cli(binary, *args, check=True):
    """The command line's (returncode, stdout, stderr)."""
    p = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"monotower {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr
