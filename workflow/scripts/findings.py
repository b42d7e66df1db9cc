"""Rule findings: the finding in one table, and the report's opening page of it."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from pathlib import Path  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.evidence import level_label  # noqa: E402
from hotstart.study.findings import figure_rst, findings_markdown, findings_table  # noqa: E402
from hotstart.study.table1 import markdown_to_html, markdown_to_rst  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
table = findings_table(
    pd.read_csv(inp.summary, dtype={"system": str, "fidelity": str}),
    pd.read_csv(inp.gap, dtype={"system": str}),
    pd.read_csv(inp.conditions), list(params.methods), list(params.levels), params.fidelity)
md = findings_markdown(table, level_label(float(params.level)), params.covers)
title = "The finding: ILC iterations saved by each start"
files = dict(inp.items())
figures = [figure_rst(Path(files[f"{name}_png"]).read_bytes(), f"the {name} figure",
                      Path(files[f"{name}_caption"]).read_text())
           for name in ("gap", "difficulty") if f"{name}_png" in files]
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, md)
plain = md.replace("`", "")  # the names' code marks are Markdown's
write_atomic(out.html, markdown_to_html(plain, title))
write_atomic(out.rst, "\n".join([markdown_to_rst(plain, title), *figures]))
