"""Rule difficulty_summary: Table I along the difficulty, each method's iterations saved and
initial motion against the benchmark's mean iterations, level by level, over the generated
fleets and on the study's machines."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.simulator import method_fidelity  # noqa: E402
from hotstart.study.along import along_difficulty, along_markdown, benchmark_row  # noqa: E402
from hotstart.study.evidence import METHOD_NAMES, level_label  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
units = ["study", *[str(s) for s in params.seeds]]
keys = [(name, unit) for name in params.levels for unit in units]
rows, bench = [], []
for (name, unit), table, dataset in zip(keys, inp.tables, inp.datasets, strict=True):
    part = pd.read_csv(table, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
    rows.append(part.assign(level=name, unit=unit))
    bench.append({"level": name, "unit": unit,
                  **benchmark_row(pd.read_csv(dataset), int(params.budget))})
rows = pd.concat(rows, ignore_index=True)
# the methods of every level (the calibrated level's tables hold more)
wanted = {("burner", method_fidelity(m, params.fidelity)) if m.startswith("burner") else (m, "")
          for m in params.methods}
rows = rows[[(m, f) in wanted for m, f in zip(rows["method"], rows["fidelity"], strict=True)]]
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
table = along_difficulty(rows, pd.DataFrame(bench), float(params.level))
write_atomic(out.table, table.to_csv(index=False, float_format="%.6g"))
names = {**METHOD_NAMES, "burner/approximate": "Burner-run (approximate)",
         "burner/consistent": "Burner-run (consistent)",
         "burner/consistent_sim_only": "Burner-run (consistent, simulated set only)"}
note = (f"Average column of Table I, percent: mean over the {len(params.seeds)} generated "
        f"fleets (seeds {', '.join(str(s) for s in params.seeds)}) [Student-t "
        f"{level_label(float(params.level))} interval over fleets], the study's machines' value "
        "in brackets. Benchmark iterations: the mean over every pair of the level's fleets (of "
        f"the study's machines), a run that never converges counting as {params.budget + 1}; "
        "not converged: of the fleets' pairs (of the study's machines').\n")
md = ["## Iterations saved\n", along_markdown(table, "iterations_saved", names),
      "\n## Initial motion\n", along_markdown(table, "initial_motion", names), "\n" + note]
write_atomic(out.md, "\n".join(md))
