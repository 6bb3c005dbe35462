#!/usr/bin/env bash
# Runs `radiant converge --mitsuba` on every scene of scenes/validation/list.txt (with
# `whitted` beside `path` on the !whitted scenes) and writes
# the plots and the time-to-error table to docs/validation/ (needs the tools venv).
#   bash tools/validation_report.sh [BUDGET_SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-10}
out=docs/validation
mkdir -p "$out"
table="$out/time-to-error.md"
{
  echo "| scene | renderer | relMSE 1e-2 | relMSE 1e-3 |"
  echo "| --- | --- | --- | --- |"
} > "$table"
grep -v '^#' scenes/validation/list.txt | while read -r name file rest; do
  [ -n "$name" ] || continue
  defines=()
  mitsuba=(--mitsuba --mitsuba-variants scalar_rgb,llvm_ad_rgb)
  integrators=()
  ref=$name
  for kv in $rest; do
    case $kv in
      '!ref='*) ref=${kv#!ref=} ;;  # another scene's reference
      '!integrator='*) integrators=(--integrators "${kv#!integrator=}") ;;
      '!'*) ;;
      *) defines+=(-D "$kv") ;;
    esac
  done
  # Mitsuba 3 cannot render the models whose reference radiant made itself.
  [[ " $rest " == *" !radiant-ref "* ]] && mitsuba=()
  # Where Whitted's transport is exact, it is timed beside the path tracer.
  [[ " $rest " == *" !whitted "* ]] && integrators=(--integrators path,whitted)
  dir=$(mktemp -d)
  build/bin/radiant converge "$file" --ref "scenes/refs/$ref.exr" --ref-var "scenes/refs/$ref-var.exr" \
    --budget "$budget" "${mitsuba[@]}" "${integrators[@]}" -o "$dir" "${defines[@]}" > "$dir/log.txt"
  cp "$dir/converge.png" "$out/$name.png"
  grep ': relMSE 1e-2 in' "$dir/log.txt" | while IFS= read -r line; do
    who=${line%%:*}
    rest=${line#*: relMSE 1e-2 in }
    echo "| $name | $who | ${rest%%, 1e-3 in *} | ${rest##*, 1e-3 in } |" >> "$table"
  done
  rm -rf "$dir"
done
cat "$table"
