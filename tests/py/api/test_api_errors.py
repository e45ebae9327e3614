"""Bad input raises ValueError with the command line's one-line message; numerical failures are a
RuntimeError subclass; a raising progress callback and Ctrl-C stop a simulation."""
import os
import signal
import subprocess
import sys
import time

import pytest

import monotower as mt
from conftest import run_cli

MODEL = "models/draugen.toml"


def cli_message(binary, *args):
    rc, _, err = run_cli(binary, *args, check=False)
    assert rc == 2, err
    line = [x for x in err.splitlines() if x.startswith("error: ")]
    assert len(line) == 1, err
    return line[0][len("error: "):]


def test_bad_value_has_the_cli_message(binary):
    msg = cli_message(binary, "eigen", MODEL, "--set", "soil.shear_modulus=-5")
    with pytest.raises(ValueError) as e:
        mt.load_model(MODEL, overrides={"soil.shear_modulus": -5})
    assert str(e.value) == msg
    assert "\n" not in msg and "soil.shear_modulus" in msg


def test_unknown_key_and_missing_file(binary):
    msg = cli_message(binary, "eigen", MODEL, "--set", "soil.shear_modulu=1")
    with pytest.raises(ValueError) as e:
        mt.load_model(MODEL, overrides={"soil.shear_modulu": 1})
    assert str(e.value) == msg
    msg = cli_message(binary, "simulate", "/nonexistent/run.toml")
    with pytest.raises(ValueError) as e:
        mt.load_scenario("/nonexistent/run.toml")
    assert str(e.value) == msg


def test_bad_scenario_value(binary):
    msg = cli_message(binary, "simulate", "scenarios/draugen-free-decay.toml", "--set", "simulation.duration=-1")
    with pytest.raises(ValueError) as e:
        mt.load_scenario("scenarios/draugen-free-decay.toml", overrides={"simulation.duration": -1})
    assert str(e.value) == msg


def test_error_types():
    assert issubclass(mt.NumericalError, RuntimeError)
    assert issubclass(mt.CheckFailed, RuntimeError)
    with pytest.raises(ValueError):
        mt.eigen(mt.load_model(MODEL), external="panel")


def test_progress_callback_exception_stops_the_run():
    s = mt.load_scenario("scenarios/draugen-free-decay.toml", overrides={"simulation.duration": 2000})

    class Stop(Exception):
        pass

    seen = []

    def progress(fraction, text):
        seen.append(fraction)
        if fraction > 0.1:
            raise Stop(text)

    with pytest.raises(Stop):
        mt.simulate(s, progress=progress, error_estimates=False)
    assert 0.1 < seen[-1] < 0.3  # stopped at the first call past 10 %, not at the end


def test_ctrl_c_interrupts_a_simulation():
    # A fresh process: SIGINT once the integration reports progress; Python's KeyboardInterrupt must end it.
    code = (
        "import sys, monotower as mt\n"
        "s = mt.load_scenario('scenarios/draugen-free-decay.toml', overrides={'simulation.duration': 2e4})\n"
        "def p(f, t):\n"
        "    print('progress', flush=True)\n"
        "mt.simulate(s, progress=p, error_estimates=False)\n"
        "print('finished', flush=True)\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=os.environ)
    assert proc.stdout.readline().strip() == "progress"
    t0 = time.time()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert "KeyboardInterrupt" in err, err
    assert "finished" not in out
    assert time.time() - t0 < 30


def test_the_gil_is_released_during_long_work(tmp_path):
    # A fresh hydro database (cache=False: the Trefftz solves, about a second) in a thread: the main
    # thread keeps running Python meanwhile only if the call released the GIL (held, it would count 0).
    import threading
    model = mt.load_model(MODEL)
    done = threading.Event()

    def work():
        mt.eigen(model, error_estimates=False, cache=False)
        done.set()

    t = threading.Thread(target=work)
    counted = 0
    t.start()
    time.sleep(0.05)
    while not done.is_set():
        counted += 1
        time.sleep(0.001)
    t.join()
    assert counted > 20, counted


def test_mode_shapes_reach_numpy_without_a_copy():
    e = mt.eigen(mt.load_model(MODEL), modes=3, error_estimates=False)
    w = e.structural_shapes
    assert not w.flags["OWNDATA"] and w.base is not None  # a view of the Eigen matrix pybind11 moved out
    assert w.flags["F_CONTIGUOUS"]
