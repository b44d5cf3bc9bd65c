# Defaults of the cohort workflow; override with --config KEY=VALUE, --configfile FILE, or for the
# resources Snakemake's own --set-threads RULE=N / --set-resources RULE:mem_mb=MB.
#
# threads: the CPUs a job asks for (SLURM -c) and the size of OpenCV's thread pool in it
# (OPENCV_FOR_THREADS_NUM). One per job: stacks run side by side scale better than one stack on
# several threads (docs/cohorts.md, measured).
# mem_mb: what a job asks for (SLURM --mem): about twice the largest peak RSS measured with
# /usr/bin/time -v (workflow/measure/stage_memory.sh, docs/cohorts.md) on generated stacks of
# 4 x 1024^2, 8 x 4096^2 and 12 x 8192^2 px with 4 ROIs; register 420 MB, lumen 87, mesh 181,
# analyse 185, export 138, thumbs 74. Doubled each time Snakemake retries a job (--restart-times N).
resources:
  register: {threads: 1, mem_mb: 1024}
  lumen: {threads: 1, mem_mb: 256}
  mesh: {threads: 1, mem_mb: 512}
  analyse: {threads: 1, mem_mb: 512}
  export: {threads: 1, mem_mb: 512}
  thumbs: {threads: 1, mem_mb: 256}

# What the export stage writes (wsistack-cli export --what ...): roi-stack, masks (per ROI),
# transforms, dice, elastix, whole-stack.
exports: [roi-stack, masks, dice]
# Extra options for every export call (e.g. ["--format", "ome-tiff", "--deflate"]).
export_options: []
# Extra options for every mesh call (e.g. ["--thickness", "5"]).
mesh_options: []
analyse_options: []
# rois 'suggest' in the sheet: register the best suggest_max boxes of 'wsistack-cli suggest' on the
# reference slide (extra options of suggest, e.g. ['--min-radius-um', '20'], in suggest_options).
suggest_max: 3
suggest_options: []
# Extra options for every lumen call (e.g. ["--downsample", "2"]).
lumen_options: []
# Longer side of the report's alignment thumbnails, px.
thumb_side: 256
# The report flags a pair whose registration fell back or failed, whose whole-tissue confidence is
# low (the engine's flag), whose regional confidence is below flag_confidence, or whose Dice of
# consecutive lumen masks is below flag_dice. An Ok regional level reports at least 0.05 (the floor
# for a level whose proposals do not agree); correctly registered pairs of generated stacks sit at
# that floor often (7 of 12 ROI pairs of 'synth --preset tiny --seed 1', TRE as the truth's), so
# the default flags only below it; raise it to see low-agreement pairs too.
flag_dice: 0.5
flag_confidence: 0.05
