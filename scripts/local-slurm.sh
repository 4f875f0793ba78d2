#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the study engine's test and
# for trying `drycell-study --engine slurm` before a real cluster.
#   scripts/local-slurm.sh start    install what is missing, write the config, start munged, slurmctld, slurmd
#   scripts/local-slurm.sh status   sinfo, and the daemons' pids
#   scripts/local-slurm.sh stop     stop the three daemons this script started
# Debian's slurm-wlm and munge; everything (config, state, logs, pid files,
# the job completion log) lives under $DRYCELL_SLURM_DIR (default
# /tmp/drycell-slurm). Needs root (or sudo) for apt-get and the daemons.
# No slurmdbd: `sacct` does not answer; finished jobs go to the completion log
# (JobCompType=jobcomp/filetxt, JobCompLoc=$DIR/jobcomp.log).
set -euo pipefail
DIR="${DRYCELL_SLURM_DIR:-/tmp/drycell-slurm}"
CONF="$DIR/etc/slurm.conf"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"

install_missing() {
  local pkgs=(slurm-wlm munge) missing=()
  for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "local-slurm: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

write_config() {
  mkdir -p "$DIR"/{etc,state,spool,log,run,munge}
  local host cpus mem
  host="$(hostname -s)"
  cpus="$(nproc)"
  # RealMemory a little below what free reports, so slurmd's own check passes.
  mem="$(free -m | awk '/^Mem:/ {print int($2 * 0.9)}')"
  cat >"$CONF" <<EOF
# Written by scripts/local-slurm.sh: a single-node cluster on localhost.
ClusterName=drycell
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/jobcomp.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=3600
MaxArraySize=10001
KillWait=10
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
  # Slurm's commands read the default path; point it at ours.
  $SUDO mkdir -p /etc/slurm
  if [ ! -e /etc/slurm/slurm.conf ] || [ -L /etc/slurm/slurm.conf ]; then
    $SUDO ln -sf "$CONF" /etc/slurm/slurm.conf
  elif ! cmp -s /etc/slurm/slurm.conf "$CONF"; then
    echo "local-slurm: /etc/slurm/slurm.conf exists and is not ours; set SLURM_CONF=$CONF to use this cluster" >&2
  fi
  # No cgroup.conf: with proctrack/linuxproc and task/none, slurmd 22.05
  # autodetects the cgroup version and uses it for nothing (it rejects
  # CgroupPlugin=disabled, which only later releases know).
}

alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

start_munge() {
  if [ ! -s /etc/munge/munge.key ]; then
    $SUDO mkdir -p /etc/munge
    if command -v mungekey >/dev/null; then $SUDO mungekey --create --keyfile=/etc/munge/munge.key --force
    else $SUDO dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none; fi
    $SUDO chown munge:munge /etc/munge/munge.key 2>/dev/null || true
    $SUDO chmod 400 /etc/munge/munge.key
  fi
  $SUDO mkdir -p /run/munge /var/lib/munge /var/log/munge
  $SUDO chown munge:munge /run/munge /var/lib/munge /var/log/munge 2>/dev/null || true
  if ! alive "$DIR/run/munged.pid"; then
    # munged daemonises and writes its pid file (as the munge user when it exists).
    if id munge >/dev/null 2>&1 && [ "$(id -u)" -eq 0 ]; then
      chown munge:munge "$DIR/run" 2>/dev/null || true
      runuser -u munge -- /usr/sbin/munged --pid-file="$DIR/run/munged.pid" --force
    else
      $SUDO /usr/sbin/munged --pid-file="$DIR/run/munged.pid" --force
    fi
  fi
  munge -n | unmunge >/dev/null
}

start() {
  install_missing
  write_config
  start_munge
  export SLURM_CONF="$CONF"
  alive "$DIR/run/slurmctld.pid" || $SUDO /usr/sbin/slurmctld -f "$CONF"
  alive "$DIR/run/slurmd.pid" || $SUDO /usr/sbin/slurmd -f "$CONF"
  for _ in $(seq 1 30); do
    if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then
      sinfo
      return 0
    fi
    sleep 1
  done
  echo "local-slurm: the node did not come up; see $DIR/log/" >&2
  sinfo >&2 || true
  return 1
}

stop() {
  local f
  for f in slurmd slurmctld munged; do
    if alive "$DIR/run/$f.pid"; then
      $SUDO kill "$(cat "$DIR/run/$f.pid")"
      for _ in $(seq 1 20); do alive "$DIR/run/$f.pid" || break; sleep 0.5; done
    fi
    rm -f "$DIR/run/$f.pid"
  done
  echo "local-slurm: stopped"
}

status() {
  local f
  for f in munged slurmctld slurmd; do
    if alive "$DIR/run/$f.pid"; then echo "$f: running (pid $(cat "$DIR/run/$f.pid"))"; else echo "$f: not running"; fi
  done
  SLURM_CONF="$CONF" sinfo
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
