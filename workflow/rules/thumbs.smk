# thumbs: each ROI's registered stack at a small size (wsistack-cli export --what roi-stack
# --downsample D, D the power of two that brings the ROI's longer side to <= thumb_side px), from
# which the report draws the alignment check of flagged pairs.


rule thumbs:
    input:
        STAGE_OUTPUT["register"],
        STAGE_OUTPUT["lumen"],
    output:
        STAGE_OUTPUT["thumbs"],
    params:
        dir=stack_dir,
        side=config["thumb_side"],
    log:
        **stage_log("thumbs"),
    threads: threads_of("thumbs")
    resources:
        mem_mb=mem_of("thumbs"),
    shell:
        stage_shell("thumbs") + " --side {params.side}"
