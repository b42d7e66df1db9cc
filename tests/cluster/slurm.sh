#!/usr/bin/env bash
# tests/cluster/slurm.sh -- a real single-node SLURM cluster on this machine, for tests.
#
# Usage:  tests/cluster/slurm.sh start|stop|status|env
#   start   install Debian's slurmctld/slurmd/slurm-client/munge if missing (apt-get update once
#           if needed), create the munge key if missing, start munged (as user munge), write a
#           single-node slurm.conf for this host, start slurmctld and slurmd as daemons and wait
#           (bounded) until the node is idle. Idempotent: when all is up it only reports.
#   stop    stop slurmd, slurmctld and munged by their PID files (TERM, bounded wait, KILL);
#           no error when nothing is running.
#   status  print sinfo; exit 0 when the node answers idle/mixed/allocated, 1 otherwise.
#   env     print the `export SLURM_CONF=...` line (for: eval "$(tests/cluster/slurm.sh env)").
#
# Needs root (apt-get, munge user, /etc/slurm). No systemd needed: the daemons are started by hand.
#
# Where things go (all under one directory):
#   SLURM_TEST_DIR (default /tmp/hotstart-slurm)
#     slurm.conf          the conf that slurmctld/slurmd are started with (-f)
#     state/ spool/       StateSaveLocation, SlurmdSpoolDir
#     log/                slurmctld.log, slurmd.log (+ *.out: the daemons' stderr), apt.log
#     munge/              munged.log, munged.pid (owned by user munge, as munged requires)
#     run/                slurmctld.pid, slurmd.pid, munged.pid (-> ../munge/munged.pid)
# Conf location, the robust choice: the conf is written to $SLURM_TEST_DIR/slurm.conf AND
# /etc/slurm/slurm.conf is made a symlink to it (only when /etc/slurm/slurm.conf is absent or is
# already such a symlink, i.e. this script never overwrites a foreign conf). So every SLURM client
# (sbatch, srun, squeue, sacct, the Snakemake SLURM executor, commands run inside jobs) finds it
# with no environment at all. If the symlink could not be made (foreign conf present, or
# SLURM_TEST_ETC_LINK=0), clients need SLURM_CONF: `start` then prints the export line, and
# `export SLURM_CONF=$SLURM_TEST_DIR/slurm.conf` always works either way.
#
# Other knobs (env): SLURM_TEST_PARTITION (main), SLURM_TEST_CTLD_PORT (6817),
#   SLURM_TEST_SLURMD_PORT (6818), SLURM_TEST_DEFMEM (DefMemPerCPU in MB, 500),
#   SLURM_TEST_WAIT (seconds to wait for the node to become idle, 60).
#
# Conf: ProctrackType=proctrack/linuxproc, TaskPlugin=task/none (no cgroups needed), no accounting
# (so `sacct` does not work: use squeue for job states), select/cons_tres with CR_CPU_Memory so
# one-CPU jobs share the node (2 CPUs -> 2 concurrent one-CPU jobs); CPUs/RealMemory from slurmd -C.
set -uo pipefail

DIR=${SLURM_TEST_DIR:-/tmp/hotstart-slurm}
CONF=$DIR/slurm.conf
ETC_CONF=/etc/slurm/slurm.conf
PARTITION=${SLURM_TEST_PARTITION:-main}
CTLD_PORT=${SLURM_TEST_CTLD_PORT:-6817}
SLURMD_PORT=${SLURM_TEST_SLURMD_PORT:-6818}
DEFMEM=${SLURM_TEST_DEFMEM:-500}
WAIT=${SLURM_TEST_WAIT:-60}
ETC_LINK=${SLURM_TEST_ETC_LINK:-1}
MUNGE_KEY=/etc/munge/munge.key
MUNGE_SOCKET_DIR=/run/munge
NODE=$(hostname -s)
MARK="# written by tests/cluster/slurm.sh"

export SLURM_CONF=$CONF   # for the slurm commands this script runs

