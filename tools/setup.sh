#!/usr/bin/env bash
# README's first command: install the missing Debian packages, configure and build into build/,
# then run the main job on the embedded default. Usage: bash tools/setup.sh [--no-run]
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(g++ cmake ninja-build pkg-config libeigen3-dev libsundials-dev libhdf5-dev hdf5-tools libfmt-dev
          catch2 libtomlplusplus-dev libcli11-dev libfftw3-dev
          python3-numpy python3-scipy python3-matplotlib python3-h5py
          python3-xarray python3-h5netcdf  # xarray + h5netcdf: tests/py/test_exchange_files.py opens the Capytaine export
          python3-sphinx python3-myst-parser furo  # the manual (docs/, tools/docs.sh, CTest label docs)
          pybind11-dev python3-pybind11 python3-dev python3-pytest)  # the Python module monotower (src/python)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
# The executable, and the Python module when CMake found pybind11 (MONOTOWER_PYTHON=AUTO): after this
# command `PYTHONPATH=build/python /usr/bin/python3 -c "import monotower"` works (docs/guide/python.md).
targets=(monotower)
if cmake --build build --target help 2>/dev/null | grep "monotower_python" >/dev/null; then targets+=(monotower_python); fi
cmake --build build --target "${targets[@]}"

if [ "${1:-}" != "--no-run" ]; then
  # The main job, end to end: the Draugen free decay (output/draugen-free-decay.h5), its spectral check
  # against the direct eigenvalues (exit 1 if a mode fails; the pictures are drawn all the same), the
  # eigen-analysis with the mode shapes, and the pictures (output/*.png).
  status=0
  ./build/monotower simulate scenarios/draugen-free-decay.toml --verify || status=$?
  [ "$status" -le 1 ] || exit "$status"
  ./build/monotower eigen models/draugen.toml -o output/draugen-eigen.h5
  /usr/bin/python3 tools/plot_time_history.py output/draugen-free-decay.h5
  /usr/bin/python3 tools/plot_spectrum.py output/draugen-free-decay.h5
  /usr/bin/python3 tools/plot_modes.py output/draugen-eigen.h5
  exit "$status"
fi
