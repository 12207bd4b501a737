#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine: munged, slurmctld and slurmd, with their key,
# configuration, state and logs in one private folder. For the cluster tests (slurm_smoke.sh) and for
# trying `experiment submit ... --slurm` before a real cluster.
#
# Usage: scripts/cluster/local_slurm.sh start|stop|status|env [--dir DIR]
#   start   installs slurm-wlm and munge with apt-get when they are missing (needs root), writes a
#           munge key (once) and slurm.conf (one node: this machine as 127.0.0.1 with its CPUs,
#           select/cons_tres per CPU, no accounting database), starts the three daemons and waits
#           until the node takes jobs
#   stop    ends exactly the daemons `start` started (the PIDs it recorded), nothing else; the folder stays
#   status  which of those daemons run, and sinfo
#   env     prints `export SLURM_CONF=...`: eval "$(scripts/cluster/local_slurm.sh env)" lets sbatch,
#           squeue, scancel and sinfo talk to this cluster
# DIR: --dir, else $LOCAL_SLURM_DIR, else build/local_slurm of this checkout.
#
# The daemons run as the calling user (root here: slurmd needs it to start jobs as their owner).
# slurmctld and slurmd listen on TCP ports (6817 and 6818 unless taken, then the next free ones) on
# every interface, as Slurm always does; the node is reached as 127.0.0.1.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
usage="usage: scripts/cluster/local_slurm.sh start|stop|status|env [--dir DIR]"
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
action=$1
shift
dir=${LOCAL_SLURM_DIR:-$root/build/local_slurm}
while [ $# -gt 0 ]; do
  case "$1" in
    --dir) dir=$2; shift ;;
    *) echo "local_slurm: unknown option '$1'" >&2; echo "$usage" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
conf=$dir/etc/slurm.conf
pids=$dir/run/started.pids   # "name pid" per daemon this script started
node=$(hostname -s)

say() { echo "local_slurm: $*"; }
die() { echo "local_slurm: $*" >&2; exit 1; }

# --- packages -------------------------------------------------------------------------------------
install_missing() {
  local missing=() p
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  [ "$(id -u)" -eq 0 ] || die "missing Debian packages ${missing[*]}; installing them needs root (apt-get install ${missing[*]})"
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # The package lists may be old or absent: update once if the first try fails.
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > "$dir/apt.log" 2>&1 \
    || { apt-get update -qq >> "$dir/apt.log" 2>&1 && apt-get install -y -qq --no-install-recommends "${missing[@]}" >> "$dir/apt.log" 2>&1; } \
    || { cat "$dir/apt.log" >&2; die "apt-get install ${missing[*]} failed"; }
}

# --- the daemons we started -----------------------------------------------------------------------
# A recorded PID counts only while it is still that daemon (a PID can be reused after it ended).
alive() {  # name pid
  [ -r "/proc/$2/cmdline" ] && tr '\0' ' ' < "/proc/$2/cmdline" | grep -q "$1"
}

recorded() {  # prints "name pid" of the recorded daemons that still run
  [ -f "$pids" ] || return 0
  local name pid
  while read -r name pid; do
    alive "$name" "$pid" && echo "$name $pid"
  done < "$pids"
}

record() {  # name pidfile
  local pid=""
  for _ in $(seq 1 100); do
    [ -s "$2" ] && pid=$(cat "$2") && alive "$1" "$pid" && break
    pid=""
    sleep 0.1
  done
  [ -n "$pid" ] || die "$1 did not start (its log: $dir/log/$1.log)"
  echo "$1 $pid" >> "$pids"
}

# --- configuration --------------------------------------------------------------------------------
tcp_port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }

free_port_from() {
  local port=$1
  while ! tcp_port_free "$port" || [ "$port" = "${2:-}" ]; do port=$((port + 1)); done
  echo "$port"
}

write_config() {
  mkdir -p "$dir"/{etc,munge,state,spool,log,run}
  # munged wants its socket folder searchable by everyone and writable by its owner only.
  chmod 755 "$dir/munge"
  if [ ! -s "$dir/munge/munge.key" ]; then
    # 1024 random bytes, as mungekey makes them; readable by its owner only (munged checks).
    ( umask 077; head -c 1024 /dev/urandom > "$dir/munge/munge.key" )
  fi
  local cpus mem ctld_port slurmd_port
  cpus=$(nproc)
  # Memory the node offers: all of it less 512 MB for the system, in MB (jobs may ask for --mem).
  mem=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 - 512 ))
  [ "$mem" -gt 256 ] || mem=256
  ctld_port=$(free_port_from 6817)
  slurmd_port=$(free_port_from $((ctld_port + 1)) "$ctld_port")
  cat > "$conf" <<EOF
# Written by scripts/cluster/local_slurm.sh: a one-node cluster on this machine.
ClusterName=passgrad-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket.2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# No cgroups: processes are tracked through /proc, tasks are not bound to CPUs.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# scancel: SIGTERM first, SIGKILL 10 s later (the runner stops its games on SIGTERM).
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

# --- actions --------------------------------------------------------------------------------------
wait_for_node() {
  for _ in $(seq 1 150); do
    state=$(SLURM_CONF=$conf sinfo -h -n "$node" -o %T 2> /dev/null || true)
    case "$state" in idle*|mixed*|allocated*) return 0 ;; esac
    sleep 0.2
  done
  die "the node did not come up (state '${state:-none}'; logs in $dir/log)"
}

start() {
  install_missing
  if [ -n "$(recorded)" ]; then
    say "already running:"; recorded | sed 's/^/  /'
    echo "export SLURM_CONF=$conf"
    return 0
  fi
  rm -f "$pids"
  write_config
  export SLURM_CONF=$conf
  munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket.2" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" \
    || die "munged did not start (its log: $dir/log/munged.log)"
  record munged "$dir/run/munged.pid"
  slurmctld -f "$conf" || die "slurmctld did not start (its log: $dir/log/slurmctld.log)"
  record slurmctld "$dir/run/slurmctld.pid"
  slurmd -f "$conf" -N "$node" || die "slurmd did not start (its log: $dir/log/slurmd.log)"
  record slurmd "$dir/run/slurmd.pid"
  wait_for_node
  say "cluster up: node $node, $(nproc) CPUs, partition local; folder $dir"
  echo "export SLURM_CONF=$conf"
}

stop() {
  local list name pid
  list=$(recorded)
  if [ -z "$list" ]; then say "nothing to stop"; rm -f "$pids"; return 0; fi
  # slurmd first, munged last (the others talk through it while they shut down).
  for name in slurmd slurmctld munged; do
    pid=$(awk -v n="$name" '$1 == n {print $2}' <<< "$list")
    [ -n "$pid" ] || continue
    kill -TERM "$pid" 2> /dev/null || true
    for _ in $(seq 1 100); do alive "$name" "$pid" || break; sleep 0.1; done
    if alive "$name" "$pid"; then kill -KILL "$pid" 2> /dev/null || true; fi
    say "stopped $name ($pid)"
  done
  rm -f "$pids"
}

status() {
  local list
  list=$(recorded)
  if [ -z "$list" ]; then say "not running (folder $dir)"; return 1; fi
  say "running (folder $dir):"; sed 's/^/  /' <<< "$list"
  SLURM_CONF=$conf sinfo || true
  echo "export SLURM_CONF=$conf"
}

case "$action" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "$usage" >&2; exit 2 ;;
esac
