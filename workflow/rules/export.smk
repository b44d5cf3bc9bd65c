# export: what users take away from each stack (wsistack-cli export), one call per kind in config
# 'exports' (roi-stack and masks per ROI; transforms, dice, elastix, whole-stack once per stack).


rule export:
    input:
        STAGE_OUTPUT["register"],
        STAGE_OUTPUT["lumen"],
    output:
        STAGE_OUTPUT["export"],
    params:
        dir=stack_dir,
        kinds=",".join(config["exports"]),
        options=config["export_options"],
    log:
        **stage_log("export"),
    threads: threads_of("export")
    resources:
        mem_mb=mem_of("export"),
    shell:
        stage_shell("export") + " --kinds {params.kinds:q} -- {params.options:q}"
