#!/usr/bin/python3
"""Faltinsen & Timokha (2016), figures 8-13, from a loop over the Python API (the campaign files
scenarios/campaigns/fig08..fig13 are the same studies for the command line).

  fig. 8   structural T1, T2 of Draugen against the soil shear modulus G_s (sloshing T_s1..3 dashed)
  fig. 9   coupled T_c1..T_c6 with the structural and sloshing periods against G_s
  fig. 10  T1, T_s1, T_c1, T_c2 against G_s with a lighter top body, M_p = 2.0e7 kg
  fig. 11  T1 against the top body's radius of gyration r_g for z_Cp = 2 ... 23 m
  fig. 12  T1 against z_Cp for M_p = 1.7 ... 2.8e7 kg
  fig. 13  the sample gravity monopile (Appendix B): T1, T_s1, T_c1, T_c2 against G_s

Every model of a figure shares its hydrodynamic inputs (soil and top body do not enter them), so the loop
reads one hydro database, through its interpolation panels (interpolated=True, as `campaign` does).
Writes output/examples/fig08.png ... fig13.png. Run: PYTHONPATH=build/python /usr/bin/python3 examples/paper_figures.py
"""
import matplotlib.pyplot as plt
import numpy as np

import monotower as mt
from _common import MODELS, output, say

G = np.logspace(7, 9, 16)  # N/m^2 (the campaign files use 30 points)


def periods(model_file, **overrides):
    m = mt.load_model(model_file, overrides=overrides)
    return mt.eigen(m, modes=6, error_estimates=False, interpolated=True)


def against_soil(model_file, name, title, structural, coupled, sloshing, **fixed):
    rows = [periods(model_file, **fixed, **{"soil.shear_modulus": g}) for g in G]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k in range(structural):
        ax.semilogx(G, [r.structural_periods[k] for r in rows], "k-", label=f"T{k + 1}")
    for k in range(coupled):
        ax.semilogx(G, [r.coupled_periods[k] for r in rows], "o", ms=3, label=f"T_c{k + 1}")
    for k in range(sloshing):
        ax.axhline(rows[0].sloshing_periods[k], ls="--", c="grey", lw=0.8)
    ax.set(xlabel="G_s (N/m$^2$)", ylabel="period (s)", title=title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(output(name))
    plt.close(fig)
    say(f"{name}: T1 = {rows[0].structural_periods[0]:.3f} .. {rows[-1].structural_periods[0]:.3f} s over G_s")
    return rows


def t1_curves(model_file, name, title, xlabel, key, xs, family_key, family, label):
    """T1 against `key` over xs, one curve per value of `family_key` (figures 11 and 12)."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for v in family:
        t1 = [periods(model_file, **{family_key: v, key: x}).structural_periods[0] for x in xs]
        ax.plot(xs, t1, "-o", ms=3, label=label.format(v))
    ax.set(xlabel=xlabel, ylabel="T1 (s)", title=title)
    ax.legend(fontsize=7)
    fig.savefig(output(name))
    plt.close(fig)
    say(name)


def main():
    draugen, monopile = MODELS / "draugen.toml", MODELS / "monopile.toml"
    against_soil(draugen, "fig08.png", "Fig. 8: Draugen, structural periods", 2, 0, 3)
    against_soil(draugen, "fig09.png", "Fig. 9: Draugen, coupled periods", 3, 6, 3)
    against_soil(draugen, "fig10.png", "Fig. 10: M_p = 2.0e7 kg", 1, 2, 1, **{"top_body.mass": 2.0e7})
    t1_curves(draugen, "fig11.png", "Fig. 11: T1 against the radius of gyration", "r_g (m)",
              "top_body.radius_of_gyration", np.linspace(10, 40, 7), "top_body.centre_of_gravity",
              (2.0, 5.0, 10.0, 13.75, 18.0, 23.0), "z_Cp = {:g} m")
    t1_curves(draugen, "fig12.png", "Fig. 12: T1 against the centre of gravity", "z_Cp (m)",
              "top_body.centre_of_gravity", np.linspace(0, 25, 6), "top_body.mass",
              (1.7e7, 2.0e7, 2.3e7, 2.6e7, 2.8e7), "M_p = {:.2g} kg")
    rows = against_soil(monopile, "fig13.png", "Fig. 13: gravity monopile", 1, 2, 1)
    # The soil stiffens the tower: T1 falls monotonically with G_s (figures 8 and 13).
    t1 = [r.structural_periods[0] for r in rows]
    assert all(a > b for a, b in zip(t1, t1[1:])), t1


if __name__ == "__main__":
    main()
