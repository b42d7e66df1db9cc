"""Rule hybrid_predict: a method's predictions with one part replaced by the converged one."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.diagnosis import hybrid_document  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402

inp = snakemake.input  # noqa: F821
doc = hybrid_document(load(inp.predictions), load(inp.oracle), snakemake.wildcards.part)  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
