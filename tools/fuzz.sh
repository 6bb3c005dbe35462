#!/usr/bin/env bash
# Builds the libFuzzer targets with ASan + UBSan (clang, CMake preset `fuzz`) and runs them,
# seeded from the project's scenes, meshes and images plus fuzz/regressions, with an XML
# dictionary for fuzz_scene_xml made from the plugins' sources (build-fuzz/fuzz-work/scene.dict).
#
#   tools/fuzz.sh [SECONDS] [TARGET...]      fuzz each target for SECONDS (default 1200) in fork
#                                            mode, which keeps going after a finding; findings in
#                                            DIR/fuzz-work/TARGET/, one line per target appended
#                                            to DIR/fuzz-work/summary.txt
#   tools/fuzz.sh --smoke SECONDS TARGET...  fuzz each for SECONDS, stopping with status 1 at the
#                                            first finding (the tests' short run)
#   tools/fuzz.sh --replay TARGET...         run every input of fuzz/regressions/TARGET once
#                                            under the sanitizers; status 1 on any report
#   tools/fuzz.sh --hard [INTEGRATOR...]     render every tests/hard scene with each integrator
#                                            (path, volpath) on the sanitized program; status 1
#                                            on any failure
#   tools/fuzz.sh --build-only               only configure and build
# Options before the mode: --dir DIR (the build folder, default build-fuzz), --no-build.
# Targets: scene_xml mesh serialized image volume (C++, libFuzzer) and load_dict (the Python
# module's load_dict, with atheris: the wheel of build/ that tools/setup.sh makes, or of
# RADIANT_WHEELHOUSE, in a venv in DIR/fuzz-work/load_dict/venv; it runs without fork mode, so
# its first finding ends a campaign). Copy each finding into fuzz/regressions/TARGET/ once it is
# fixed, so that the test suite replays it.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
cd "$src"
dir=build-fuzz build=1 mode=campaign
while [ $# -gt 0 ]; do
  case $1 in
    --dir) dir=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    --build-only) mode=build; shift ;;
    --smoke) mode=smoke; shift ;;
    --replay) mode=replay; shift ;;
    --hard) mode=hard; shift ;;
    *) break ;;
  esac
