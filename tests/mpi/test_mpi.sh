#!/usr/bin/env bash
# The distributed render (docs/distributed.md) under Open MPI's mpirun on this machine.
#   test_mpi.sh BUILD SOURCE WORK CASE
# CASE: identical_path, identical_ptracer, identical_others, photons, power, progressive,
# killed, stopped_worker, stopped_root, scene_error. Each mpirun is bounded by its --timeout.
set -uo pipefail
build=$1 src=$2 work=$3 case=$4
radiant=$build/bin/radiant
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# --bind-to none: Open MPI binds each rank to a core by default, which leaves TBB one thread.
mpi() { # RANKS TIMEOUT ARGS...
  local n=$1 t=$2
  shift 2
  mpirun --oversubscribe --allow-run-as-root --bind-to none --timeout "$t" -np "$n" "$@"
}
failed=0
check() { # DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; failed=1; fi
}
same() { idiff -fail 0 -warn 0 "$1" "$2" >/dev/null; }
cbox=$src/scenes/cornell-box.xml
caustic=$src/scenes/validation/caustic-small.xml
# A copy of the Cornell box whose integrator is wrapped in OUTER (moment, aov), meshes found.
wrapped() { # OUTER-OPEN-TAG
  sed -e "s|<integrator type=\"path\">|$1<integrator type=\"path\">|" \
    -e 's|</integrator>|</integrator></integrator>|' \
    -e "s|value=\"meshes/|value=\"$src/scenes/meshes/|" "$cbox"
}

# identical INTEGRATOR SCENE RANKS... : one process at 2 threads against each rank count at 1
# and 2 threads per rank.
identical() {
  local integrator=$1 scene=$2
  shift 2
  "$radiant" render "$scene" -D res=32 --spp 16 --integrator "$integrator" --threads 2 -o one.exr -q ||
    { echo "FAILED: $integrator in one process"; failed=1; return; }
  for n in "$@"; do
    for t in 1 2; do
      rm -f many.exr
      mpi "$n" 120 "$radiant" render "$scene" -D res=32 --spp 16 --integrator "$integrator" \
        --threads "$t" -o many.exr -q
      check "$integrator: $n rank(s) x $t thread(s) bit-identical to one process" same one.exr many.exr
    done
  done
}

case $case in
identical_path)
  identical path "$cbox" 1 2 3
  # Messages cut into 1000-byte fragments (tile sums are 32 kB and more) join to the same image.
  RADIANT_TEST_MPI_FRAGMENT=1000 mpi 3 120 -x RADIANT_TEST_MPI_FRAGMENT "$radiant" render "$cbox" \
    -D res=32 --spp 16 --integrator path --threads 2 -o fragments.exr -q
  check "path: 3 ranks with messages in 1000-byte fragments bit-identical" same one.exr fragments.exr
  ;;
identical_ptracer) identical ptracer "$cbox" 1 2 3 ;;
identical_others)
  for integrator in volpath volpathmis direct whitted; do identical "$integrator" "$cbox" 2 3; done
  wrapped '<integrator type="moment">' >moment.xml
  wrapped '<integrator type="aov"><string name="aovs" value="dd:depth,nn:sh_normal"/>' >aov.xml
  identical moment moment.xml 2 3
  identical aov aov.xml 2 3
  # radiosity renders on rank 0 alone, and says so.
  rad=$src/scenes/cornell-box-radiosity.xml
  "$radiant" render "$rad" -D res=32 --spp 4 -o one.exr -q
  mpi 2 300 "$radiant" render "$rad" -D res=32 --spp 4 -o two.exr 2>rad.log
  check "radiosity: 2 ranks bit-identical to one process" same one.exr two.exr
  check "radiosity: rank 0 renders alone, with an info line" \
    grep -q "radiosity does not render across ranks: rank 0 renders alone" rad.log
  ;;
photons)
  # The maps (their sizes and digests in the log), SPPM's radii and counts (its render state)
  # and the image.
  stored='[0-9]+ photons stored (from [0-9]+ emitted|per pass)|digest [0-9a-f]+'
  for integrator in photonmapper sppm; do
    args=(render "$caustic" -D res=32 --spp 4 --integrator "$integrator" --checkpoint 1000)
    "$radiant" "${args[@]}" --threads 2 -o one.exr 2>one.log
    mpi 2 300 "$radiant" "${args[@]}" --threads 1 -o two.exr 2>two.log
    check "$integrator: 2 ranks bit-identical to one process" same one.exr two.exr
    check "$integrator: 2 ranks store the photons one process stores ($(grep -cE "$stored" two.log) lines)" \
      diff <(grep -oE "$stored" one.log) <(grep -oE "$stored" two.log)
    check "$integrator: the other rank took work items" \
      grep -qE 'work items taken by rank: [0-9]+, [1-9]' two.log
    if [ "$integrator" = sppm ]; then
      check "sppm: 2 ranks end with the radii, counts and flux of one process" \
        cmp one.exr.state two.exr.state
    fi
  done
  ;;
