#!/usr/bin/python3
"""Fitting the soil shear modulus G_s of Draugen to a "measured" first eigenperiod.

THE MEASUREMENT IS SYNTHETIC: T1_measured is monotower's own T1 at G_s = 3.1e8 N/m^2 (a value chosen
for this example, not a field measurement), so the fit must recover 3.1e8. With a real record, put its
identified first period (e.g. from `monotower verify` of a measured decay, or an operational modal
analysis) in its place. T1 falls monotonically with G_s (fig. 8), so a bracketing root finder (scipy's
brentq on log G_s) finds the one G_s that matches; each evaluation is one eigen-analysis of the model with
the override, reading the shared hydro database's panels (interpolated=True).
Writes output/examples/fit_soil_modulus.png.
"""
import math
import warnings

import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import brentq

import monotower as mt
from _common import MODELS, output, say

MODEL = MODELS / "draugen.toml"
G_SYNTHETIC = 3.1e8  # N/m^2: the "truth" behind the synthetic measurement


def t1(g):
    with warnings.catch_warnings():  # the bracket's ends lie outside G_s's usual range: said once, here
        warnings.simplefilter("ignore")
        m = mt.load_model(MODEL, overrides={"soil.shear_modulus": g})
    return mt.eigen(m, modes=1, error_estimates=False, interpolated=True).structural_periods[0]


def main():
    t1_measured = t1(G_SYNTHETIC)  # synthetic, see the banner
    calls = []

    def residual(log_g):
        t = t1(math.exp(log_g))
        calls.append((math.exp(log_g), t))
        return t - t1_measured

    log_g = brentq(residual, math.log(1e7), math.log(1e10), xtol=1e-12, rtol=1e-12)
    g = math.exp(log_g)
    say(f"synthetic T1 = {t1_measured:.6f} s -> G_s = {g:.6e} N/m^2 "
        f"(truth {G_SYNTHETIC:.6e}, relative error {abs(g / G_SYNTHETIC - 1):.1e}, {len(calls)} eigen-analyses)")
    # brentq stops within its xtol on log G_s; the model is smooth in G_s, so the truth is recovered
    # to far better than any real measurement of T1 would allow.
    assert abs(g / G_SYNTHETIC - 1) < 1e-6
    gs = np.logspace(7, 10, 25)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(gs, [t1(x) for x in gs], "k-", label="T1(G_s), monotower")
    ax.axhline(t1_measured, c="tab:red", ls="--", label="synthetic measured T1")
    ax.semilogx([c[0] for c in calls], [c[1] for c in calls], "o", ms=3, label="root finder's evaluations")
    ax.axvline(g, c="tab:blue", lw=0.8)
    ax.set(xlabel="G_s (N/m$^2$)", ylabel="T1 (s)", title="Fitting G_s to a first period (synthetic)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(output("fit_soil_modulus.png"))


if __name__ == "__main__":
    main()
