"""Rule benchmark_dataset: the 72 benchmark runs as one table and one array file."""

import io

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import numpy as np  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.dataset import build_dataset  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402

table, refs = build_dataset([load(path) for path in snakemake.input.runs])  # noqa: F821
write_atomic(snakemake.output.table, table.to_csv(index=False))  # noqa: F821
buf = io.BytesIO()
np.savez(buf, **refs)
write_atomic(snakemake.output.theta_ref, buf.getvalue())  # noqa: F821
