# analyse: vessel morphometry of each ROI's registered lumen masks (wsistack-cli analyse: centre
# line, radius, length, tortuosity, branch points, volume, surface; extra options from config
# analyse_options) in analyse/vessels.json, .csv and -centreline.csv.


rule analyse:
    input:
        STAGE_OUTPUT["lumen"],
    output:
        STAGE_OUTPUT["analyse"],
    params:
        dir=stack_dir,
        options=config["analyse_options"],
    log:
        **stage_log("analyse"),
    threads: threads_of("analyse")
    resources:
        mem_mb=mem_of("analyse"),
    shell:
        stage_shell("analyse") + " -- {params.options:q}"