log() { echo "slurm.sh: $*" >&2; }
die() { log "ERROR: $*"; exit 1; }
logtail() {  # logtail FILE: show the end of a daemon log
  if [ -s "$1" ]; then
    echo "---- last lines of $1 ----" >&2
    tail -n 25 "$1" >&2
    echo "----" >&2
  else
    echo "(log $1 is empty or missing)" >&2
  fi
}

# pid_alive NAME: the pid in run/NAME.pid is alive and is that program
pid_alive() {
  local f=$DIR/run/$1.pid pid
  [ -s "$f" ] || return 1
  pid=$(head -n1 "$f" 2>/dev/null | tr -dc 0-9)
  [ -n "$pid" ] || return 1
  kill -0 "$pid" 2>/dev/null || return 1
  [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = "$1" ]
}

munge_ok() { command -v munge >/dev/null && timeout 5 munge -n 2>/dev/null | timeout 5 unmunge >/dev/null 2>&1; }

# node_state: print the node's state as sinfo says it (empty when sinfo does not answer)
node_state() { timeout 10 sinfo -h -N -n "$NODE" -o '%T' 2>/dev/null | head -n1; }
node_ready() { case "$(node_state)" in idle|mixed|allocated|completing) return 0 ;; *) return 1 ;; esac; }

print_env() {
  if [ -L "$ETC_CONF" ] && [ "$(readlink -f "$ETC_CONF")" = "$(readlink -f "$CONF")" ]; then
    echo "# $ETC_CONF -> $CONF, so SLURM_CONF is optional"
  fi
  echo "export SLURM_CONF=$CONF"
}

install_packages() {
  local need=0 c
  for c in slurmctld slurmd sinfo sbatch srun squeue munged munge mungekey; do
    command -v "$c" >/dev/null 2>&1 || need=1
  done
  [ $need = 0 ] && return 0
  [ "$(id -u)" = 0 ] || die "SLURM/munge are not installed and this is not root: cannot apt-get install"
  local pkgs="slurmctld slurmd slurm-client munge"
  export DEBIAN_FRONTEND=noninteractive
  local pol; pol=$(timeout 60 apt-cache policy slurmd 2>/dev/null || true)
  if ! grep -q 'Candidate: [0-9]' <<<"$pol"; then
    log "apt-get update (slurmd not in the package lists yet)"
    timeout 300 apt-get update -qq >"$DIR/log/apt.log" 2>&1 || { logtail "$DIR/log/apt.log"; die "apt-get update failed"; }
  fi
  log "installing $pkgs"
  if ! timeout 600 apt-get install -y -qq --no-install-recommends $pkgs >>"$DIR/log/apt.log" 2>&1; then
    logtail "$DIR/log/apt.log"; die "apt-get install $pkgs failed"
  fi
  for c in slurmctld slurmd sinfo munged; do
    command -v "$c" >/dev/null 2>&1 || die "$c still missing after apt-get install $pkgs"
  done
}

start_munge() {
  if munge_ok; then
    pid_alive munged || log "munged already running (not started by this script); using it"
    return 0
  fi
  id munge >/dev/null 2>&1 || die "user munge does not exist (is the munge package installed?)"
  if [ ! -s "$MUNGE_KEY" ]; then
    log "creating munge key $MUNGE_KEY"
    mkdir -p "$(dirname "$MUNGE_KEY")"
    if command -v mungekey >/dev/null; then
      timeout 30 mungekey --create --keyfile="$MUNGE_KEY" --force >/dev/null || die "mungekey --create failed"
    else
      timeout 30 dd if=/dev/urandom of="$MUNGE_KEY" bs=1 count=1024 status=none || die "could not write $MUNGE_KEY"
    fi
  fi
  chown munge:munge "$MUNGE_KEY" "$(dirname "$MUNGE_KEY")" && chmod 0400 "$MUNGE_KEY" && chmod 0700 "$(dirname "$MUNGE_KEY")"
  mkdir -p "$MUNGE_SOCKET_DIR" /var/lib/munge /var/log/munge
  chown munge:munge "$MUNGE_SOCKET_DIR" /var/lib/munge /var/log/munge
  chmod 0755 "$MUNGE_SOCKET_DIR"
  # munged is strict about the permissions of its files' directories: give it its own subdir.
  install -d -o munge -g munge -m 0700 "$DIR/munge"
  rm -f "$DIR/run/munged.pid"
  if ! timeout 30 runuser -u munge -- munged --force \
        --pid-file="$DIR/munge/munged.pid" --log-file="$DIR/munge/munged.log" 2>>"$DIR/log/munged.out"; then
    cat "$DIR/log/munged.out" >&2; logtail "$DIR/munge/munged.log"; die "munged failed to start"
  fi
  local i
  for i in $(seq 1 50); do munge_ok && break; sleep 0.2; done
  ln -sf "$DIR/munge/munged.pid" "$DIR/run/munged.pid"
  munge_ok || { logtail "$DIR/munge/munged.log"; die "munged started but munge -n | unmunge fails"; }
}

