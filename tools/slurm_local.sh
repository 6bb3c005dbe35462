#!/usr/bin/env bash
# Runs examples/slurm/render.sbatch on a one-node Slurm cluster made on this machine (Debian's
# slurm-wlm and munge, installed when missing; configuration, state and logs in a temporary
# folder), and checks that the job's image is bit-identical to a one-process render:
#
#   bash tools/slurm_local.sh [BUILD]      (default build/, as tools/setup.sh makes it)
#
# It starts munged when none runs, and a slurmctld and slurmd that it stops at the end. Not part
# of the test suite, which must not start system daemons; docs/distributed.md has its result.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq slurm-wlm munge
fi
if ! pgrep -x munged >/dev/null; then
  $sudo mkdir -p /run/munge && $sudo chown munge:munge /run/munge
  $sudo -u munge munged
fi

work=$(mktemp -d)
export SLURM_CONF=$work/slurm.conf
node=$(hostname -s)
cat >"$SLURM_CONF" <<EOF
ClusterName=radiant-local
SlurmctldHost=$node
SlurmUser=$(id -un)
AuthType=auth/munge
MpiDefault=pmix
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/slurmd
StateSaveLocation=$work/state
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
mkdir -p "$work/slurmd" "$work/state"
stop() {
  [ -f "$work/slurmd.pid" ] && $sudo kill "$(cat "$work/slurmd.pid")" 2>/dev/null
  [ -f "$work/slurmctld.pid" ] && $sudo kill "$(cat "$work/slurmctld.pid")" 2>/dev/null
  true
}
trap stop EXIT
$sudo env SLURM_CONF="$SLURM_CONF" slurmctld -i
$sudo env SLURM_CONF="$SLURM_CONF" slurmd
for _ in $(seq 30); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo

cd "$work"
scene=$src/scenes/cornell-box.xml
args=(-D res=64 --spp 64)
"$build/bin/radiant" render "$scene" "${args[@]}" -o one.exr -q
# Two ranks on the one node, one thread each.
RADIANT=$build/bin/radiant sbatch --wait --nodes=1 --ntasks-per-node=2 --output="$work/job.log" \
  "$src/examples/slurm/render.sbatch" "$scene" "$work/job.exr" "${args[@]}" --threads 1
cat job.log
if idiff -fail 0 -warn 0 one.exr job.exr >/dev/null; then
  echo "slurm_local: the 2-rank Slurm job's image is bit-identical to one process's ($work)"
else
  echo "slurm_local: FAILED: the Slurm job's image differs from one process's ($work)"
  exit 1
fi
