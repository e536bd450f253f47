#!/usr/bin/env bash
# A real single-node Slurm on this machine, for the `slurm` CTest label:
#   scripts/slurm-local.sh start DIR   munged + slurmctld + slurmd, state in DIR;
#                                      prints `export SLURM_CONF=DIR/slurm.conf`
#   scripts/slurm-local.sh stop DIR    stops them
# Needs root and Debian's slurm-wlm + munge (scripts/install-deps.sh). The node
# is this host, with its CPUs and memory; no cgroups (proctrack/linuxproc,
# task/none), so it also runs in containers. Everything it writes is in DIR
# (its own munged socket, named by AuthInfo; the system's munge is untouched).
set -euo pipefail
cmd="${1:?start|stop}"
dir="$(realpath -m "${2:?state directory}")"
conf="$dir/slurm.conf"
stop_all() {
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] && kill "$(cat "$dir/$d.pid")" 2>/dev/null || true
  done
  sleep 1
}
if [ "$cmd" = stop ]; then stop_all; exit 0; fi
[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm-local: needs root (slurmd runs jobs as their users)" >&2; exit 2; }
mkdir -p "$dir/spool" "$dir/state" "$dir/munge" "$dir/log"
host="$(hostname -s)"
cpus="$(nproc)"
mem_mb="$(awk '/MemTotal/ {print int($2/1024) - 512}' /proc/meminfo)"
cat >"$conf" <<CONF
ClusterName=tbeam
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmdSpoolDir=$dir/spool
StateSaveLocation=$dir/state
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
stop_all
munged --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" --force
export SLURM_CONF="$conf"
slurmctld -f "$conf"
slurmd -f "$conf"
for _ in $(seq 60); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
    echo "export SLURM_CONF=$conf"
    exit 0
  fi
  sleep 0.5
done
echo "slurm-local: the node did not come up; logs in $dir/log" >&2
sinfo >&2 || true
exit 3
