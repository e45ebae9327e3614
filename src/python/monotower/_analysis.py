"""eigen, hydro, rao: the command line's eigen, hydro and rao pipelines as numpy arrays (SI units)."""
import warnings

import numpy as np

from . import _core


class EigenResult:
    """The eigen report of one model (as `monotower eigen MODEL --json`, plus the mode shapes).

    Arrays (numpy, float64; n = modes asked for, m = coupled modes reported, s = sloshing modes, nz = grid):
      structural_periods        (n,)  s   undamped periods of (57): structure with added mass, no sloshing
      structural_period_errors  (n,)  1   estimated relative discretisation errors (NaN: not estimated)
      coupled_periods           (m,)  s   coupled periods of (58) (structure + sloshing)
      coupled_period_errors     (m,)  1
      coupled_kinds             list of m str: "structural", "sloshing" or "mixed"
      coupled_sloshing_energy_share (m,) 1  share of the kinetic energy in the sloshing modes
      sloshing_periods          (s,)  s   natural sloshing periods of (63)
      sloshing_period_errors    (s,)  1
      heave_period, heave_dry_period  float, s  T_c0 (root of (40); NaN without heave) and T0
      z                         (nz,) m   height above the seabed: 0, 1, 2, ... m and L
      structural_shapes         (n, nz)  m^-1/2  W(z) per structural mode, normalised int W^2 dz = 1
      coupled_shapes            (m, nz)  m^-1/2  structural part W_c(z) of each coupled mode, int W^2 dz = 1
    Methods: json() (the text of `eigen --json`), table() (the printed table), write(path) (the HDF5 file
    of `eigen -o`)."""

    def __init__(self, run):
        self._run = run
        for name in ("structural_periods", "structural_period_errors", "coupled_periods",
                     "coupled_period_errors", "coupled_kinds", "coupled_sloshing_energy_share",
                     "sloshing_periods", "sloshing_period_errors", "heave_period", "heave_dry_period",
                     "heave_period_error", "basis_size"):
            setattr(self, name, getattr(run, name))
        self.error_estimate = run.error_estimate  # one line: the richer discretisation ("" if none)
        self._shapes = {}

    def _shape(self, name):  # evaluated on first use (a loop over periods does not pay for them)
        if name not in self._shapes:
            self._shapes[name] = getattr(self._run, name)
        return self._shapes[name]

    z = property(lambda self: self._shape("z"), doc="(nz,) m: 0, 1, 2, ... m and L")
    structural_shapes = property(lambda self: self._shape("structural_shapes"),
                                 doc="(n, nz) m^-1/2: W(z) per structural mode, int W^2 dz = 1")
    coupled_shapes = property(lambda self: self._shape("coupled_shapes"),
                              doc="(m, nz) m^-1/2: structural part W_c(z) per coupled mode, int W^2 dz = 1")

    def json(self):
        return self._run.json()

    def table(self):
        return self._run.table()

    def write(self, path):
        """The HDF5 file `monotower eigen -o path` writes (mode shapes, periods; written atomically)."""
        self._run.write(str(path))

    def __repr__(self):
        t = ", ".join(f"{x:.4g}" for x in self.structural_periods[:4])
        return f"<monotower.EigenResult T = {t}, ... s>"


def eigen(model, modes=8, external="trefftz", internal="trefftz", error_estimates=True, hydro=None,
          cache=True, interpolated=False, max_error=1e-3):
    """The undamped eigenperiods of a model (as `monotower eigen`): an EigenResult (see its docstring for the
    arrays, their shapes and units).

    modes: structural modes reported (1..100, default 8, as --modes); external, internal: "strip" |
    "trefftz" hydrodynamic levels; error_estimates: the richer discretisation behind the estimated errors
    (False halves the cost, as --no-error-estimate); hydro: a database file (as --hydro); cache: read and
    fill the hydro cache (False: as --no-cache); interpolated: the sigma^2 iterations read A(sigma) from the
    database's interpolation panels instead of exact solves, as `sweep` and `campaign` do (True: a loop
    over many models that share the hydro inputs, e.g. a soil or top-body study, costs milliseconds per
    model instead of fresh solves; the panels' accuracy is 1e-9 relative in A, HydroDatabase.hpp);
    max_error: a period whose estimated relative error exceeds it gets a Python warning saying what to
    change in the model (as eigen --max-error)."""
    run = _core._eigen(model, modes, external, internal, error_estimates, _path(hydro), cache, interpolated)
    for w in run.too_coarse(float(max_error)):
        warnings.warn(w, stacklevel=2)
    return EigenResult(run)


