"""Rule split: the training / validation pairs, for readers (the workflow computes it at parse)."""

import json

from hotstart.base.runtime import redirect_log, write_atomic

redirect_log(snakemake.log[0])  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(snakemake.params.split, indent=1) + "\n")  # noqa: F821
