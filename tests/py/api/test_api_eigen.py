"""monotower.eigen against `monotower eigen` (the same pipeline, src/run/EigenRun, from two front ends).

- the periods equal those of `eigen -o FILE.h5` bit for bit (HDF5 holds the doubles) and those of
  `eigen --json` to its 12 printed significant digits (the JSON's precision, output/Json.hpp);
- the mode shapes equal the file's /eigen/structural_modes bit for bit, on the file's /grid/z;
- the documented shapes and the normalisation int W^2 dz = 1 (checked here with numpy's trapezoid rule,
  independent of the code's own sum; tolerance 1e-12, rounding of a 282-point sum);
- overrides reach the model (as --set) and model.toml echoes them.
"""
import json
import tomllib

import h5py
import numpy as np

import monotower as mt
from conftest import run_cli

MODEL = "models/draugen.toml"


def test_periods_equal_the_command_line(binary, tmp_path):
    e = mt.eigen(mt.load_model(MODEL))
    _, out, _ = run_cli(binary, "eigen", MODEL, "--json")
    j = json.loads(out)
    assert [float(f"{t:.12g}") for t in e.structural_periods] == j["structural_periods"]
    assert [float(f"{t:.12g}") for t in e.coupled_periods] == j["coupled_periods"]
    assert e.coupled_kinds == j["coupled_kinds"]
    assert json.loads(e.json()) == j  # the same report, the same text
    h5 = tmp_path / "e.h5"
    run_cli(binary, "eigen", MODEL, "-o", h5)
    with h5py.File(h5) as f:
        assert np.array_equal(e.structural_periods, f["eigen/structural_periods"][()])
        assert np.array_equal(e.coupled_periods, f["eigen/coupled_periods"][()])
        assert np.array_equal(e.z, f["grid/z"][()])
        assert np.array_equal(e.structural_shapes, f["eigen/structural_modes"][()])
        assert f["eigen/structural_modes"].attrs["units"] in ("m^-1/2", b"m^-1/2")


def test_shapes_units_and_normalisation():
    e = mt.eigen(mt.load_model(MODEL), modes=5, error_estimates=False)
    n, nz = 5, len(e.z)
    assert e.structural_periods.shape == (n,)
    assert e.structural_shapes.shape == (n, nz)
    assert e.coupled_shapes.shape == (len(e.coupled_periods), nz)
    assert e.z[0] == 0 and np.all(np.diff(e.z) > 0)
    assert np.all(np.isnan(e.structural_period_errors))  # not estimated
    for w in e.structural_shapes:
        assert abs(np.trapz(w * w, e.z) - 1.0) < 1e-12
    assert "(n, nz)" in mt.EigenResult.__doc__ and "m^-1/2" in mt.EigenResult.__doc__


def test_overrides_as_set(binary):
    m = mt.load_model(MODEL, overrides={"soil.shear_modulus": 2.0e8})
    assert m.overridden == ["soil.shear_modulus = 200000000.0"]
    assert "shear_modulus = 200000000.0" in m.toml.replace("2e+08", "200000000.0") or "2e8" in m.toml \
        or "200000000" in m.toml
    e = mt.eigen(m, error_estimates=False)
    _, out, _ = run_cli(binary, "eigen", MODEL, "--json", "--no-error-estimate", "--set",
                        "soil.shear_modulus=200000000.0")
    assert [float(f"{t:.12g}") for t in e.structural_periods] == json.loads(out)["structural_periods"]
    # The same model from its echoed TOML and from a dict of the same tables.
    again = mt.eigen(mt.load_model(m.toml), error_estimates=False)
    assert np.array_equal(again.structural_periods, e.structural_periods)
    tables = tomllib.loads(m.toml)
    from_dict = mt.load_model(tables)
    assert tomllib.loads(from_dict.toml) == tables  # the dict's TOML holds the same values
    assert np.array_equal(mt.eigen(from_dict, error_estimates=False).structural_periods, e.structural_periods)


def test_the_cache_is_the_command_lines(binary, tmp_path):
    # A fresh cache: Python fills it (one entry per database: the model's and the richer one's), the
    # command line then reads it (its JSON equals Python's report), and a second Python call in the same
    # process reads its kept databases without rewriting the entries.
    import os
    import subprocess
    import sys
    env = dict(os.environ, MONOTOWER_CACHE=str(tmp_path / "cache"))
    code = ("import os, sys, time, monotower as mt\n"
            "m = mt.load_model(sys.argv[1])\n"
            "j = mt.eigen(m).json()\n"
            "d = sys.argv[2]\n"
            "before = {f: os.stat(os.path.join(d, f)).st_mtime_ns for f in os.listdir(d)}\n"
            "time.sleep(0.05)\n"
            "assert mt.eigen(m).json() == j\n"
            "after = {f: os.stat(os.path.join(d, f)).st_mtime_ns for f in os.listdir(d)}\n"
            "assert before == after, (before, after)\n"
            "print(len(before))\n"
            "print(j)\n")
    p = subprocess.run([sys.executable, "-c", code, MODEL, env["MONOTOWER_CACHE"]], env=env, capture_output=True,
                       text=True)
    assert p.returncode == 0, p.stderr
    entries, report = p.stdout.splitlines()[:2]
    assert int(entries) == 2
    q = subprocess.run([binary, "eigen", MODEL, "--json"], env=env, capture_output=True, text=True)
    assert q.returncode == 0 and json.loads(q.stdout) == json.loads(report)
