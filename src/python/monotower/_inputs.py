"""load_model, load_scenario: a file, TOML text or a dict, with overrides (the command line's --set)."""
import math
import os
import warnings

from . import _core


def _value_text(v):
    """A Python value as the TOML value text of one --set override (floats round-trip: repr)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value_text(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value_text(x)}" for k, x in v.items()) + "}"
    try:  # numpy scalars
        return _value_text(v.item())
    except AttributeError:
        raise ValueError(f"{v!r}: a TOML value must be a bool, number, string, list or dict") from None


def _key(k):
    k = str(k)
    return k if k and all(c.isalnum() or c in "_-" for c in k) else _value_text(k)


def to_toml(d):
    """The TOML text of a dict: top-level values first, then one [table] per dict value (nested dicts and
    lists of dicts as inline tables). load_model(dict) and load_scenario(dict) use it."""
    lines, tables = [], []
    for k, v in d.items():
        (tables if isinstance(v, dict) else lines).append((k, v))
    out = [f"{_key(k)} = {_value_text(v)}" for k, v in lines]
    for k, t in tables:
        out.append(f"\n[{_key(k)}]")
        out.extend(f"{_key(kk)} = {_value_text(vv)}" for kk, vv in t.items())
    return "\n".join(out) + "\n"


def _source(source, label):
    """(text or path, is_text, label) of a path, TOML text or dict."""
    if isinstance(source, dict):
        return to_toml(source), True, label or "(dict)"
    if isinstance(source, os.PathLike):
        source = os.fspath(source)
    if not isinstance(source, str):
        raise ValueError(f"{source!r}: give a file path, TOML text or a dict")
    if "\n" in source or "=" in source:
        return source, True, label or "(string)"
    return source, False, source


def _overrides(overrides):
    if not overrides:
        return []
    items = overrides.items() if isinstance(overrides, dict) else overrides
    return [(str(k), _value_text(v)) for k, v in items]


def load_model(source, overrides=None, label=None):
    """A checked model.

    source: a file path (str or os.PathLike), TOML text (a str holding a newline or '=') or a dict of the
    file's tables ({"tower": {...}, "soil": {...}, ...}); overrides: {key: value} as the command line's
    --set key=value ("soil.shear_modulus": 2.456e8, "tower.segment[0].youngs_modulus": 7e10); label: the
    name of a text or dict in messages (relative paths inside it start at its folder).
    Returns a monotower.Model; model.toml is its full TOML after the overrides. Raises ValueError with the
    command line's one-line message for bad input. The loader's warnings become Python warnings."""
    text, is_text, name = _source(source, label)
    m = _core._load_model(text, is_text, name, _overrides(overrides))
    for w in m.warnings:
        warnings.warn(w, stacklevel=2)
    return m


def load_scenario(source, overrides=None, label=None):
    """A checked scenario (as `monotower simulate SCENARIO --set ...`).

    source: a file path, TOML text or a dict; the scenario's `model` path is relative to the scenario's
    folder (for text or a dict: to `label`'s folder, else the working directory). overrides: scenario keys
    ("simulation.duration": 600) and model keys under "model." ("model.soil.shear_modulus": 2e8).
    Returns a monotower.Scenario (scenario.toml, scenario.model). Raises ValueError for bad input."""
    text, is_text, name = _source(source, label)
    s = _core._load_scenario(text, is_text, name, _overrides(overrides))
    for w in s.model.warnings:
        warnings.warn(w, stacklevel=2)
    return s
