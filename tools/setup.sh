#!/usr/bin/env bash
# Installs what radiant needs from Debian 12's packages (only what is missing), then configures
# and builds radiant in ./build, and packages the Python module of that build as a wheel in
# build/wheelhouse (with the pytest, NumPy and atheris wheels its tests and its fuzz target
# install offline). Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev libopencolorio-dev
  libtbb-dev libgtest-dev libpugixml-dev libcli11-dev libboost-dev libfmt-dev
  libassimp-dev libnanoflann-dev libbenchmark-dev zlib1g-dev libpng-dev python3-venv python3-dev pybind11-dev
  clang libclang-rt-14-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# The venv that builds the wheel (scikit-build-core) and whose Python the module is built for.
venv=build/python-venv
if ! "$venv/bin/python" -c "import scikit_build_core, pytest, numpy" 2>/dev/null; then
  mkdir -p build
  python3 -m venv --clear "$venv"
  "$venv/bin/pip" install -q scikit-build-core pytest numpy
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE="$PWD/$venv/bin/python" \
  -DRADIANT_MPI=ON
cmake --build build

# The wheel packages build/ as it is (not isolated, so the CMake cache is kept; nothing is
# compiled again); the tests install it with pytest and NumPy from build/wheelhouse alone.
rm -f build/wheelhouse/radiant-*.whl
"$venv/bin/pip" wheel -q . --no-build-isolation --no-deps -w build/wheelhouse -C build-dir=build \
  -C cmake.define.RADIANT_TESTS=ON -C cmake.define.RADIANT_BENCHMARKS=ON -C cmake.define.RADIANT_MPI=ON
ls build/wheelhouse/pytest-*.whl build/wheelhouse/numpy-*.whl build/wheelhouse/atheris-*.whl \
  >/dev/null 2>&1 || "$venv/bin/pip" download -q -d build/wheelhouse pytest numpy atheris
