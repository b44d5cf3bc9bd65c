#!/usr/bin/env bash
# Snakemake --cluster-status for SLURM: prints running, success or failed for the job id that
# 'sbatch --parsable' printed (id or id;cluster). Without it Snakemake's generic cluster mode waits
# for marker files that a cancelled (scancel), timed-out or killed job never writes.
# scontrol knows a job until MinJobAge seconds after its end; sacct (only where accounting,
# slurmdbd, runs) after that. An unreachable controller answers 'running': Snakemake asks again.
id=${1%%;*}
if out=$(scontrol show job -o "$id" 2>&1); then
  state=$(grep -o 'JobState=[A-Z_]*' <<<"$out" | head -1 | cut -d= -f2)
elif grep -qi "invalid job id" <<<"$out"; then
  state=$(sacct -n -X -P -j "$id" -o State 2>/dev/null | head -1 | cut -d' ' -f1)
  [[ -n $state ]] || { echo "slurm-status: job $id is unknown to scontrol and sacct" >&2; state=UNKNOWN; }
else
  echo "slurm-status: scontrol: $out" >&2
  state=PENDING
fi
case $state in
  COMPLETED) echo success ;;
  PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | REQUEUE_HOLD | REQUEUE_FED | RESIZING | \
    SIGNALING | STAGE_OUT | STOPPED | RESV_DEL_HOLD) echo running ;;
  *) echo failed ;; # FAILED CANCELLED TIMEOUT OUT_OF_MEMORY NODE_FAIL PREEMPTED BOOT_FAIL DEADLINE UNKNOWN
esac
