# Defaults of the cohort workflow; override with --config KEY=VALUE, --configfile FILE, or for the
# resources Snakemake's own --set-threads RULE=N / --set-resources RULE:mem_mb=MB.
#
# threads: the CPUs a job asks for (SLURM -c) and the size of OpenCV's thread pool in it
# (OPENCV_FOR_THREADS_NUM). One per job: stacks run side by side scale better than one stack on
# several threads (docs/cohorts.md, measured).
# mem_mb: what a job asks for (SLURM --mem), from the peak RSS measured with /usr/bin/time -v on
# generated stacks of up to 12 x 8192^2 px (docs/cohorts.md) plus headroom; doubled when Snakemake
# retries a job (--retries / --restart-times).
resources:
  register: {threads: 1, mem_mb: 1024}
  lumen: {threads: 1, mem_mb: 512}
  mesh: {threads: 1, mem_mb: 512}
  export: {threads: 1, mem_mb: 1024}
  thumbs: {threads: 1, mem_mb: 512}

# What the export stage writes (wsistack-cli export --what ...): roi-stack, masks (per ROI),
# transforms, dice, elastix, whole-stack.
exports: [roi-stack, masks, dice]
# Extra options for every export call (e.g. ["--format", "ome-tiff", "--deflate"]).
export_options: []
# Extra options for every mesh call (e.g. ["--thickness", "5"]).
mesh_options: []
# Extra options for every lumen call (e.g. ["--downsample", "2"]).
lumen_options: []
# Longer side of the report's alignment thumbnails, px.
thumb_side: 256
# The report flags a pair whose registration fell back or failed, and a pair whose Dice of
# consecutive lumen masks is below this.
flag_dice: 0.5
