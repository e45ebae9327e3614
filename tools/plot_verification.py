#!/usr/bin/env python3
"""Figures of the verification report (docs/verification/), from fresh runs of the program.

  /usr/bin/python3 tools/plot_verification.py maccamy-fuchs BINARY -o PNG
      the horizontal wave force on a bottom-mounted uniform cylinder (radius 4.25 m, depth 45 m): monotower's
      Haskind X of the translation function (hydro, Trefftz) against the MacCamy-Fuchs closed form, computed
      here with scipy's Hankel functions, and their relative difference
  /usr/bin/python3 tools/plot_verification.py convergence TABLES.md -o PNG
      the worst relative error of T1..T4 against the basis size Q, per model and basis family, from the
      tables tools/convergence_basis.py prints (docs/verification/convergence-basis-tables.md)
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

import h5py
import matplotlib
import numpy as np
from scipy import optimize, special

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G, RHO = 9.81, 1025.0
A, D, L = 4.25, 45.0, 60.0  # cylinder radius, sea depth, length (m)

CYLINDER = """name = "uniform-cylinder"
[environment]
gravity = {g}
sea_depth = {d}
water_density = {rho}
[tower]
length = {L}
caisson_height = 10.0
shaft_bottom = 5.0
inner_liquid_level = 5.0
profile = [[0.0, {a}, 1.0], [{L}, {a}, 1.0]]
[[tower.segment]]
z_from = 0.0
z_to = {L}
density = 2450.0
youngs_modulus = 3.0e10
[soil]
shear_modulus = 5.0e8
poisson_ratio = 0.3333333333333333
foundation_radius = 10.0
[top_body]
mass = 0.0
"""


def wavenumber(omega):
    """k of omega^2 = g k tanh(k d)."""
    return optimize.brentq(lambda k: G * k * np.tanh(k * D) - omega ** 2, 1e-9, 10 * omega ** 2 / G + 10)


def maccamy_fuchs(omega):
    """|F| per metre of wave amplitude: the integral over the depth of 4 rho g cosh kz / (k cosh kd H1'(ka))."""
    k = wavenumber(omega)
    dh1 = special.h1vp(1, k * A)
    return 4 * RHO * G * np.tanh(k * D) / (k ** 2 * abs(dh1))


def plot_maccamy_fuchs(binary, output):
    with tempfile.TemporaryDirectory() as tmp:
        model = os.path.join(tmp, "cylinder.toml")
        with open(model, "w") as f:
            f.write(CYLINDER.format(g=G, d=D, rho=RHO, L=L, a=A))
        h5 = os.path.join(tmp, "hydro.h5")
        subprocess.run([binary, "hydro", model, "--omega-from", "0.1", "--omega-to", "3", "--count", "59",
                        "--no-cache", "-o", h5], check=True, capture_output=True)
        with h5py.File(h5, "r") as f:
            omega = f["/omega"][:]
            x = f["/excitation/horizontal_real"][:, 0] + 1j * f["/excitation/horizontal_imag"][:, 0]
    exact = np.array([maccamy_fuchs(w) for w in omega])
    rel = np.abs(np.abs(x) - exact) / exact
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    ax.plot(omega, exact / 1e6, "k-", label="MacCamy–Fuchs (closed form)")
    ax.plot(omega, np.abs(x) / 1e6, "o", ms=4, mfc="none", label="monotower hydro (Haskind X of ξ₁ = 1)")
    ax.set_ylabel("|F| per m of wave amplitude [MN/m]")
    ax.set_title("Bottom-mounted cylinder a = %.2f m, d = %.0f m: horizontal wave force" % (A, D))
    ax.legend()
    ax2.semilogy(omega, np.maximum(rel, 1e-16), "o-", ms=3)
    ax2.set_ylabel("relative difference")
    ax2.set_xlabel("ω [rad/s]")
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print("%s: max relative difference %.1e" % (output, rel.max()))


def plot_convergence(tables, output):
    series, model = {}, None
    with open(tables, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^(\S+\.toml): reference", line)
            if m:
                model = os.path.basename(m.group(1)).replace(".toml", "")
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if model and len(cells) == 8 and cells[2].isdigit():
                series.setdefault((model, cells[0]), []).append((int(cells[2]), float(cells[7])))
    if not series:
        sys.exit("plot_verification: no tables in " + tables)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (model, basis), pts in sorted(series.items()):
        q, e = zip(*sorted(pts))
        e = [max(x, 1e-14) for x in e]  # round-off: an error of 0 is drawn at the floor
        ax.semilogy(q, e, "o-" if basis == "elements" else "s--", label="%s, %s" % (model, basis))
    ax.set_xlabel("basis functions Q")
    ax.set_ylabel("worst relative error of T1..T4 (floor 1e-14)")
    ax.set_title("Structural periods against the basis size (reference: elements of degree 14)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print("%s: %d series" % (output, len(series)))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("figure", choices=["maccamy-fuchs", "convergence"])
    p.add_argument("input", help="the monotower binary (maccamy-fuchs) or the tables file (convergence)")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    if a.figure == "maccamy-fuchs":
        plot_maccamy_fuchs(a.input, a.output)
    else:
        plot_convergence(a.input, a.output)


if __name__ == "__main__":
    main()
