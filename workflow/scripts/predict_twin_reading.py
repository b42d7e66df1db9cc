"""Rule predict_twin_reading: the twin start of the parameter network's reading, from the last
iteration of each pair's run on that reading's twin (alpha included, as the twin start's)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402
from hotstart.study.twin import predict_last_iteration  # noqa: E402

pairs = [(int(s), int(t)) for s, t in snakemake.params.pairs]  # noqa: F821
doc = predict_last_iteration("twin", [load(p) for p in snakemake.input.runs], pairs)  # noqa: F821
doc["method"] = "twin_param_network"
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
