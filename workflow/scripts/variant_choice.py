"""Rule variant_choice: the network variants the written choice rule picks from the virtual
validation table; a config whose `evidence/reading/chosen` differs from the pick is refused."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.reading import check_variants, variant_markdown, variant_pick  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
table = variant_pick(pd.read_csv(inp[0]), list(params.candidates), params.network)
check_variants(list(params.chosen), list(table.loc[table["pick"], "method"]))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, variant_markdown(table))
