#!/usr/bin/env bash
# relMSE against the Mitsuba reference at equal spp for each sampler, on reference scenes of
# scenes/validation/list.txt: the scene's <sampler type="independent"> swapped for each
# sampler (a copy beside the scene, removed afterwards), rendered with several seeds, relMSE
# from `radiant compare`, averaged over the seeds. Writes one line per scene, spp and sampler.
# The spp goes through the scene's `spp` default, so each sampler rounds it as its constructor
# does (orthogonal: to a prime's square; ldsampler: to a power of four).
#
#     [SAMPLERS="independent stratified"] tools/sampler_relmse.sh BUILD_DIR "SCENE DEFINES..." SPP...
# e.g. tools/sampler_relmse.sh build "constant-sphere max_depth=6" 16 64
set -euo pipefail
build=$1
read -r name defines <<<"$2"
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
file=$(awk -v n="$name" '$1 == n { print $2 }' "$root/scenes/validation/list.txt")
samplers=${SAMPLERS:-"independent stratified multijitter ldsampler orthogonal"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; rm -f "$root/${file%.xml}".sampler-*.xml' EXIT
for spp in "$@"; do
    for sampler in $samplers; do
        copy="$root/${file%.xml}.sampler-$sampler.xml"
        sed "s/<sampler type=\"independent\">/<sampler type=\"$sampler\">/" "$root/$file" >"$copy"
        total=0
        for seed in 1 2 3 4; do
            args=()
            for d in $defines; do args+=(-D "$d"); done
            "$build/bin/radiant" render "$copy" "${args[@]}" -D spp="$spp" --seed "$seed" -q -o "$tmp/r.exr"
            rel=$("$build/bin/radiant" compare "$tmp/r.exr" "$root/scenes/refs/$name.exr" \
                --ref-var "$root/scenes/refs/$name-var.exr" | sed -n 's/.*relMSE \([^,]*\),.*/\1/p')
            total=$(awk -v a="$total" -v b="$rel" 'BEGIN { print a + b }')
        done
        awk -v n="$name" -v s="$spp" -v m="$sampler" -v t="$total" \
            'BEGIN { printf "%s %s spp %s: relMSE %.4g\n", n, s, m, t / 4 }'
    done
done
