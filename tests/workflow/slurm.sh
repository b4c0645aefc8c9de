#!/usr/bin/env bash
# SLURM test: brings up a one-node SLURM cluster on this machine (munged, slurmctld and slurmd
# as plain processes, every file of theirs in a temporary folder; /etc is not touched), runs
# config/tiny.yaml through `--profile workflow/profiles/slurm` (Snakemake's SLURM executor: each
# job an sbatch job, each tool an srun step), runs the same config through the local profile, and
# compares the two result folders (compare_runs.py: every CSV/YAML/TSV byte for byte, every HDF5
# dataset and attribute value for value, minus the files that hold wall times and run records).
# The daemons it started are stopped on exit, whatever happens.
#
#   tests/workflow/slurm.sh [BUILD_DIR]   (default: build/; CTest workflow_slurm passes its binary dir)
#
# Needs root (slurmd starts the jobs) and the Debian packages slurm-wlm and munge
# (`scripts/setup.sh --slurm`); without them it prints "SKIPPED: ..." and exits 77.
# SLURM_TEST_JOBS (default 2): jobs queued at once; SLURM_TEST_CORES (default 2): cores of the
# local run; SLURM_TEST_TIMEOUT (default 3300 s, below CTest's 3600): the runs' time limit, so
# that the script stops its daemons itself rather than being killed. KEEP=1 keeps the folder
# (the daemons' logs are in slurm/log/).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$top/build}" && pwd)
bin="$build/bin"
jobs=${SLURM_TEST_JOBS:-2}
cores=${SLURM_TEST_CORES:-2}
began=$(date +%s)
deadline=$(( began + ${SLURM_TEST_TIMEOUT:-3300} ))

skip() { echo "SKIPPED: $*" >&2; exit 77; }
for tool in generate compress relax shear probe measure fit predict; do
  [ -x "$bin/$tool" ] || skip "$bin/$tool is not built"
done
for command in munged mungekey slurmctld slurmd sbatch sinfo scontrol scancel; do
  PATH="$PATH:/usr/sbin" command -v "$command" >/dev/null ||
    skip "$command not found: the SLURM test needs the Debian packages slurm-wlm and munge (scripts/setup.sh --slurm)"
