"""monotower.hydro and monotower.rao: the documented shapes, the command line's numbers (`monotower hydro`,
`monotower rao`: the same database and pipeline), and a physical property each: the radiation added mass
and damping matrices are symmetric (reciprocity, Newman 1977 sec. 6.16; tolerance 1e-8 relative,
Trefftz solves in double precision), the damping is positive semi-definite (energy radiated outward)."""
import h5py
import numpy as np

import monotower as mt
from conftest import run_cli

MODEL = "models/draugen.toml"


def test_hydro_shapes_symmetry_and_cli(binary, tmp_path):
    m = mt.load_model(MODEL)
    omega = [0.5, 1.0, 2.0]
    h = mt.hydro(m, omega)
    n = len(omega)
    q = h["A"].shape[1]
    assert h["A"].shape == (n, q, q) and h["B"].shape == (n, q, q)
    assert h["X"].shape == (n, q) and np.iscomplexobj(h["X"])
    assert h["A33"].shape == (n,) and h["A0"].shape == (q, q)
    for k in range(n):
        A, B = h["A"][k], h["B"][k]
        assert np.abs(A - A.T).max() <= 1e-8 * np.abs(A).max()
        assert np.abs(B - B.T).max() <= 1e-8 * np.abs(B).max()
        assert np.linalg.eigvalsh(0.5 * (B + B.T)).min() >= -1e-8 * np.abs(B).max()
    out = tmp_path / "h.h5"
    run_cli(binary, "hydro", MODEL, "--omega-from", 0.5, "--omega-to", 2.0, "--count", 4, "-o", out)
    with h5py.File(out) as f:
        w = f["omega"][()]
        assert np.allclose(w, [0.5, 1.0, 1.5, 2.0], rtol=0, atol=1e-15)
        hw = mt.hydro(m, w)
        assert np.array_equal(hw["A"], f["added_mass"][()])
        assert np.array_equal(hw["B"], f["damping"][()])
        assert np.array_equal(hw["X"].real, f["excitation/horizontal_real"][()])


def test_rao_equals_the_cli(binary, tmp_path):
    m = mt.load_model(MODEL)
    out = tmp_path / "r.h5"
    run_cli(binary, "rao", MODEL, "--omega-from", 0.3, "--omega-to", 2.0, "--count", 12, "--height", 20, "-o", out)
    with h5py.File(out) as f:
        w = f["rao/omega"][()]
        r = mt.rao(m, w, heights=[20.0])
        tip = f["rao/tip"][()]
        assert np.array_equal(r.tip, tip[:, 0] + 1j * tip[:, 1])
        assert np.array_equal(r.bending_moment.real, f["loads/bending_moment_real"][()])
    assert r.tip.shape == (12,) and r.bending_moment.shape == (12, 1)
    assert r.equilibrium < 1e-6  # the base loads' global-equilibrium check (rao prints it)


def test_rao_sea_state_statistics():
    r = mt.rao(mt.load_model(MODEL), np.linspace(0.2, 3.0, 200), sea_state="jonswap:hs=10,tp=14")
    tip = r.channels["tip"]
    assert tip["units"] == "m" and tip["spectrum"].shape == (200,)
    # sigma = sqrt(m0) of |H|^2 S, recomputed here with numpy's trapezoid rule
    m0 = np.trapz(np.abs(r.tip) ** 2 * r.wave_spectrum, r.omega)
    assert abs(tip["std"] - np.sqrt(m0)) <= 1e-12 * tip["std"]
