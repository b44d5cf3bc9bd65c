# lumen: the lumen masks of every ROI through the registered stack and the Dice of consecutive
# sections (wsistack-cli lumen; extra options from config lumen_options).


rule lumen:
    input:
        STAGE_OUTPUT["register"],
    output:
        STAGE_OUTPUT["lumen"],
    params:
        dir=stack_dir,
        options=config["lumen_options"],
    log:
        **stage_log("lumen"),
    threads: threads_of("lumen")
    resources:
        mem_mb=mem_of("lumen"),
    shell:
        stage_shell("lumen") + " -- {params.options:q}"
