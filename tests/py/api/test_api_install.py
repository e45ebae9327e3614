"""`cmake --install` puts the package where Debian's python3 finds it under the prefix
(<prefix>/lib/python3.X/dist-packages), and it imports and runs in a fresh process with only that path
(no build tree on PYTHONPATH): the module finds the stage libraries in <prefix>/lib by its RPATH."""
import os
import subprocess
import sys
import sysconfig


def test_import_from_install_prefix(tmp_path):
    build = os.environ["MONOTOWER_BUILD_DIR"]
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True, capture_output=True)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = prefix / "lib" / version / "dist-packages"
    assert (site / "monotower" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import monotower as mt, sys\n"
            "assert mt.__file__.startswith(sys.argv[1]), mt.__file__\n"
            "e = mt.eigen(mt.load_model(sys.argv[2]), modes=2, error_estimates=False)\n"
            "print(e.structural_periods[0])\n")
    model = prefix / "share" / "monotower" / "models" / "draugen.toml"
    p = subprocess.run([sys.executable, "-c", code, str(site), str(model)], env=env, capture_output=True,
                       text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert 3.0 < float(p.stdout) < 5.0  # a period of Draugen (4.06 s in the build tree): the run worked
