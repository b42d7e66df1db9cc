"""Rule build_rollout: compile the closed-loop rollout of one plant structure."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.control.plant import Structure, compile_rollout  # noqa: E402

params = snakemake.params  # noqa: F821
tps = int(params.ticks_per_sample)
compile_rollout(Structure.from_key(snakemake.wildcards.structure), snakemake.output[0],  # noqa: F821
                float(params.dt) / tps, int(params.N) * tps)
