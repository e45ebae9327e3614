#!/usr/bin/python3
"""A campaign's histograms: scenarios/campaigns/draugen-uncertainty.toml (Monte Carlo over G_s, the
caisson's E, M_p and z_Cp; its distributions are ILLUSTRATIVE, see the file) with 200 of its 1000 samples
(the file's own seed; a copy with `samples` changed, its model path made absolute), run through the API,
and the histograms of its outputs with the 5 %, 50 % and 95 % quantiles the campaign file holds.
Writes output/examples/campaign_histograms.png.
"""
import tomllib

import matplotlib.pyplot as plt
import numpy as np

import monotower as mt
from _common import SCENARIOS, output, say

SAMPLES = 200


def main():
    source = SCENARIOS / "campaigns" / "draugen-uncertainty.toml"
    study = tomllib.loads(source.read_text())
    study["sampling"]["samples"] = SAMPLES
    study["model"] = str((source.parent / study["model"]).resolve())
    copy = output("draugen-uncertainty-200.toml")
    copy.write_text(mt.to_toml(study))
    c = mt.campaign(copy, jobs=2)
    say(f"{len(c.inputs)} samples, {len(c.failed)} failed; outputs {c.output_names}")
    k = len(c.output_names)
    fig, axes = plt.subplots(1, k, figsize=(3.2 * k, 3), squeeze=False)
    for j, ax in enumerate(axes[0]):
        x = c.outputs[c.ok, j]
        ax.hist(x, bins=25, color="tab:blue", alpha=0.8)
        for q in ("q05", "q50", "q95"):
            ax.axvline(c.statistics[q][j], c="k", ls=":" if q != "q50" else "-", lw=0.8)
        ax.set(xlabel=f"{c.output_names[j]} ({c.output_units[j]})", ylabel="samples")
        # the file's median is the median of the samples (numpy's default is the same type-7 rule)
        assert abs(np.median(x) - c.statistics["q50"][j]) <= 1e-12 * abs(np.median(x))
    fig.tight_layout()
    fig.savefig(output("campaign_histograms.png"))


if __name__ == "__main__":
    main()