done
[ "$(id -u)" -eq 0 ] || skip "the SLURM test starts slurmd, which must run as root"
command -v snakemake >/dev/null || { echo "slurm: snakemake not found (scripts/setup.sh)" >&2; exit 1; }
export PATH="$PATH:/usr/sbin"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/anisogran-slurm.XXXXXX")
chmod 700 "$tmp"
pids=()
runner=""
cleanup() {
  local status=$?
  if [ -n "$runner" ] && kill -0 "$runner" 2>/dev/null; then
    # SIGTERM: Snakemake submits nothing more and waits for its running jobs (seconds each);
    # SIGINT would not reach it (a script's background jobs ignore it)
    kill -TERM "$runner" 2>/dev/null || true
    for _ in $(seq 450); do kill -0 "$runner" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$runner" 2>/dev/null || true
  fi
  if [ ${#pids[@]} -gt 0 ]; then
    scancel --full --quiet --partition=test 2>/dev/null || true
    # slurmd, slurmctld, munged: the reverse order of their start
    for (( i = ${#pids[@]} - 1; i >= 0; i-- )); do
      kill -TERM "${pids[i]}" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.2; done
      kill -KILL "${pids[i]}" 2>/dev/null || true
      wait "${pids[i]}" 2>/dev/null || true
    done
  fi
  if [ "${KEEP:-0}" = 1 ]; then echo "slurm: kept $tmp" >&2; else rm -rf "$tmp"; fi
  exit $status
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- the cluster -----------------------------------------------------------------------------
# Only this cluster: nothing from a surrounding SLURM job or installation leaks in.
for v in $(compgen -e | grep '^SLURM_' || true); do unset "$v"; done
export SLURM_CONF="$tmp/slurm/slurm.conf"
export USER=${USER:-$(id -un)}   # Snakemake's SLURM executor reads it
mkdir -p "$tmp/munge" "$tmp/slurm/state" "$tmp/slurm/spool" "$tmp/slurm/log"
chmod 700 "$tmp/munge"

mungekey --create --keyfile="$tmp/munge/munge.key"
munge_socket="$tmp/munge/munge.socket"
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$munge_socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" > "$tmp/munge/munged.out" 2>&1 &
pids+=($!)

# free TCP ports for slurmctld and slurmd (not 6817/6818: a site's SLURM may run here)
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets:
    s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in sockets])')
host=$(hostname -s)
node=$(slurmd -C | head -n 1)
node_cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<< "$node")
node_memory=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<< "$node")
# The profile asks up to 8000 MB for a job (probe_moduli). Memory is not enforced here (no
# cgroups), so a smaller machine declares 8192 MB (config_overrides: slurmd does not drain it).
[ "$node_memory" -ge 8192 ] || node_memory=8192

cat > "$SLURM_CONF" <<EOF
# one-node test cluster of tests/workflow/slurm.sh
ClusterName=anisogran-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/slurm/log/slurmctld.log
SlurmdLogFile=$tmp/slurm/log/slurmd.log
PlugStackConfig=$tmp/slurm/plugstack.conf
# no cgroups in a container: Linux /proc process tracking, no task binding or accounting
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
ReturnToService=2
# a finished job stays visible to scontrol (the executor's status query without accounting)
MinJobAge=3600
InactiveLimit=0
KillWait=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$node_cpus RealMemory=$node_memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
: > "$tmp/slurm/plugstack.conf"

for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.2; done
[ -S "$munge_socket" ] || { cat "$tmp/munge/munged.out" "$tmp/munge/munged.log" >&2; echo "slurm: munged did not start" >&2; exit 1; }
slurmctld -D -f "$SLURM_CONF" > "$tmp/slurm/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$tmp/slurm/log/slurmd.out" 2>&1 &
pids+=($!)

echo "slurm: waiting for node $host (CPUs=$node_cpus RealMemory=$node_memory) to be idle" >&2
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -N -n "$host" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
if [ "$state" != idle ]; then
  tail -n 20 "$tmp/slurm/log/slurmctld.log" "$tmp/slurm/log/slurmd.log" >&2 || true
  echo "slurm: the node did not become idle (state '$state')" >&2
  exit 1
fi
sinfo >&2

# --- the runs ---------------------------------------------------------------------------------
# run NAME COMMAND...: runs the workflow, prints its time; on failure the log's tail
run() {
  local what=$1 start output
  shift
  output="$tmp/$what.txt"
  echo "slurm: running the $what run" >&2
  start=$(date +%s)
  # in the background, so that a signal to this script stops it at once (see cleanup)
  timeout --kill-after=60 $(( deadline - $(date +%s) )) "$@" > "$output" 2>&1 &
  runner=$!
  if ! wait "$runner"; then
    tail -n 60 "$output" >&2
    echo "slurm: the $what run FAILED (KEEP=1 to keep $tmp)" >&2
    exit 1
  fi
  runner=""
  echo "slurm: the $what run done in $(( $(date +%s) - start )) s" >&2
}

settings=(--snakefile "$top/workflow/Snakefile" --configfile "$top/config/config.yaml" "$top/config/tiny.yaml"
          --config "bin=$bin" "scene=$top/config/scenes/paper.yaml")
trial=(sbatch --quiet --wait --output=/dev/null --wrap=true)
"${trial[@]}" || { echo "slurm: a trivial sbatch job failed" >&2; exit 1; }

# The profile as it is, but for what a real site edits and this node cannot give: the partition
# (here `test`, no account: the profile's default-resources without slurm_account), one thread
# per job on a small node, and a job status query every second instead of the executor's one per
# 30 s (Snakemake 7's SLURM executor uses 0.03/s whenever more than 1/s is asked).
run slurm snakemake --profile "$top/workflow/profiles/slurm" "${settings[@]}" \
  "results_root=$tmp/slurm-results" --directory "$tmp/slurm-work" --jobs "$jobs" \
  --default-resources slurm_partition=test mem_mb=4000 runtime=30 --max-threads 1 \
  --max-status-checks-per-second 1
run local snakemake --profile "$top/workflow/profiles/local" "${settings[@]}" \
  "results_root=$tmp/local-results" --directory "$tmp/local-work" --cores "$cores"

submitted=$(grep -c "has been submitted with SLURM jobid" "$tmp/slurm.txt" || true)
echo "slurm: $submitted jobs went through sbatch" >&2
[ "$submitted" -gt 0 ] || { echo "slurm: no job was submitted to SLURM" >&2; exit 1; }
if grep -q "^Error in rule" "$tmp/slurm.txt"; then  # even if its second attempt passed
  grep -A 12 "^Error in rule" "$tmp/slurm.txt" | head -n 40 >&2
  echo "slurm: a SLURM job failed" >&2
  exit 1
fi
/usr/bin/python3 "$top/tests/workflow/compare_runs.py" "$tmp/local-results/tiny" "$tmp/slurm-results/tiny"
echo "slurm: PASS in $(( $(date +%s) - began )) s" >&2
