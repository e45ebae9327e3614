"""monotower.campaign against `monotower campaign` (the same runner): inputs, outputs and statistics equal
the CLI's file bit for bit, at -j 2 as at -j 1 (samples are independent), in the documented shapes; the
statistics' mean is the mean of the outputs (numpy, 1e-12 relative)."""
import h5py
import numpy as np

import monotower as mt
from conftest import run_cli

CAMPAIGN = """
name = "api-soil"
model = "{model}"
[sampling]
method = "grid"
[[parameter]]
key = "soil.shear_modulus"
from = 1.0e8
to = 1.0e9
count = 6
spacing = "log"
[outputs]
keep = ["structural_periods[0:2]", "coupled_periods[0]"]
"""


def test_campaign_equals_the_cli(binary, tmp_path):
    import os
    f = tmp_path / "c.toml"
    f.write_text(CAMPAIGN.format(model=os.path.abspath("models/draugen.toml")))
    out = tmp_path / "cli.h5"
    run_cli(binary, "campaign", f, "-o", out, "-q")
    c = mt.campaign(f, jobs=2)
    assert c.inputs.shape == (6, 1) and c.outputs.shape == (6, 3)
    assert c.input_names == ["soil.shear_modulus"] and len(c.output_names) == 3
    assert c.ok.all() and not c.failed
    with h5py.File(out) as h:
        assert np.array_equal(c.inputs, h["inputs/values"][()])
        assert np.array_equal(c.outputs, h["outputs/values"][()])
        assert np.array_equal(c.statistics["mean"], h["statistics/mean"][()])
    assert np.allclose(c.statistics["mean"], c.outputs.mean(axis=0), rtol=1e-12, atol=0)
    assert c.units["outputs/values"] is not None


def test_a_raising_progress_stops_and_the_journal_resumes(binary, tmp_path):
    import os
    import pytest
    f = tmp_path / "c.toml"
    f.write_text(CAMPAIGN.format(model=os.path.abspath("models/draugen.toml")).replace("count = 6", "count = 40"))
    out = tmp_path / "api.h5"

    class Stop(Exception):
        pass

    calls = []

    def progress(fraction, text):
        calls.append(fraction)
        raise Stop(text)

    with pytest.raises(Stop):
        mt.campaign(f, output=out, progress=progress)
    journal = str(out) + ".journal"
    assert os.path.exists(journal) and not out.exists()  # stopped before the end: the journal is left
    assert len(calls) == 1 and calls[0] < 1.0
    c = mt.campaign(f, output=out)  # resumes
    cli = tmp_path / "cli.h5"
    run_cli(binary, "campaign", f, "-o", cli, "-q")
    with h5py.File(cli) as h:
        assert np.array_equal(c.outputs, h["outputs/values"][()])
