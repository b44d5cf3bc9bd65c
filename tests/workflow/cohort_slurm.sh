#!/usr/bin/env bash
# The cohort workflow on a real SLURM (issue 15): a private one-node SLURM from Debian's packages
# (munge, slurmctld, slurmd; slurm_lib.sh), three generated tiny stacks through the workflow's
# SLURM profile; one stack's register job is cancelled (scancel) while it runs. The run finishes
# the two others and reports the cancelled one; the rerun submits only that stack's jobs and leaves
# the finished stacks' results untouched. The daemons are stopped on every exit (trap).
source "$(dirname "$0")/workflow_lib.sh"
source "$HERE/slurm_lib.sh"
[[ $(id -u) == 0 ]] || cannot_run "the SLURM test starts slurmd, which runs jobs as their users: it needs root"
need_commands snakemake munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo ss
start_time=$SECONDS

SM_PID=
cleanup() {
  [[ -n $SM_PID ]] && kill "$SM_PID" 2>/dev/null && wait "$SM_PID" 2>/dev/null
  slurm_stop
}
trap cleanup EXIT
slurm_start "$WORK/slurm" || { echo "FAIL: could not start SLURM" >&2; exit 1; }
echo "slurm: up after $((SECONDS - start_time)) s ($(sinfo -h -N -o '%N %c CPUs %m MB %T'))"

# Three stacks, two ROIs each (v1 and v3) to keep the test short.
printf 'stack\tslides\trois\n' >"$WORK/cohort.tsv"
for k in 1 2 3; do
  tiny_stack "$WORK/data/s$k" "$k"
  printf 's%s\tdata/s%s\t%s\n' "$k" "$k" "$(roi_boxes "$WORK/data/s$k" 'v1|v3')" >>"$WORK/cohort.tsv"
done
out=$WORK/out
# CI=true for snakemake: Snakemake 7 then polls the cluster jobs every second instead of every 10 s
# (snakemake/executors/__init__.py, sleep()); in CI it is set anyway.
run_workflow() { # LOG [snakemake options]: the workflow on SLURM through the profile
  local log=$1
  shift
  (cd "$WORK" && CI=true exec snakemake -s "$SNAKEFILE" --config sheet=cohort.tsv out="$out" \
    --profile "$REPO/workflow/profiles/slurm" -j 4 --latency-wait 5 "$@") >"$log" 2>&1
}

# Run 1, in the background; cancel s2's register job once it runs wsistack-cli (its usage file).
run_workflow "$WORK/run1.log" &
SM_PID=$!
victim=
for ((i = 0; i < 1500; i++)); do
  victim=$(squeue -h -n register-s2 -t RUNNING -o %i 2>/dev/null | head -1)
  [[ -n $victim && -f $out/stacks/s2/logs/register.usage.json ]] && break
  sleep 0.2
done
[[ -n $victim ]] || fail "register-s2 never ran on SLURM: $(tail -5 "$WORK/run1.log")"
scancel "$victim" && echo "cancelled SLURM job $victim (register-s2) after $((SECONDS - start_time)) s"
wait "$SM_PID"
rc1=$?
SM_PID=
echo "run 1 exited $rc1 after $((SECONDS - start_time)) s"
((rc1 != 0)) || fail "run 1 should fail (a job was cancelled)"
summary=$out/cohort/summary.csv
for s in s1 s3; do
  [[ $(csv_field "$summary" $s '*' status) == ok ]] || fail "run 1: $s not ok: $(grep "^$s," "$summary")"
done
[[ $(csv_field "$summary" s2 '*' status) == failed && $(csv_field "$summary" s2 '*' stage) == register ]] ||
  fail "run 1: s2 should have failed at register: $(grep '^s2,' "$summary")"
csv_field "$summary" s2 '*' error | grep -q "CANCELLED" || fail "run 1: s2's error should say CANCELLED: $(grep '^s2,' "$summary")"
[[ $(ls "$out"/logs/slurm/ | grep -c '^register-') == 3 ]] || fail "run 1: expected 3 register jobs' SLURM logs"
fp1=$(fingerprint "$out" s1; fingerprint "$out" s3)

# What a rerun would do (dry run), then the rerun: only s2's jobs.
(cd "$WORK" && snakemake -s "$SNAKEFILE" --config sheet=cohort.tsv out="$out" -n) >"$WORK/dry.log" 2>&1
[[ $(stacks_of_jobs "$WORK/dry.log") == s2 ]] || fail "dry run: expected only s2's jobs, got '$(stacks_of_jobs "$WORK/dry.log")'"
run_workflow "$WORK/run2.log" || fail "run 2 failed: $(grep -A3 Error "$WORK/run2.log" | head -20)"
echo "run 2 done after $((SECONDS - start_time)) s"
[[ $(stacks_of_jobs "$WORK/run2.log") == s2 ]] || fail "run 2: expected only s2's jobs, got '$(stacks_of_jobs "$WORK/run2.log")'"
submitted=$(grep -c "Submitted job" "$WORK/run2.log")
((submitted == 6)) || fail "run 2: expected s2's 6 jobs submitted, got $submitted"
[[ $(fingerprint "$out" s1; fingerprint "$out" s3) == "$fp1" ]] || fail "run 2 touched s1 or s3's results"
for s in s1 s2 s3; do
  [[ $(csv_field "$summary" $s '*' status) == ok ]] || fail "run 2: $s not ok: $(grep "^$s," "$summary")"
  for roi in v1 v3; do
    dice=$(csv_field "$summary" $s $roi dice_mean)
    "$PY" -c "import sys; sys.exit(not float('${dice:-0}') > 0.5)" || fail "$s $roi: Dice mean '$dice' not > 0.5"
  done
done
[[ -s $out/stacks/s2/mesh/v1.stl && -s $out/stacks/s2/export/roi-v1.tif ]] || fail "run 2: s2's mesh or export missing"
echo "SLURM test: $((SECONDS - start_time)) s in all"
finish
