# Stage 5: one plotting script per figure, each reading only the results database.
# The scripts are run directly: their shebang is Debian's /usr/bin/python3.

rule figure_wave_speed_vs_frequency:
    input:
        script=os.path.join(REPO, "pipeline/figures/wave_speed_vs_frequency.py"),
        db=f"{RESULTS}/results.sqlite",
    output:
        report(f"{RESULTS}/figures/wave_speed_vs_frequency.png", caption="../report/figure.rst",
               category="Wave speed and resolution"),
    log:
        f"{RESULTS}/figures/wave_speed_vs_frequency.log",
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        '{input.script} --db {input.db} --out {output} 2> {log}'
