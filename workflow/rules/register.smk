# register: the stack's transforms around its ROIs (wsistack-cli register; rois 'suggest': the
# boxes 'wsistack-cli suggest' finds on the reference slide first). Exit 4 (finished, some
# pairs failed, e.g. an unreadable section) is a result: the failed pairs are in the report.
# The slides are not declared as inputs: a missing slide would stop the whole cohort before
# anything runs; here it fails this stack's job with the CLI's message and the others go on.


def suggest_args(wildcards):
    """rois 'suggest': the reference slide for 'wsistack-cli suggest' and how many boxes to keep."""
    r = row(wildcards)
    if r.rois != "suggest":
        return []
    return ["--suggest", r.reference_slide(), "--suggest-max", str(config["suggest_max"]),
            *[f"--suggest-option={o}" for o in config["suggest_options"]]]


def register_inputs(wildcards):
    params_file = row(wildcards).params
    return [params_file] if params_file and os.path.isfile(params_file) else []


rule register:
    input:
        register_inputs,
    output:
        STAGE_OUTPUT["register"],
    params:
        dir=stack_dir,
        problems=lambda wildcards: [a for p in row(wildcards).problems for a in ("--problem", p)],
        suggest=suggest_args,
        args=lambda wildcards: row(wildcards).register_args(),
    log:
        **stage_log("register"),
    threads: threads_of("register")
    resources:
        mem_mb=mem_of("register"),
    shell:
        stage_shell("register") + " {params.problems:q} {params.suggest:q} -- {params.args:q}"