def hydro(model, omega, external="trefftz", internal="trefftz", hydro=None, cache=True):
    """The frequency-domain hydrodynamic coefficients over the model's basis (Q functions, weights in m),
    through the same database and cache as `monotower hydro`: exact solves at each omega.

    omega: angular frequencies, rad/s (a float or a sequence of n values > 0). Returns a dict of numpy
    arrays: "omega" (n,) rad/s; "A" (n, Q, Q) kg, added mass A(omega); "B" (n, Q, Q) kg/s, radiation
    damping B(omega); "X" (n, Q) complex N/m, Haskind excitation per metre of wave amplitude (shape (0, Q)
    without excitation: strip level or no sea); "A33" (n,) kg, "B33" (n,) kg/s, "X3" (n,) complex N/m,
    heave; "A0", "Ainf" (Q, Q) kg, A(0) and A(infinity); "origin" (file, cache or computed), "level"."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    return _core._hydro(model, list(w), external, internal, _path(hydro), cache)


class RaoResult:
    """Transfer functions per metre of wave amplitude (as `monotower rao`; time factor exp(-i omega t),
    incident wave along +y with elevation Re{exp(-i omega t)} at the axis). Arrays (n = frequencies,
    h = heights, Q = basis functions), complex unless said:
      omega (n,) rad/s (float); tip (n,) m/m; tip_acceleration (n,) m/s^2/m; wall_elevation (n,) m/m (inner
      free surface at the shaft wall); heave (n,) m/m; base_shear (n,) N/m, overturning_moment (n,) N m/m
      (soil reactions; zeros on rigid soil, base_loads False); heights (h,) m (float); bending_moment
      (n, h) N m/m (E I W''); section_shear (n, h) N/m and section_moment (n, h) N m/m (equilibrium of the
      part above z); excitation (n, Q) N/m; excitation_heave (n,) N/m; equilibrium (float): the largest
      relative difference of the base loads from global equilibrium.
    With a sea state: wave_spectrum (n,) m^2 s/rad, sea_state (str), share_on_grid (float), channels:
    {name: {"units", "spectrum" (n,), "std", "significant", "zero_crossing_period", "most_probable_maximum"}}.
    """

    def __init__(self, d):
        self.__dict__.update(d)

    def __repr__(self):
        return f"<monotower.RaoResult {len(self.omega)} frequencies {self.omega[0]:.4g}..{self.omega[-1]:.4g} rad/s>"


def rao(model, omega, heights=(), soil_dashpots=False, sea_state=None, duration=10800.0, internal="trefftz",
        hydro=None, cache=True):
    """The frequency-domain wave response (as `monotower rao`): a RaoResult (see its docstring).

    omega: angular frequencies, rad/s (n values > 0); heights: section heights z, m (bending moment and
    section loads); soil_dashpots: the foundation's radiation damping (elastic soil); sea_state:
    "jonswap:hs=H,tp=T[,gamma=G]" | "pierson-moskowitz:hs=H,tp=T" for response spectra and statistics
    over `duration` s. The external level is Trefftz (radiation damping and excitation)."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    d = _core._rao(model, list(w), [float(z) for z in heights], soil_dashpots, sea_state or "", float(duration),
                   internal, _path(hydro), cache)
    return RaoResult(d)


def _path(p):
    return "" if p is None else str(p)