write_conf() {
  local hw cpus boards spb cps tpc mem
  hw=$(timeout 30 slurmd -C 2>/dev/null | head -n1) || true
  [ -n "$hw" ] || die "slurmd -C printed nothing (cannot read this node's hardware)"
  get() { echo "$hw" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
  cpus=$(get CPUs); boards=$(get Boards); spb=$(get SocketsPerBoard); cps=$(get CoresPerSocket)
  tpc=$(get ThreadsPerCore); mem=$(get RealMemory)
  [ -n "$cpus" ] && [ -n "$mem" ] || die "could not parse slurmd -C: $hw"
  local tmp=$CONF.tmp
  cat >"$tmp" <<EOF
$MARK -- single-node test cluster; do not edit, it is rewritten at each start
ClusterName=hotstart
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CryptoType=crypto/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=$DEFMEM
ReturnToService=2
MailProg=/bin/true
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool/slurmd
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SlurmctldTimeout=60
SlurmdTimeout=60
MessageTimeout=10
InactiveLimit=0
KillWait=5
MinJobAge=300
EnforcePartLimits=ALL
Waittime=0
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$cpus${boards:+ Boards=$boards}${spb:+ SocketsPerBoard=$spb}${cps:+ CoresPerSocket=$cps}${tpc:+ ThreadsPerCore=$tpc} RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=$NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
  mv -f "$tmp" "$CONF"
}

link_etc_conf() {  # make /etc/slurm/slurm.conf point at our conf (only once the cluster is up)
  [ "$ETC_LINK" = 1 ] || return 0
  if [ -L "$ETC_CONF" ] || [ ! -e "$ETC_CONF" ]; then
    mkdir -p "$(dirname "$ETC_CONF")" && ln -sfn "$CONF" "$ETC_CONF" || log "could not link $ETC_CONF (clients need SLURM_CONF)"
  else
    log "$ETC_CONF exists and is not ours: left alone (clients need SLURM_CONF)"
  fi
}

port_in_use() { timeout 2 bash -c "exec 3<>/dev/tcp/127.0.0.1/$1" 2>/dev/null; }

start_daemon() {  # start_daemon slurmctld|slurmd
  local d=$1 i port
  pid_alive "$d" && return 0
  if [ "$d" = slurmctld ]; then port=$CTLD_PORT; else port=$SLURMD_PORT; fi
  if port_in_use "$port"; then
    die "cannot start $d: port $port on 127.0.0.1 is already in use (another SLURM daemon, e.g. of another SLURM_TEST_DIR? stop it, or set SLURM_TEST_CTLD_PORT/SLURM_TEST_SLURMD_PORT)"
  fi
  rm -f "$DIR/run/$d.pid"
  if ! timeout 60 "$d" -f "$CONF" >>"$DIR/log/$d.out" 2>&1; then
    cat "$DIR/log/$d.out" >&2; logtail "$DIR/log/$d.log"; die "$d failed to start (conf $CONF)"
  fi
  for i in $(seq 1 50); do pid_alive "$d" && break; sleep 0.2; done
  sleep 0.3   # a daemon that cannot bind its port or read its conf dies right after writing its pid
  pid_alive "$d" && return 0
  logtail "$DIR/log/$d.log"; die "$d did not stay up (no live pid in $DIR/run/$d.pid); run '$0 stop' to clean up"
}

cmd_start() {
  if pid_alive slurmctld && pid_alive slurmd && munge_ok && node_ready; then
    link_etc_conf
    log "already running: node $NODE is $(node_state); conf $CONF"
    print_env
    return 0
  fi
  mkdir -p "$DIR"/{state,spool/slurmd,log,run}
  chmod 0755 "$DIR"
  install_packages
  start_munge
  # rewrite the conf only when no SLURM daemon of ours is up (never change it under them)
  if ! pid_alive slurmctld && ! pid_alive slurmd; then write_conf; fi
  start_daemon slurmctld
  start_daemon slurmd
  local t0=$SECONDS st=""
  while [ $((SECONDS - t0)) -lt "$WAIT" ]; do
    st=$(node_state)
    case "$st" in
      idle|mixed|allocated|completing) break ;;
      down*|drain*) timeout 10 scontrol update nodename="$NODE" state=resume >/dev/null 2>&1 || true ;;
    esac
    pid_alive slurmctld || { logtail "$DIR/log/slurmctld.log"; die "slurmctld died while waiting for the node"; }
    pid_alive slurmd || { logtail "$DIR/log/slurmd.log"; die "slurmd died while waiting for the node"; }
    sleep 0.5
  done
  if ! node_ready; then
    timeout 10 sinfo -N -l >&2 || true
    logtail "$DIR/log/slurmctld.log"; logtail "$DIR/log/slurmd.log"
    die "node $NODE not idle after ${WAIT}s (state: '${st:-sinfo did not answer}'); run '$0 stop' to clean up"
  fi
  link_etc_conf
  log "up: node $NODE is $(node_state), partition $PARTITION; conf $CONF; logs $DIR/log"
  print_env
}

