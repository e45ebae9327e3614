"""monotower: coupled dynamics of sea-based gravity monotowers (Faltinsen & Timokha 2016) from Python.

The same pipelines as the command line ``monotower`` (src/run/), with the results as numpy arrays in SI
units::

    import monotower as mt
    model = mt.load_model("models/draugen.toml", overrides={"soil.shear_modulus": 2.456e8})
    e = mt.eigen(model)                      # e.structural_periods (s), e.structural_shapes on e.z ...
    h = mt.hydro(model, [0.5, 1.0])          # h["A"]: (n_omega, Q, Q) kg ...
    r = mt.rao(model, np.linspace(0.2, 3, 100), heights=[20.0])
    run = mt.simulate(mt.load_scenario("scenarios/draugen-free-decay.toml"))
    run["tip/displacement"], run.units["tip/displacement"], run.write("out.h5"), run.verify()
    c = mt.campaign("scenarios/campaigns/draugen-uncertainty.toml", jobs=2)

Errors: bad input raises ValueError with the command line's one-line message (file, key, value, rule);
a numerical failure raises monotower.NumericalError (a RuntimeError); Ctrl-C stops a simulation
(KeyboardInterrupt). Long calls release the GIL. The hydro database is the command line's: the cache
($MONOTOWER_CACHE, else $XDG_CACHE_HOME/monotower, else ~/.cache/monotower) unless cache=False, or the
file given as hydro=. See docs/guide/python.md.
"""
from ._core import CheckFailed, Model, NumericalError, Scenario, __version__, forget_hydro
from ._inputs import load_model, load_scenario, to_toml
from ._analysis import EigenResult, RaoResult, eigen, hydro, rao
from ._simulate import CampaignResult, Simulation, campaign, simulate

__all__ = [
    "CampaignResult", "CheckFailed", "EigenResult", "Model", "NumericalError", "RaoResult", "Scenario",
    "Simulation", "__version__", "campaign", "eigen", "forget_hydro", "hydro", "load_model", "load_scenario", "rao",
    "simulate", "to_toml",
]
