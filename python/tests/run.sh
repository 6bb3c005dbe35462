#!/usr/bin/env bash
# ctest's python.pytest: the wheel that tools/setup.sh made goes into a fresh venv from
# build/wheelhouse alone (no rebuild, no registry), then pytest runs the module's tests.
# pytest's exit code 5 (no test collected) is a failure.
set -euo pipefail
python=$1
build=$(cd "$2" && pwd)
tests=$(cd "$(dirname "$0")" && pwd)
shopt -s nullglob
wheels=("$build"/wheelhouse/radiant-*.whl)
if [ ${#wheels[@]} -ne 1 ]; then
  echo "python.pytest: expected one radiant wheel in $build/wheelhouse, found ${#wheels[@]}" \
    "(bash tools/setup.sh makes it)"
  exit 1
fi
venv=$build/python-test-venv
"$python" -m venv --clear "$venv"
"$venv/bin/pip" install -q --no-index --find-links "$build/wheelhouse" radiant pytest
cd "$build"
set +e
RADIANT_SOURCE_DIR=$(dirname "$(dirname "$tests")") RADIANT_PROGRAM=$build/bin/radiant \
  "$venv/bin/python" -m pytest -p no:cacheprovider -q "$tests"
rc=$?
if [ $rc -eq 5 ]; then
  echo "python.pytest: pytest collected no test"
  exit 1
fi
exit $rc
