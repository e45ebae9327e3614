"""monotower.simulate against `monotower simulate` (one pipeline, src/run/SimulateScenario, two front ends):
every dataset of the CLI's HDF5 file is in the result under the same name with the same units and the same
numbers bit for bit, except the wall-clock time of the solver (solver/statistics/wall_seconds, a
measurement of the machine). Simulation.write(path) gives the same file again; verify() agrees with
`simulate --verify`. Also a regular-wave run (the [waves] datasets)."""
import h5py
import numpy as np
import pytest

import monotower as mt
from conftest import run_cli

MEASURED = {"solver/statistics/wall_seconds"}


def datasets(path):
    out = {}
    with h5py.File(path) as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                u = obj.attrs.get("units")
                out[name] = (obj[()], u.decode() if isinstance(u, bytes) else u)
        f.visititems(visit)
    return out


def same(ours, theirs):
    """A dataset of ours (numpy array or list of str) against h5py's value of the CLI's."""
    if isinstance(ours, list) or np.asarray(theirs).dtype.kind in "OS":
        text = [v.decode() if isinstance(v, bytes) else v for v in np.ravel(theirs)]
        mine = [v.decode() if isinstance(v, bytes) else v for v in np.ravel(np.asarray(ours, dtype=object))]
        return mine == text
    return np.shape(ours) == np.shape(theirs) and np.array_equal(ours, theirs, equal_nan=True)


def assert_same(ours, cli):
    """ours: {name: (value, units)}; every dataset of the CLI's file but the measured ones equal."""
    assert set(ours) == set(cli), set(ours) ^ set(cli)
    for name, (value, units) in cli.items():
        if name not in MEASURED:
            assert same(ours[name][0], value), name
            assert ours[name][1] == units, name


@pytest.mark.parametrize("scenario,sets", [
    ("scenarios/draugen-free-decay.toml", {"simulation.duration": 200}),
    ("scenarios/draugen-regular-wave.toml", {"simulation.duration": 120}),
])
def test_simulate_equals_the_cli_file(binary, tmp_path, scenario, sets):
    h5 = tmp_path / "cli.h5"
    run_cli(binary, "simulate", scenario, "-o", h5, *[a for k, v in sets.items() for a in ("--set", f"{k}={v}")])
    cli = datasets(h5)
    run = mt.simulate(mt.load_scenario(scenario, overrides=sets))
    assert_same({n: (run[n], run.units.get(n)) for n in run.names()}, cli)
    again = tmp_path / "api.h5"
    run.write(again)
    assert_same(datasets(again), cli)


def test_shapes_and_units():
    run = mt.simulate("scenarios/draugen-free-decay.toml", error_estimates=False)
    n = len(run.time)
    assert run.time.shape == (n,) and run.units["time"] == "s"
    assert run["tip/displacement"].shape == (n,) and run.units["tip/displacement"] == "m"
    assert run["modal/structural"].shape[0] == n
    assert np.all(np.diff(run.time) > 0)
    assert run.scenario.name == "draugen-free-decay"


def test_verify_as_the_cli(binary, tmp_path):
    # the shipped free decay passes simulate --verify (tests/test_verify.cpp); the API says the same
    rc, out, _ = run_cli(binary, "simulate", "scenarios/draugen-free-decay.toml", "-o", tmp_path / "v.h5",
                         "--verify", check=False)
    v = mt.simulate("scenarios/draugen-free-decay.toml").verify()
    assert v["passed"] == (rc == 0)
    assert v["spectral"] and "release" in v["checks"]
