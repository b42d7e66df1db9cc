"""Rule fleet: the study's machines as the workflow built them (drawn or hand-written)."""

import yaml

from hotstart.base.runtime import redirect_log, write_atomic

redirect_log(snakemake.log[0])  # noqa: F821
fleet = snakemake.params.fleet  # noqa: F821
text = yaml.safe_dump(fleet, sort_keys=False, default_flow_style=None, width=100)
write_atomic(snakemake.output[0], text)  # noqa: F821
