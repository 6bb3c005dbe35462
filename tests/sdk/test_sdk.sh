#!/bin/bash
# The SDK end to end: install radiant into a fresh prefix, build the out-of-tree plugin template
# against it, render the template's scene with its plugins, and run `radiant test-plugin` on
# them; a broken copy of the template BSDF (cosine sampling, uniform pdf) must fail it.
# Usage: test_sdk.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
radiant=$prefix/bin/radiant

build_template() { # SOURCE BUILD
    cmake -S "$1" -B "$2" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" > "$2.log"
    cmake --build "$2" >> "$2.log"
}

build_template "$src/examples/plugin-template" "$work/template"
"$radiant" render "$src/examples/plugin-template/scenes/example.xml" \
    --plugin-path "$work/template/plugins" -q -o "$work/example.exr"
test -s "$work/example.exr"
"$radiant" test-plugin example_diffuse --plugin-path "$work/template/plugins"
"$radiant" test-plugin example_direct --plugin-path "$work/template/plugins"

cp -r "$src/examples/plugin-template" "$work/broken-src"
good='static float pdf_of(Vector3f wo) { return warp::square_to_cosine_hemisphere_pdf(wo); }'
bad='static float pdf_of(Vector3f wo) { return wo.z > 0 ? 0.5f * InvPi : 0.f; }'
grep -qF "$good" "$work/broken-src/src/example_diffuse.cpp"
sed -i "s|$good|$bad|" "$work/broken-src/src/example_diffuse.cpp"
build_template "$work/broken-src" "$work/broken"
if "$radiant" test-plugin example_diffuse --plugin-path "$work/broken/plugins" > "$work/broken.txt"; then
    echo "test-plugin accepted a BSDF whose pdf is not its sampling density"
    cat "$work/broken.txt"
    exit 1
fi
grep -q "chi-square.*FAIL" "$work/broken.txt"
echo "SDK: installed, template built and checked, broken copy rejected"
