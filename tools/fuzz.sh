#!/usr/bin/env bash
# Builds the libFuzzer targets with ASan + UBSan (clang, CMake preset `fuzz`, in build-fuzz/)
# and runs each for SECONDS (default 1200), seeded from the project's scenes, meshes and
# images plus fuzz/regressions. Findings land in build-fuzz/fuzz-work/TARGET/; copy each crash
# input into fuzz/regressions/TARGET/ once it is fixed, so that the test suite replays it.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   (targets: scene_xml mesh image volume)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-1200}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_xml mesh image volume)

if ! command -v clang++ >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq clang
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# Seeds: each target's input is a selector byte (even/odd) and a file.
seed() { # target selector file
  local dir=build-fuzz/fuzz-work/$1/corpus
  { printf "\\x$(printf %02x "$2")"; cat "$3"; } >"$dir/$(basename "$3")"
}
for t in "${targets[@]}"; do
  work=build-fuzz/fuzz-work/$t
  mkdir -p "$work/corpus"
  case $t in
    scene_xml) find scenes -name "*.xml" -exec cp {} "$work/corpus/" \; ;;
    mesh) for f in scenes/meshes/*.ply tests/bad/data/*.ply; do seed mesh 0 "$f"; done
          for f in scenes/meshes/*.obj tests/bad/data/*.obj; do seed mesh 1 "$f"; done ;;
    image) for f in scenes/textures/*.exr tests/bad/data/*.exr; do seed image 0 "$f"; done
           for f in scenes/textures/*.png tests/bad/data/*.png; do seed image 1 "$f"; done ;;
    volume) for f in tests/hard/volumes/*.vol tests/bad/data/*.vol; do seed volume 0 "$f"; done ;;
  esac
  cp fuzz/regressions/"$t"/* "$work/corpus/" 2>/dev/null || true
  echo "fuzz: $t for $seconds s"
  # Fork mode keeps fuzzing after a finding, so one run reports all it finds.
  LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp \
    build-fuzz/bin/fuzz_"$t" "$work/corpus" -fork=1 -ignore_crashes=1 -ignore_ooms=1 \
    -ignore_timeouts=1 -max_total_time="$seconds" -rss_limit_mb=4096 -max_len=65536 \
    -timeout=30 -artifact_prefix="$work/" >"$work/log.txt" 2>&1 || true
  execs=$(grep -o '^#[0-9]*' "$work/log.txt" | tail -1 | tr -d '#')
  found=$(find "$work" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'oom-*' \
    -o -name 'timeout-*' \) | wc -l)
  echo "fuzz: $t: $seconds s, ${execs:-0} executions, $found finding(s) (see $work)" |
    tee -a build-fuzz/fuzz-work/summary.txt
done