power)
  # The reference test's scene and Mitsuba reference, 3 ranks; the colour of rank 2's work items
  # dropped (their weight kept) or merged twice must be rejected.
  wrapped '<integrator type="moment">' >moment.xml
  ref=(--ref-var "$src/scenes/refs/cornell-box-var.exr" "$src/scenes/refs/cornell-box.exr")
  render3() { # OUT FAULT
    RADIANT_TEST_MPI_FAULT=$2 mpi 3 300 -x RADIANT_TEST_MPI_FAULT "$radiant" render moment.xml \
      -D res=64 -D filter=box -D max_depth=6 --spp 256 --pass-spp 16 --threads 1 -o "$1" 2>"$1.log"
  }
  "$radiant" render moment.xml -D res=64 -D filter=box -D max_depth=6 --spp 256 --pass-spp 16 \
    -o one.exr -q
  render3 clean.exr ""
  render3 dropped.exr drop:2
  render3 twice.exr twice:2
  check "3 ranks bit-identical to one process" same one.exr clean.exr
  check "the 3-rank render passes against Mitsuba" "$radiant" compare clean.exr "${ref[@]}"
  for f in dropped twice; do
    check "rank 2 took work items ($f)" grep -qE 'taken by rank: [0-9]+, [0-9]+, [1-9]' "$f.exr.log"
    check "rank 2's blocks $f: rejected" bash -c "! '$radiant' compare $f.exr ${ref[*]}"
  done
  ;;
progressive)
  args=(render "$cbox" -D res=32 -D filter=box --integrator path)
  "$radiant" "${args[@]}" --spp 16 -o one.exr -q
  mpi 2 120 "$radiant" "${args[@]}" --spp 7 --threads 1 --checkpoint 1000 -o part.exr -q
  "$radiant" "${args[@]}" --spp 7 --checkpoint 1000 -o part1.exr -q
  check "a 2-rank checkpoint holds one process's state" cmp part.exr.state part1.exr.state
  mpi 3 120 "$radiant" "${args[@]}" --spp 16 --threads 1 --resume part.exr.state -o resumed.exr -q
  check "3 ranks resuming a 2-rank checkpoint: bit-identical to one process" same one.exr resumed.exr
  mpi 2 120 "$radiant" "${args[@]}" --spp 1000000 --threads 1 --time 2 -o timed.exr -q
  check "a time budget ends a 2-rank render, rank 0 writing the image" \
    bash -c "iinfo -v timed.exr | grep -q 'radiant:stopped_by: \"time\"'"
  # SPPM interrupted through rank 1 mid-pass: only whole passes count, so its state is one
  # process's after as many passes.
  sargs=(render "$caustic" -D res=32 --integrator sppm --checkpoint 1000)
  mpi 2 120 "$radiant" "${sargs[@]}" --spp 100000 --threads 1 -o cut.exr -q &
  job=$!
  sleep 3
  for p in $(pgrep -f "radiant render .*cut.exr"); do
    grep -qz "^OMPI_COMM_WORLD_RANK=1\$" "/proc/$p/environ" 2>/dev/null && kill -INT "$p"
  done
  wait $job
  passes=$(iinfo -v cut.exr | grep -oE 'radiant:spp: "?[0-9]+' | grep -oE '[0-9]+$')
  check "sppm: an interrupt through rank 1 ends the render ($passes passes)" test "${passes:-0}" -gt 0
  "$radiant" "${sargs[@]}" --spp "${passes:-1}" -o whole.exr -q
  check "sppm: the interrupted 2-rank state is one process's after $passes passes" \
    cmp cut.exr.state whole.exr.state
  ;;
killed | stopped_worker | stopped_root)
  # A long render; after 3 s one rank is killed or stopped.
  victim=1
  [ "$case" = stopped_root ] && victim=0
  signal=STOP
  [ "$case" = killed ] && signal=KILL
  start=$(date +%s)
  mpi 3 120 "$radiant" render "$cbox" -D res=64 --spp 1000000 --threads 1 -o "$work/out.exr" \
    >log.txt 2>&1 &
  job=$!
  sleep 3
  pid=
  for p in $(pgrep -f "radiant render .*$work/out.exr"); do
    grep -qz "^OMPI_COMM_WORLD_RANK=$victim\$" "/proc/$p/environ" 2>/dev/null && pid=$p
  done
  check "rank $victim found" test -n "$pid"
  stopped_at=$(date +%s)
  [ -n "$pid" ] && kill -s "$signal" "$pid"
  wait $job
  status=$?
  ended=$(($(date +%s) - stopped_at))
  # Whatever is left of the job, stopped or not.
  pkill -KILL -f "radiant render .*$work/out.exr"
  cat log.txt
  check "the job exits non-zero (status $status)" test "$status" -ne 0
  check "no file at the output path" test ! -e "$work/out.exr"
  if [ "$signal" = STOP ]; then
    check "the other ranks end within 30 s of the stop (took ${ended} s)" test "$ended" -le 30
    check "radiant's error line names rank $victim" \
      grep -q "radiant: error: rank $victim stopped responding" log.txt
    check "radiant's error line printed once" test "$(grep -c 'radiant: error:' log.txt)" -eq 1
  fi
  echo "($(($(date +%s) - start)) s)"
  ;;
scene_error)
  echo '<scene version="3.0.0"><shape type="sphere"><float name="radius" value="-x"/></shape></scene>' >bad.xml
  mpi 3 60 "$radiant" render bad.xml -o out.exr >log.txt 2>&1
  status=$?
  cat log.txt
  check "a scene error ends 3 ranks non-zero (status $status)" test "$status" -ne 0
  check "radiant's error line printed once" test "$(grep -c 'radiant: error:' log.txt)" -eq 1
  check "no file at the output path" test ! -e out.exr
  ;;
*)
  echo "test_mpi.sh: unknown case '$case'"
  exit 2
  ;;
esac
exit $failed
