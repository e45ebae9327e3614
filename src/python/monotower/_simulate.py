"""simulate and campaign: time-domain runs and parameter studies with their results as numpy arrays."""
import warnings

from . import _core


class Simulation:
    """One time-domain run (as `monotower simulate`), held in memory.

    run[name] (or run.datasets[name]) is every dataset of the HDF5 file `monotower simulate` writes, by the
    same name without the leading "/" ("time" (samples,) s, "tip/displacement" (samples,) m,
    "modal/structural" (samples, modes) m, "eigen/coupled_periods" s, "loads/base_shear" N, ...), as
    numpy float64 arrays in the file's shapes (string datasets as lists of str); run.units[name] is its
    SI unit, the file's `units` attribute. run.names() lists them. run.write(path, csv=False) writes that
    file; run.verify() runs the checks that fit the run (as simulate --verify) and returns a dict with
    "passed", "checks" (why these), "spectral", "waves" and the spectral report (JSON text)."""

    def __init__(self, handle, datasets, units, scenario):
        self._handle = handle
        self.datasets = datasets
        self.units = units
        self.scenario = scenario

    def __getitem__(self, name):
        return self.datasets[name.lstrip("/")]

    def __contains__(self, name):
        return name.lstrip("/") in self.datasets

    def names(self):
        return sorted(self.datasets)

    @property
    def time(self):
        """Sample times, s, (samples,)."""
        return self.datasets["time"]

    @property
    def solver(self):
        """The integrator's statistics, one line."""
        return self._handle.solver

    def write(self, path, csv=False):
        """Writes the run's HDF5 file (atomically) and, with csv, the time histories as CSV beside it."""
        self._handle.write(str(path), csv)

    def verify(self):
        return self._handle.verify()

    def __repr__(self):
        return f"<monotower.Simulation {self.scenario.name}: {len(self.time)} samples, {len(self.datasets)} datasets>"


def simulate(scenario, external="trefftz", internal="trefftz", error_estimates=True, hydro=None, cache=True,
             progress=None):
    """Runs a scenario (a monotower.Scenario, or anything load_scenario takes) as `monotower simulate`
    and returns a Simulation (see its docstring: every time history of the HDF5 file, same names, units).

    progress: None or callable(fraction, text), called about 50 times during the integration (fraction
    0..1); an exception it raises stops the run and is raised here. Ctrl-C stops the integration
    (KeyboardInterrupt). error_estimates: the estimated errors of the coupled periods
    (eigen/coupled_period_errors), as the command line. Raises ValueError for bad input and
    monotower.NumericalError when the integration stops early."""
    from ._inputs import load_scenario

    if not isinstance(scenario, _core.Scenario):
        scenario = load_scenario(scenario)
    handle, datasets, units, notices = _core._simulate(scenario, external, internal, error_estimates,
                                                       "" if hydro is None else str(hydro), cache, progress)
    for n in notices:
        if n.startswith("warning: "):
            warnings.warn(n[len("warning: "):], stacklevel=2)
    return Simulation(handle, datasets, units, scenario)


class CampaignResult:
    """A campaign's samples and statistics (the datasets of the file `monotower campaign` writes).

    inputs (samples, p) and outputs (samples, k), float64, NaN for a failed sample; input_names,
    input_units, output_names, output_units (lists of str); ok (samples,) bool; failed: {index: reason};
    statistics: {"count", "mean", "std", "q05", "q50", "q95" (k,) in the outputs' units, "spearman"
    (k, p), "histogram/edges" (k, bins + 1), "histogram/counts" (k, bins)}; datasets, units: every dataset."""

    def __init__(self, datasets, units):
        self.datasets, self.units = datasets, units
        self.inputs = datasets["inputs/values"]
        self.outputs = datasets["outputs/values"]
        self.input_names, self.input_units = datasets["inputs/names"], datasets["inputs/units"]
        self.output_names, self.output_units = datasets["outputs/names"], datasets["outputs/units"]
        self.ok = datasets["status"][:, 0] == 1.0
        idx = datasets.get("failed/index", [])
        reasons = datasets.get("failed/reason", [])
        self.failed = {int(i): r for i, r in zip(idx, reasons)}
        self.statistics = {k[len("statistics/"):]: v for k, v in datasets.items() if k.startswith("statistics/")}

    def output(self, name):
        """The column of one output, (samples,)."""
        return self.outputs[:, self.output_names.index(name)]

    def __repr__(self):
        return f"<monotower.CampaignResult {len(self.inputs)} samples, outputs {self.output_names}>"


def campaign(file, jobs=1, output=None, hydro=None, cache=True, csv=False, progress=None):
    """Runs a campaign file (as `monotower campaign FILE -j jobs`) and returns a CampaignResult.

    output: the campaign HDF5 file to write (and its journal, resumed as on the command line); None: a
    temporary one, removed. Bad input raises ValueError before any sample runs; a failed sample is
    recorded in result.failed, as in the file. progress: None or callable(fraction, text), called about
    every 0.2 s; Ctrl-C (KeyboardInterrupt) or an exception it raises stops the campaign after the running
    samples (with `output` given, its journal keeps them and a later call resumes)."""
    datasets, units = _core._campaign(str(file), int(jobs), "" if output is None else str(output),
                                      "" if hydro is None else str(hydro), cache, csv, progress)
    return CampaignResult(datasets, units)
