#!/usr/bin/env bash
# A throw-away single-node Slurm on this machine, for tests of `gvins montecarlo --engine slurm` against the real
# thing (doc/slurm.md). Debian 12 packages slurm-wlm (22.05) and munge (tools/setup_debian.sh); run as root.
#
#   tools/slurm_local.sh start DIR   # DIR: a new or empty folder; prints the SLURM_CONF line to use
#   tools/slurm_local.sh stop DIR    # cancels its jobs, stops exactly the daemons it started, keeps DIR's logs
#   tools/slurm_local.sh status DIR  # exit 0 when its controller answers
#
# Everything lives under DIR: its own munge key and munged socket (AuthInfo=socket=...), its own free ports
# (SlurmctldPort, SlurmdPort), state, spool, pid and log files. So two of them (two CI runs), or a developer's real
# Slurm on the same machine, never see each other. The node is this machine's short hostname at 127.0.0.1, with
# CPUs = nproc; proctrack/linuxproc and task/none need no cgroups (works in containers).
# Exit codes: 0 ok; 2 usage; 3 cannot start on this machine (not root, packages missing: the message says which; the
# tests skip then); 1 it should have started and did not (the message names the log): a failure, never a skip.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|status DIR" >&2
  exit 2
}
[ $# -eq 2 ] || usage
cmd=$1
dir=$2

cannot() {
  echo "slurm_local: cannot start a local Slurm: $*" >&2
  exit 3
}

# Stops what this start had started (newest first) and exits 1.
failed() {
  echo "slurm_local: the local Slurm did not start: $*" >&2
  stop_daemon "$dir/run/slurmd.pid"
  stop_daemon "$dir/run/slurmctld.pid"
  stop_daemon "$dir/run/munged.pid"
  exit 1
}

# A TCP port that is free now, below the kernel's ephemeral range: a port from that range (bind to port 0) can be
# handed to another program's outgoing connection before slurmd binds it (seen with two tests starting at once).
free_port() {
  python3 -c '
import random, socket
hi = max(int(open("/proc/sys/net/ipv4/ip_local_port_range").read().split()[0]), 12000)
for _ in range(500):
    port = random.randrange(10000, hi)
    s = socket.socket()
    try:
        s.bind(("", port))
    except OSError:
        continue
    finally:
        s.close()
    print(port)
    break
else:
    raise SystemExit("no free port")
'
}

# Waits up to $2 s for the command $1 to succeed.
wait_for() {
  local deadline=$(($(date +%s) + $2))
  until eval "$1" >/dev/null 2>&1; do
    [ "$(date +%s)" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# Sends SIGTERM to the daemon of pid file $1, waits for it to end, SIGKILL after 10 s.
stop_daemon() {
  local pidfile=$1 pid
  [ -s "$pidfile" ] || return 0
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    local i
    for i in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$pidfile"
}

# The controller answers and the node $1 is idle.
ready() {
  scontrol ping 2>/dev/null | grep -q UP && [ "$(sinfo -h -n "$1" -o %t 2>/dev/null)" = idle ]
}

# A daemon of this attempt could not bind its port.
port_clash() {
  grep -qs "Address already in use" "$dir/log/slurmctld.log" "$dir/log/slurmd.log"
}

start() {
  [ "$(id -u)" -eq 0 ] || cannot "needs root (the daemons run as root; tests skip otherwise)"
  local prog
  for prog in /usr/sbin/munged /usr/sbin/slurmctld /usr/sbin/slurmd /usr/bin/sbatch /usr/bin/scontrol; do
    [ -x "$prog" ] || cannot "$prog is missing (apt-get install slurm-wlm munge, or tools/setup_debian.sh)"
  done
  command -v python3 >/dev/null || cannot "python3 is missing (to find free ports)"
  if [ -e "$dir" ] && [ -n "$(ls -A "$dir")" ]; then
    echo "slurm_local: $dir is not empty" >&2
    exit 2
  fi
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/run"
  chmod 700 "$dir/munge"

  # munged: its own key and socket. --force: it refuses some folder permissions (sticky /tmp) otherwise.
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  local socket="$dir/munge/munge.socket"
  /usr/sbin/munged --force --socket="$socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" ||
    failed "munged did not start (see $dir/log/munged.log)"
  wait_for "[ -S '$socket' ]" 10 || failed "munged made no socket (see $dir/log/munged.log)"

  local host cpus mem_mb ctld_port d_port attempt
  host=$(hostname -s)
  cpus=$(nproc)
  # A little below the machine's memory: slurmd drains a node that has less than configured.
  mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  export SLURM_CONF="$dir/slurm.conf"
  # A port taken between the check and the daemon's bind: stop what started, try other ports.
  for attempt in 1 2 3 4 5; do
    ctld_port=$(free_port)
    d_port=$(free_port)
    while [ "$d_port" = "$ctld_port" ]; do d_port=$(free_port); done
    cat >"$dir/slurm.conf" <<EOF
# Written by tools/slurm_local.sh: a single-node Slurm in $dir (stop it with tools/slurm_local.sh stop $dir).
ClusterName=gvinslocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
ReturnToService=2
# Quick turnaround for tests: a finished job's record stays 10 min (scontrol show job), the scheduler looks often.
MinJobAge=600
SchedulerParameters=sched_interval=2
KillWait=5
InactiveLimit=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    /usr/sbin/slurmctld -f "$dir/slurm.conf" -i || failed "slurmctld did not start (see $dir/log/slurmctld.log)"
    /usr/sbin/slurmd -f "$dir/slurm.conf" || failed "slurmd did not start (see $dir/log/slurmd.log)"
    wait_for "port_clash || ready $host" 60 || true
    if ! port_clash && ready "$host"; then break; fi
    if [ "$attempt" = 5 ] || ! port_clash; then
      failed "the node did not become idle: $(sinfo -h -o '%t %E' 2>&1) (see $dir/log/slurmctld.log, slurmd.log)"
    fi
    echo "slurm_local: port $ctld_port or $d_port was taken meanwhile: again with others" >&2
    stop_daemon "$dir/run/slurmd.pid"
    stop_daemon "$dir/run/slurmctld.pid"
    mkdir -p "$dir/log/attempt_$attempt"
    mv "$dir/log/slurmctld.log" "$dir/log/slurmd.log" "$dir/log/attempt_$attempt/" 2>/dev/null || true
    rm -rf "$dir/state" "$dir/spool"
    mkdir -p "$dir/state" "$dir/spool"
  done
  echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env.sh"
  echo "slurm_local: running in $dir (controller port $ctld_port, slurmd port $d_port, node $host, $cpus CPUs)"
  echo "export SLURM_CONF=$dir/slurm.conf"
}

stop() {
  [ -f "$dir/slurm.conf" ] || {
    echo "slurm_local: $dir has no slurm.conf (not started by this script?)" >&2
    exit 2
  }
  export SLURM_CONF="$dir/slurm.conf"
  # Cancel every job of this cluster first, so that slurmd ends their steps; then the daemons, newest first.
  if [ -s "$dir/run/slurmctld.pid" ] && kill -0 "$(cat "$dir/run/slurmctld.pid")" 2>/dev/null; then
    squeue -h -o %A 2>/dev/null | xargs -r scancel --full >/dev/null 2>&1 || true
    wait_for "[ -z \"\$(squeue -h -o %A)\" ]" 20 || echo "slurm_local: jobs still listed at stop" >&2
  fi
  stop_daemon "$dir/run/slurmd.pid"
  stop_daemon "$dir/run/slurmctld.pid"
  stop_daemon "$dir/run/munged.pid"
  echo "slurm_local: stopped ($dir kept: logs in $dir/log)"
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  status)
    export SLURM_CONF="$dir/slurm.conf"
    scontrol ping | grep -q UP
    ;;
  *) usage ;;
esac
