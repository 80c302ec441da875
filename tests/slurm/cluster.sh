#!/usr/bin/env bash
# A single-node SLURM cluster on localhost, for tests only:  cluster.sh install|start|stop DIR
#
# install: Debian's slurmctld, slurmd, slurm-client and munge (no systemd here: nothing
#          is started by apt).  start: writes DIR/slurm.conf, starts munged, slurmctld and
#          slurmd by hand and waits until the node is idle.  stop: ends every daemon it
#          started, by PID, and waits for each to be gone (with a deadline).
# Clients and Snakemake find the cluster through SLURM_CONF=DIR/slurm.conf.
set -euo pipefail
cmd=${1:?usage: cluster.sh install|start|stop DIR}
dir=${2:-${TMPDIR:-/tmp}/gcv-slurm}

wait_for() {  # wait_for SECONDS CMD...: poll until CMD succeeds, fail at the deadline
  local deadline=$((SECONDS + $1)); shift
  until "$@" >/dev/null 2>&1; do
    if ((SECONDS >= deadline)); then echo "timed out waiting for: $*" >&2; return 1; fi
    sleep 0.5
  done
}

gone() {  # gone PID: true once the process has exited (a zombie counts as gone)
  local state
  state=$(ps -o stat= -p "$1" 2>/dev/null || true)
  [[ -z "$state" || "$state" == Z* ]]
}

case "$cmd" in
install)
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq slurmctld slurmd slurm-client munge >/dev/null
  fi
  ;;
start)
  mkdir -p "$dir"/{state,spool,log} /run/munge /var/log/munge /var/lib/munge /etc/munge
  [[ -s /etc/munge/munge.key ]] || { dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null; }
  chmod 0400 /etc/munge/munge.key
  chmod 0755 /run/munge
  munged --force --pid-file="$dir/munged.pid" --socket=/run/munge/munge.socket.2
  node=$(slurmd -C | head -1 | sed "s/^NodeName=\\S*/NodeName=$(hostname)/")
  cat > "$dir/slurm.conf" <<CONF
ClusterName=gcvtest
SlurmctldHost=$(hostname)(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=1000
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SchedulerParameters=sched_min_interval=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=300
SlurmctldTimeout=30
SlurmdTimeout=30
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  # srun inside batch jobs reads the default location, not SLURM_CONF: link it there
  # (only where no real configuration exists; stop removes our link).
  mkdir -p /etc/slurm
  if [[ ! -e /etc/slurm/slurm.conf || -L /etc/slurm/slurm.conf ]]; then
    ln -sfn "$dir/slurm.conf" /etc/slurm/slurm.conf
  fi
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  wait_for 30 bash -c "sinfo -h -o %T | grep -qx idle"
  echo "slurm up: SLURM_CONF=$SLURM_CONF"
  ;;
stop)
  for name in slurmd slurmctld munged; do
    pidfile="$dir/$name.pid"
    [[ -s "$pidfile" ]] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    wait_for 20 gone "$pid" || kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
  if [[ -L /etc/slurm/slurm.conf && "$(readlink /etc/slurm/slurm.conf)" == "$dir/slurm.conf" ]]; then
    rm -f /etc/slurm/slurm.conf
  fi
  ;;
*) echo "usage: cluster.sh install|start|stop DIR" >&2; exit 2 ;;
esac
