#!/usr/bin/env bash
# Renders the references of the scenes marked !radiant-ref in scenes/validation/list.txt
# (models Mitsuba 3 lacks) with radiant itself, into scenes/refs/NAME.exr (mean) and
# NAME-var.exr (per-sample variance) as tools/make_refs.py does for Mitsuba: `radiant render`
# with the scene's path tracer replaced by `path_cosine` (the same path tracer, but paths
# continue in cosine-weighted directions weighted by eval, so the BSDFs' own sample and pdf
# are never used) inside `moment`, at many samples and a seed the reference test does not
# use. The test renders with `path`, which samples the BSDFs, so a BSDF whose sampling, pdf
# and weights disagree with its eval fails it; errors in eval itself (the model) are in both
# and cancel: a self-consistency check, not a validation. The scenes may only use
# reflecting, non-delta BSDFs. Needs the build (build/bin/radiant and
# build/tests/plugins/reference/path_cosine.so) and oiiotool (Debian's openimageio-tools).
#   bash tools/make_radiant_refs.sh [NAME...] [--spp N]
set -euo pipefail
cd "$(dirname "$0")/.."
spp=16384
seed=7919
names=()
while [ $# -gt 0 ]; do
  case $1 in
    --spp) spp=$2; shift 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
found=0
while read -r name file rest; do
  [[ -n $name && $name != \#* && " $rest " == *" !radiant-ref "* ]] || continue
  if [ ${#names[@]} -gt 0 ] && [[ " ${names[*]} " != *" $name "* ]]; then continue; fi
  found=1
  defines=() kvs=()
  for kv in $rest; do [[ $kv == !* ]] || { defines+=(-D "$kv"); kvs+=("$kv"); }; done
  # The moment-wrapped copy sits beside the scene, so relative file names still resolve.
  wrapped="$(dirname "$file")/.$name-moment.xml"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp" "$wrapped"' EXIT
  sed -e 's|<integrator type="path">|<integrator type="moment"><integrator type="path_cosine">|' \
      -e '0,/<\/integrator>/s||</integrator></integrator>|' "$file" > "$wrapped"
  start=$(date +%s)
  build/bin/radiant render "$wrapped" --spp "$spp" --seed "$seed" "${defines[@]}" \
    --plugin-path build/tests/plugins/reference -o "$tmp/moment.exr" --quiet
  meta=(--attrib "radiant:reference" "radiant path_cosine (eval only) in moment, not Mitsuba: self-consistency"
        --attrib "radiant:scene" "$file" --attrib "radiant:defines" "${kvs[*]}")
  oiiotool "$tmp/moment.exr" --ch R,G,B "${meta[@]}" -d float -o "scenes/refs/$name.exr"
  # Per-sample variance: (m2 - mean^2) * n / (n - 1), clamped at 0 against rounding.
  oiiotool "$tmp/moment.exr" --ch m2.R,m2.G,m2.B --chnames R,G,B \
    "$tmp/moment.exr" --ch R,G,B --dup --mul --sub \
    --mulc "$(awk "BEGIN { print $spp / ($spp - 1) }")" --clamp:min=0 "${meta[@]}" -d float \
    -o "scenes/refs/$name-var.exr"
  rm -rf "$tmp" "$wrapped"
  trap - EXIT
  echo "$name: $spp spp, seed $seed, in $(( $(date +%s) - start )) s"
done < scenes/validation/list.txt
[ $found -eq 1 ] || { echo "no !radiant-ref scene matches ${names[*]:-}" >&2; exit 1; }
