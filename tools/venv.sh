#!/usr/bin/env bash
# Creates .venv with the Python tools: Mitsuba 3 (reference renders; its scalar_rgb variant
# needs no GPU, its llvm_ad_rgb variant Debian's libLLVM), NumPy, matplotlib (plots) and flip-evaluator (FLIP error images).
# Prints the venv's python on success. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if ! python3 -c "import venv, ensurepip" 2>/dev/null; then
  $sudo apt-get install -y -qq python3-venv
fi
# libLLVM for Mitsuba's llvm_* variants (Dr.Jit loads it at run time).
dpkg -s libllvm15 >/dev/null 2>&1 || $sudo apt-get install -y -qq libllvm15
[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -r tools/requirements.txt
echo "$PWD/.venv/bin/python"
