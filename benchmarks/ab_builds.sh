#!/usr/bin/env bash
# Compares two builds' speed on list scenes: each run renders a scene with both builds at the
# same time, one on each of the first two cores (taskset), swapping cores between runs, so that
# both see the same machine (a shared machine's load moves both alike). Prints one-thread user
# CPU seconds per run.
#
#   benchmarks/ab_builds.sh BASE NEW SPP RUNS NAME...
#
# BASE and NEW are build folders (with bin/ and lib/, e.g. a copy of build/ made before a
# change); each build runs with its own lib/ first on the library path, since a build's RUNPATH
# names the folder it was built in.
set -euo pipefail
[ $# -ge 5 ] || { sed -n 2,12p "$0"; exit 2; }
base=$(cd "$1" && pwd) new=$(cd "$2" && pwd) spp=$3 runs=$4
shift 4
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for name in "$@"; do
  line=$(grep -v '^#' scenes/validation/list.txt | awk -v n="$name" '$1 == n')
  [ -n "$line" ] || { echo "ab_builds: no list scene '$name'" >&2; exit 2; }
  file=$(awk '{print $2}' <<<"$line")
  args=()
  for kv in $(awk '{for (i = 3; i <= NF; ++i) print $i}' <<<"$line"); do
    [[ $kv == !* ]] || args+=(-D "$kv")
  done
  times_a="" times_b=""
  for r in $(seq "$runs"); do
    core_a=$((r % 2)) core_b=$((1 - r % 2))
    pids=()
    for x in a b; do
      dir=$base core=$core_a
      [ $x = b ] && dir=$new core=$core_b
      LD_LIBRARY_PATH=$dir/lib /usr/bin/time -f %U -o "$work/$x.time" taskset -c "$core" \
        "$dir/bin/radiant" render "$file" "${args[@]}" --spp "$spp" --threads 1 -q \
        -o "$work/$x.exr" &
      pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p"; done
    times_a+=" $(tail -1 "$work/a.time")" times_b+=" $(tail -1 "$work/b.time")"
  done
  echo "$name: base$times_a | new$times_b"
done
