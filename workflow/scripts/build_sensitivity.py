"""Rule build_sensitivity: compile the fit's exact sensitivities of one plant structure."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.control.plant import Structure  # noqa: E402
from hotstart.control.sensitivity import compile_sensitivity  # noqa: E402
from hotstart.learning.identify import CANDIDATES  # noqa: E402

params = snakemake.params  # noqa: F821
tps = int(params.ticks_per_sample)
compile_sensitivity(Structure.from_key(snakemake.wildcards.structure), CANDIDATES,  # noqa: F821
                    snakemake.output[0], float(params.dt) / tps, int(params.N) * tps)  # noqa: F821
