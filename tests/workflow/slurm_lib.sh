# A private one-node SLURM for the workflow tests, from Debian's packages (slurm-wlm, munge):
# its own munge key and socket, a generated slurm.conf on free loopback ports, every file (state,
# spool, pid, log) under one folder, the daemons started directly (no systemd) and stopped by PID.
# Clients find it through SLURM_CONF. Needs root (slurmd runs the jobs as their users).
#   source slurm_lib.sh; slurm_start DIR || exit; ...; slurm_stop   (slurm_stop is idempotent)

SLURM_PIDS=()

# A TCP port on 127.0.0.1 that nothing listens on (from a random start; two consecutive ones).
free_port_pair() {
  local p
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + (RANDOM % 20000) * 2))
    if ! ss -Hltn "( sport = :$p or sport = :$((p + 1)) )" 2>/dev/null | grep -q .; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

slurm_write_conf() {
  local dir=$1 ctld_port=$2 node
  # The node line as slurmd sees this machine (CPUs, sockets, cores), leaving 2 GB to the system.
  node=$(slurmd -C | head -1 | sed -E "s/^NodeName=[^ ]+/NodeName=$(hostname -s) NodeAddr=127.0.0.1/")
  local mem=$(sed -nE 's/.*RealMemory=([0-9]+).*/\1/p' <<<"$node")
  node=$(sed -E "s/RealMemory=[0-9]+/RealMemory=$((mem > 4096 ? mem - 2048 : mem))/" <<<"$node")
  cat >"$dir/slurm.conf" <<EOF
ClusterName=wsitest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=900
KillWait=5
SlurmctldTimeout=30
SlurmdTimeout=30
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
$node State=UNKNOWN
PartitionName=main Nodes=$(hostname -s) Default=YES MaxTime=INFINITE State=UP
EOF
}

# slurm_start DIR: munged, slurmctld, slurmd; returns when the node is idle (or fails after 60 s).
slurm_start() {
  local dir=$1 port
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" && chmod 700 "$dir" "$dir/munge"
  port=$(free_port_pair) || { echo "slurm: no free port pair on 127.0.0.1" >&2; return 1; }
  mungekey --create --keyfile="$dir/munge/munge.key" --force >/dev/null || return 1
  munged --foreground --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    >>"$dir/munge/munged.out" 2>&1 &
  SLURM_PIDS+=($!)
  slurm_write_conf "$dir" "$port"
  export SLURM_CONF=$dir/slurm.conf
  for ((i = 0; i < 50; i++)); do [[ -S $dir/munge/munge.socket ]] && break; sleep 0.1; done
  slurmctld -D -i -f "$SLURM_CONF" >>"$dir/slurmctld.out" 2>&1 &
  SLURM_PIDS+=($!)
  slurmd -D -f "$SLURM_CONF" -N "$(hostname -s)" >>"$dir/slurmd.out" 2>&1 &
  SLURM_PIDS+=($!)
  for ((i = 0; i < 600; i++)); do
    if [[ $(sinfo -h -N -o '%T' 2>/dev/null) == idle ]]; then return 0; fi
    sleep 0.1
  done
  echo "slurm: the node did not become idle in 60 s; sinfo: $(sinfo -N 2>&1)" >&2
  tail -5 "$dir/slurmctld.log" "$dir/slurmd.log" "$dir/munge/munged.log" >&2 2>/dev/null
  return 1
}

# Cancels what is left of our jobs, waits for them, then stops the daemons we started.
slurm_stop() {
  if [[ -n ${SLURM_CONF:-} ]] && ((${#SLURM_PIDS[@]} > 0)); then
    scancel --quiet --user="$(id -un)" 2>/dev/null
    for ((i = 0; i < 100; i++)); do
      [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  local pid
  for ((k = ${#SLURM_PIDS[@]} - 1; k >= 0; k--)); do
    pid=${SLURM_PIDS[k]}
    kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
  done
  SLURM_PIDS=()
}
