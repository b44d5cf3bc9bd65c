# Snakemake 7 profile: every job of the cohort workflow as one SLURM job, through the generic
# cluster mode (Snakemake 7.21's native --slurm executor needs slurmdbd accounting; this does not).
#   snakemake -s workflow/Snakefile --config sheet=cohort.tsv out=DIR --profile workflow/profiles/slurm [-j N]
# Each job asks for its rule's threads (-c) and mem_mb (--mem), see workflow/config/defaults.yaml;
# its SLURM log is DIR/logs/slurm/<rule>-<stack>-<jobid>.out. Add your site's options (partition,
# account, time limit) to the sbatch line, e.g. --partition=main --time=60.
cluster: >-
  sbatch --parsable --job-name={rule}-{wildcards.stack} --cpus-per-task={threads} --mem={resources.mem_mb}
  --output={SLURM_LOGS}/{rule}-{wildcards.stack}-%j.out
cluster-status: slurm-status.sh
cluster-cancel: scancel
jobs: 100
keep-going: true
rerun-incomplete: true
latency-wait: 30
max-status-checks-per-second: 5
