# mesh: each ROI's 3D lumen surface (wsistack-cli mesh, STL; extra options from config
# mesh_options) and its figures (volume, length, area) in vessels.tsv.


rule mesh:
    input:
        STAGE_OUTPUT["lumen"],
    output:
        STAGE_OUTPUT["mesh"],
    params:
        dir=stack_dir,
        options=config["mesh_options"],
    log:
        **stage_log("mesh"),
    threads: threads_of("mesh")
    resources:
        mem_mb=mem_of("mesh"),
    shell:
        stage_shell("mesh") + " -- {params.options:q}"
