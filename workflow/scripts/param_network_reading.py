"""Rule param_network_reading: one machine as the parameter network reads its burner run, as a
fit document (``parameters``, ``delay_ticks``) that the twin's run reads like ``identify``'s."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402

system = int(snakemake.wildcards.system)  # noqa: F821
with open(snakemake.input[0]) as f:  # noqa: F821
    doc = json.load(f)
if str(system) not in doc["read"]:
    raise ValueError(f"{snakemake.input[0]}: no reading of system {system} "  # noqa: F821
                     f"(it reads {sorted(doc['read'])})")
fit = {"system": system, "source": "param_network", "parameters": doc["read"][str(system)],
       "delay_ticks": int(snakemake.params.delay)}  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(fit, indent=1) + "\n")  # noqa: F821
