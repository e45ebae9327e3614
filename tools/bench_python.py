#!/usr/bin/python3
"""Benchmark of the Python module against the command line (issue 21, item 4): medians of N whole-process
runs (default 3), each run's wall time and peak resident memory (getrusage of the child), with the load
average before and after. Warm cache: a private $MONOTOWER_CACHE filled by one untimed run first.

  eigen          `monotower eigen MODEL --json` vs a process that imports monotower and calls eigen once;
                 and the per-call time of eigen in one process after the first call (median of 20 calls)
  campaign       `monotower campaign FILE -j 2 -q` vs monotower.campaign(FILE, jobs=2)
  jonswap        `monotower simulate scenarios/draugen-jonswap.toml` (3 h at 20 Hz) vs monotower.simulate

Usage (from the repository, after building with the module):
  tools/bench_python.py [--runs N] [--build build] [--only eigen,campaign,jonswap]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile


def child(cmd, env):
    """stdout of one untimed run (a warm-up, or a process that prints its own timings)."""
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"bench: {' '.join(cmd)}: exit {p.returncode}: {p.stderr[-500:]}")
    return p.stdout


def measured(cmd, env, runs):
    # each measurement in its own wrapper process so that ru_maxrss is that run's own peak
    walls, peaks = [], []
    for _ in range(runs):
        wrap = [sys.executable, "-c",
                "import resource, subprocess, sys, time\n"
                "t = time.perf_counter(); p = subprocess.run(sys.argv[1:], capture_output=True)\n"
                "w = time.perf_counter() - t\n"
                "if p.returncode: sys.stderr.write(p.stderr.decode()[-800:]); sys.exit(p.returncode)\n"
                "print(w, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0)\n", *cmd]
        p = subprocess.run(wrap, env=env, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"bench: {' '.join(cmd)}: exit {p.returncode}: {p.stderr}")
        w, m = map(float, p.stdout.split())
        walls.append(w), peaks.append(m)
    return statistics.median(walls), statistics.median(peaks), walls


def report(name, cli, py):
    print(f"{name:10s} CLI    median {cli[0]:7.3f} s  peak {cli[1]:7.1f} MB  runs {', '.join(f'{w:.3f}' for w in cli[2])}")
    print(f"{'':10s} Python median {py[0]:7.3f} s  peak {py[1]:7.1f} MB  runs {', '.join(f'{w:.3f}' for w in py[2])}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--build", default="build")
    ap.add_argument("--only", default="eigen,campaign,jonswap")
    a = ap.parse_args()
    binary = os.path.abspath(os.path.join(a.build, "monotower"))
    env = dict(os.environ, PYTHONPATH=os.path.abspath(os.path.join(a.build, "python")),
               MONOTOWER_CACHE=tempfile.mkdtemp(prefix="monotower-bench-cache-"))
    py = sys.executable
    only = a.only.split(",")
    print(f"load average before: {os.getloadavg()}, {os.cpu_count()} cores")
    if "eigen" in only:
        model = "models/draugen.toml"
        code = "import sys, monotower as mt; mt.eigen(mt.load_model(sys.argv[1]))"
        child([binary, "eigen", model, "--json"], env)  # fills the cache
        report("eigen", measured([binary, "eigen", model, "--json"], env, a.runs),
               measured([py, "-c", code, model], env, a.runs))
        per_call = ("import sys, time, statistics, monotower as mt\n"
                    "m = mt.load_model(sys.argv[1]); mt.eigen(m); mt.eigen(m, error_estimates=False)\n"
                    "for est in (True, False):\n"
                    "    t = []\n"
                    "    for _ in range(20):\n"
                    "        s = time.perf_counter(); mt.eigen(m, error_estimates=est); t.append(time.perf_counter() - s)\n"
                    "    print(f'eigen per call after the first, error_estimates={est}: median '\n"
                    "          f'{1e3 * statistics.median(t):.1f} ms (20 calls, one process)')\n")
        print(child([py, "-c", per_call, model], env).rstrip())
    if "campaign" in only:
        f = "scenarios/campaigns/draugen-uncertainty.toml"
        out = tempfile.mkdtemp(prefix="monotower-bench-")
        code = "import sys, monotower as mt; mt.campaign(sys.argv[1], jobs=2)"
        child([binary, "campaign", f, "-j", "2", "-q", "-o", os.path.join(out, "warm.h5")], env)
        cli = []
        for k in range(a.runs):  # a fresh output each time: a finished campaign would resume, not run
            cli.append(measured([binary, "campaign", f, "-j", "2", "-q", "-o", os.path.join(out, f"c{k}.h5")], env, 1))
        report("campaign", (statistics.median(c[0] for c in cli), statistics.median(c[1] for c in cli),
                            [c[0] for c in cli]), measured([py, "-c", code, f], env, a.runs))
    if "jonswap" in only:
        sc = "scenarios/draugen-jonswap.toml"
        out = tempfile.mkdtemp(prefix="monotower-bench-")
        code = "import sys, monotower as mt; mt.simulate(sys.argv[1]).write(sys.argv[2])"
        child([binary, "simulate", sc, "-o", os.path.join(out, "warm.h5")], env)
        report("jonswap", measured([binary, "simulate", sc, "-o", os.path.join(out, "cli.h5")], env, a.runs),
               measured([py, "-c", code, sc, os.path.join(out, "py.h5")], env, a.runs))
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
