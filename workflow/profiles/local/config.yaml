# snakemake --profile workflow/profiles/local   (one machine; the README's default run)
cores: 2
printshellcmds: true
keep-going: false
rerun-incomplete: true
latency-wait: 5
show-failed-logs: true
rerun-triggers: [mtime, params, input, software-env, code]
