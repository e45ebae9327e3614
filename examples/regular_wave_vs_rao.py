#!/usr/bin/python3
"""A regular-wave run (scenarios/draugen-regular-wave.toml: H = 5 m, T = 10 s, 1 % modal damping) against
its frequency-domain transfer function from rao: after the ramp and the transient, the tip displacement
is Re{H_tip(omega) c exp(-i omega t)}, c the wave component's complex amplitude at the axis (the run's
/wave/components/amplitude; same time convention as rao). The time-domain model keeps the modes above
the scenario's cut-off period and fits the radiation kernel by a state space, rao solves the full basis
at omega: their steady amplitudes agree to the truncation and fit (the tests hold the per-cent level:
tests/test_wave_response.cpp). Writes output/examples/regular_wave_vs_rao.png.
"""
import matplotlib.pyplot as plt
import numpy as np

import monotower as mt
from _common import SCENARIOS, output, say


def main():
    run = mt.simulate(SCENARIOS / "draugen-regular-wave.toml", error_estimates=False)
    omega = run["wave/components/omega"][0]
    c = complex(*run["wave/components/amplitude"][0])  # m, Re and Im
    r = mt.rao(run.scenario.model, [omega])
    t, tip = run.time, run["tip/displacement"]
    steady = np.real(r.tip[0] * c * np.exp(-1j * omega * t))
    late = t > t[-1] - 200.0  # the last 200 s: ramp (100 s) and transient long gone
    amp_run = 0.5 * (tip[late].max() - tip[late].min())
    amp_rao = abs(r.tip[0] * c)
    say(f"omega = {omega:.4f} rad/s: steady tip amplitude {amp_run:.5f} m (simulate) against "
        f"{amp_rao:.5f} m (rao), ratio {amp_run / amp_rao:.4f}")
    assert abs(amp_run / amp_rao - 1) < 0.02, "the time-domain run and rao disagree by more than 2 %"
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, tip, "k-", lw=0.8, label="simulate: tip displacement")
    ax.plot(t[late], steady[late], "r--", lw=1, label="rao: Re{H c exp(-i omega t)}")
    ax.set(xlabel="t (s)", ylabel="tip displacement (m)", title="Regular wave H = 5 m, T = 10 s")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(output("regular_wave_vs_rao.png"))


if __name__ == "__main__":
    main()
