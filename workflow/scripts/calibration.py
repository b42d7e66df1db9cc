"""Rule calibration: the fleet calibrated to the paper's benchmark, picked by the config's rule
(evidence/calibration) from the candidates' benchmark runs alone; a config whose `chosen`
differs from the pick is refused."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.difficulty import (  # noqa: E402
    benchmark_difficulty,
    calibrated_setting,
    calibration_markdown,
    calibration_table,
    check_chosen,
)

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
tables = {name: pd.read_csv(path)
          for name, path in zip(params.candidates, inp.datasets, strict=True)}
summary = benchmark_difficulty(tables, int(params.budget), int(params.example_system),
                               int(params.example_task))
table = calibration_table(summary, list(params.candidates), int(params.example_system))
pick, why = calibrated_setting(table, int(params.target), int(params.budget))
chosen = params.chosen or None
check_chosen(chosen, pick, why)
table["pick"] = table["setting"] == pick
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
example = f"system {params.example_system}, task {params.example_task:02d}"
write_atomic(out.md, calibration_markdown(table, int(params.target), pick, why, chosen, example,
                                          int(params.example_system)))
