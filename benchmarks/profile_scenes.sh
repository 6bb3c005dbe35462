#!/usr/bin/env bash
# Where the time goes: `perf record` of one-thread renders of every list scene that
# tools/bench_vs_mitsuba.py times, summarised as one Markdown row per scene (shares of the
# samples by library, and the three hottest functions).
#
#   benchmarks/profile_scenes.sh [SPP] [NAME...]     (default 256 spp, every scene)
set -euo pipefail
cd "$(dirname "$0")/.."
spp=${1:-256}
shift || true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| scene | Embree | core | plugins | libm | other | hottest functions |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
while read -r name file rest; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  case "$rest" in *radiant-ref*|*whitted*|*integrator=*|*ref=*) continue ;; esac
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  defines=()
  for kv in $rest; do [[ $kv == !* ]] || defines+=(-D "$kv"); done
  perf record -q -F 1999 -o "$work/perf.data" -- build/bin/radiant render "$file" "${defines[@]}" \
    --spp "$spp" --threads 1 -q -o "$work/out.exr" >/dev/null 2>&1
  perf report -i "$work/perf.data" --no-children -g none --sort dso,symbol \
    --stdio 2>/dev/null | grep "%" | grep -v "^#" | sort -t% -k1 -gr >"$work/report.txt"
  share() { awk -v pat="$1" '$2 ~ pat { s += $1 } END { printf "%.0f%%", s }' "$work/report.txt"; }
  top=$(head -3 "$work/report.txt" | awk '{ sub(/radiant::/, "", $4); print $4 " " $1 }' |
    paste -sd, | sed 's/,/, /g')
  other=$(awk '$2 !~ /embree|libradiant-core|\.so$|libm/ { s += $1 } END { printf "%.0f%%", s }' \
    "$work/report.txt")
  plugins=$(awk '$2 ~ /^[a-z_0-9]+\.so$/ { s += $1 } END { printf "%.0f%%", s }' "$work/report.txt")
  echo "| $name | $(share embree) | $(share libradiant-core) | $plugins | $(share '^libm') | $other | $top |"
done <scenes/validation/list.txt