done
seconds=1200
if [[ $mode != replay && $mode != hard && $# -gt 0 ]]; then seconds=$1; shift; fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(scene_xml mesh serialized image volume load_dict)
  [ "$mode" = hard ] && targets=(path volpath)
fi

only_python=1
for t in "${targets[@]}"; do [ "$t" = load_dict ] || only_python=0; done
[[ $mode = build || $mode = hard ]] && only_python=0
if [ "$build" = 1 ] && [ "$only_python" = 0 ]; then
  if ! command -v clang++ >/dev/null; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq clang libclang-rt-14-dev
  fi
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake --preset fuzz -B "$dir" "${launcher[@]}" >/dev/null
  cmake --build "$dir" --target fuzz_targets
fi
[ "$mode" = build ] && exit 0

asan_options=detect_leaks=1:abort_on_error=1
# The targets that read images meet OpenImageIO's leak (tools/lsan.supp); LeakSanitizer matches
# the suppression only on a full stack, which the fast unwinder stops short of (libstdc++ has no
# frame pointers).
asan_options_oiio=$asan_options:fast_unwind_on_malloc=0
export LSAN_OPTIONS=suppressions=$src/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0

# The command that fuzzes or replays a target. load_dict: the Python target in a venv holding
# the module's wheel, NumPy and atheris (offline from the wheelhouse when it has them).
engine() { # target
  if [ "$1" != load_dict ]; then
    echo "$dir/bin/fuzz_$1"
    return
  fi
  local venv=$dir/fuzz-work/load_dict/venv wheels=${RADIANT_WHEELHOUSE:-$src/build/wheelhouse}
  if ! "$venv/bin/python" -c "import atheris, radiant" 2>/dev/null; then
    mkdir -p "$dir/fuzz-work/load_dict"
    python3 -m venv --clear "$venv" >&2
    "$venv/bin/pip" install -q --no-index --find-links "$wheels" radiant numpy atheris >&2 ||
      "$venv/bin/pip" install -q --find-links "$wheels" radiant numpy atheris >&2
  fi
  echo "$venv/bin/python $src/fuzz/load_dict.py"
}

if [ "$mode" = replay ]; then
  for t in "${targets[@]}"; do
    inputs=(fuzz/regressions/"$t"/*)
    echo "fuzz: replaying ${#inputs[@]} input(s) of $t under the sanitizers"
    export ASAN_OPTIONS=$asan_options
    [[ $t = image || $t = scene_xml ]] && ASAN_OPTIONS=$asan_options_oiio
    # libFuzzer runs each file once; a report ends the run with the file's name above it.
    read -r -a run <<<"$(engine "$t")"
    if ! "${run[@]}" -runs=1 "${inputs[@]}"; then
      echo "fuzz: $t: a regression input fails (the last 'Running:' line above names it)"
      status=1
    fi
  done
  exit $status
fi

if [ "$mode" = hard ]; then
  export ASAN_OPTIONS=$asan_options_oiio
  out=$(mktemp -d)
  for scene in tests/hard/*.xml; do
    for integrator in "${targets[@]}"; do
      echo "fuzz: $scene with $integrator on the sanitized program"
      if ! "$dir/bin/radiant" render "$scene" --integrator "$integrator" -o "$out/out.exr" -q; then
        echo "fuzz: $scene with $integrator fails (see above)"
        status=1
      fi
    done
  done
  rm -rf "$out"
  exit $status
fi

# The dictionary for scene files: Mitsuba's elements and attributes, every plugin name (from
# the radiant_add_plugin lines) and every parameter name the sources read, so it cannot fall
# behind the plugins.
mkdir -p "$dir/fuzz-work"
dict=$dir/fuzz-work/scene.dict
{
  for tag in scene shape bsdf emitter sensor film sampler rfilter texture integrator medium \
    phase volume ref default path include integer float boolean string point vector rgb \
    spectrum transform translate rotate scale matrix lookat; do
    printf '"<%s "\n"</%s>"\n' "$tag" "$tag"
  done
  for attr in name value type id version filename x y z angle origin target up; do
    printf '"%s=\\""\n' "$attr"
  done
  printf '"/>"\n"$"\n"<?xml version=\\"1.0\\"?>"\n'
  grep -rhoE 'radiant_add_plugin\([a-z0-9_]+' --include=CMakeLists.txt . | sed 's/.*(//'
  grep -rhoE '(get_[a-z_0-9]+(<[a-z_0-9]+>)?|ignore\(\{|unsupported\(\{)\("[a-z_0-9]+"' \
    --include=*.cpp --include=*.h core materials integrators plugins | grep -oE '"[a-z_0-9]+"$' |
    tr -d '"'
} | sed -E '/^"/!s/.*/"&"/' | sort -u >"$dict"

# Seeds: each target's input is a selector byte and a file.
seed() { # target selector file
  local out=$dir/fuzz-work/$1/corpus
  { printf "\\x$(printf %02x "$2")"; cat "$3"; } >"$out/$(basename "$3").$2"
}
for t in "${targets[@]}"; do
  work=$dir/fuzz-work/$t
  mkdir -p "$work/corpus"
  case $t in
    scene_xml) find scenes tests/hard -name "*.xml" -exec cp {} "$work/corpus/" \; ;;
    mesh) for f in scenes/meshes/*.ply tests/bad/data/*.ply; do seed mesh 0 "$f"; done
          for f in scenes/meshes/*.obj tests/bad/data/*.obj; do seed mesh 1 "$f"; done ;;
    serialized) for i in 0 1 2; do seed serialized $i scenes/meshes/shapes.serialized; done ;;
    image) for f in scenes/textures/*.exr tests/bad/data/*.exr; do seed image 0 "$f"; done
           for f in scenes/textures/*.png tests/bad/data/*.png; do seed image 1 "$f"; done ;;
    volume) for f in tests/hard/volumes/*.vol tests/bad/data/*.vol; do seed volume 0 "$f"; done ;;
    load_dict) ;;
    *) echo "fuzz: unknown target '$t'" >&2; exit 2 ;;
  esac
  cp fuzz/regressions/"$t"/* "$work/corpus/"
  options=(-rss_limit_mb=4096 -max_len=65536 -timeout=30 -artifact_prefix="$work/")
  [ "$t" = scene_xml ] && options+=(-dict="$dict")
  export ASAN_OPTIONS=$asan_options
  [[ $t = image || $t = scene_xml ]] && ASAN_OPTIONS=$asan_options_oiio
  read -r -a run <<<"$(engine "$t")"
  if [ "$mode" = smoke ]; then
    echo "fuzz: $t for $seconds s (stops at the first finding)"
    # A fixed seed: the same inputs in the same order on every run, so a finding recurs.
    if ! "${run[@]}" "$work/corpus" "${options[@]}" -max_total_time="$seconds" \
      -seed=1 -print_final_stats=1; then
      echo "fuzz: $t: finding saved at $(ls -t "$work"/{crash,leak,oom,timeout}-* 2>/dev/null |
        head -1)"
      status=1
    fi
    continue
  fi
  echo "fuzz: $t for $seconds s"
  # Fork mode keeps fuzzing after a finding, so one run reports all it finds (atheris has no
  # fork mode: load_dict stops at its first).
  keep_going=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  [ "$t" = load_dict ] && keep_going=()
  "${run[@]}" "$work/corpus" "${options[@]}" "${keep_going[@]}" -max_total_time="$seconds" \
    >"$work/log.txt" 2>&1 || true
  execs=$(grep -aoE '^#[0-9]+' "$work/log.txt" | tail -1 | tr -d '#')
  found=$(find "$work" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'oom-*' \
    -o -name 'timeout-*' \) | wc -l)
  echo "fuzz: $t: $seconds s, ${execs:-0} executions, $found finding(s) (see $work)" |
    tee -a "$dir/fuzz-work/summary.txt"
done
exit $status