stop_pid() {  # stop_pid NAME: TERM, wait <=15 s, KILL
  local d=$1 f=$DIR/run/$1.pid pid i
  if ! pid_alive "$d"; then rm -f "$f"; return 0; fi
  pid=$(head -n1 "$f" | tr -dc 0-9)
  kill -TERM "$pid" 2>/dev/null
  for i in $(seq 1 75); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then
    log "$d (pid $pid) did not stop in 15 s: SIGKILL"
    kill -KILL "$pid" 2>/dev/null
    for i in $(seq 1 25); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  fi
  kill -0 "$pid" 2>/dev/null && log "WARNING: $d (pid $pid) still alive"
  rm -f "$f"
  log "stopped $d (pid $pid)"
}

cmd_stop() {
  if pid_alive slurmctld && pid_alive slurmd; then
    # cancel what is left so no job step (slurmstepd) outlives the cluster
    if [ -n "$(timeout 10 squeue -h -o %i 2>/dev/null)" ]; then
      timeout 10 scancel --full --signal=KILL --user="$(id -un)" >/dev/null 2>&1 || true
      for _ in $(seq 1 20); do
        [ -z "$(timeout 10 squeue -h -t R,CG -o %i 2>/dev/null)" ] && break; sleep 0.5
      done
    fi
  fi
  stop_pid slurmd
  stop_pid slurmctld
  stop_pid munged
  # The conf outlives the cluster (/etc/slurm/slurm.conf may link to it), and a client of a
  # stopped controller retries for MessageTimeout: the SLURM executor plugin runs `scontrol show
  # config` at every Snakemake start, local runs and dry runs included, which then cost 9 s more.
  # With MessageTimeout=1 such a client fails at once; `start` rewrites the conf.
  if [ -f "$CONF" ] && ! pid_alive slurmctld && ! pid_alive slurmd; then
    sed -i 's/^MessageTimeout=.*/MessageTimeout=1/' "$CONF"
  fi
  return 0
}

cmd_status() {
  if ! out=$(timeout 10 sinfo -N -l 2>&1); then
    echo "$out"; echo "slurm.sh: sinfo did not answer (conf $CONF)"; return 1
  fi
  echo "$out"
  if node_ready; then return 0; fi
  echo "slurm.sh: node $NODE is '$(node_state)', not idle/mixed/allocated"; return 1
}

case "${1:-}" in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  env) print_env ;;
  *) echo "usage: $0 start|stop|status|env   (SLURM_TEST_DIR=${DIR})" >&2; exit 2 ;;
esac
