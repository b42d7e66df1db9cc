"""Rule burner_use: does each network use its burner run? Per network of the default split: the
held-out loss with and without the burner runs shuffled, how far the real burner runs lie from
the simulated ones, and how much a pair's predicted p moves with another machine's burner run."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import table_markdown  # noqa: E402
from hotstart.study.diagnostics import prediction_rows  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark = {pair: load(path) for pair, path in zip(pairs, inp.benchmark, strict=True)}
table = pd.read_csv(inp.dataset)
converged_p = {(int(r.system), int(r.task)): r[["p1", "p2", "p3", "p4"]].to_numpy(dtype=float)
               for _, r in table.iterrows()}
rows = []
for method, fidelity, pred, metrics in zip(params.methods, params.fidelities, inp.predictions,
                                           inp.metrics, strict=True):
    m = json.loads(Path(metrics).read_text())
    diag = pd.DataFrame(prediction_rows(load(pred), benchmark, benchmark, converged_p))
    gap = m["burner_runs"]
    rows.append({
        "method": method, "fidelity": fidelity,
        "holdout_loss": m["holdout_loss"],
        "holdout_loss_burner_shuffled": m["holdout_loss_burner_shuffled"],
        "shuffled_over_holdout": m["holdout_loss_burner_shuffled"] / m["holdout_loss"],
        "real_train_pairs": m["real_train"],
        "p_change_other_burner": float(np.nanmean(diag["p_change_other_burner"])),
        "p_spread_other_systems": float(np.nanmean(diag["p_spread_other_systems"])),
        **{f"real_to_nearest_simulated_sys{s}": v
           for s, v in gap["real_to_nearest_simulated"].items()},
        "simulated_to_nearest_simulated_median": gap["simulated_to_nearest_simulated_median"],
        "simulated_to_nearest_simulated_max": gap["simulated_to_nearest_simulated_max"],
    })
result = pd.DataFrame(rows)
write_atomic(out.csv, result.to_csv(index=False, float_format="%.6g"))
gaps = [c for c in result.columns if c.startswith("real_to_nearest")]
result["real_gap"] = [f"{min(r[gaps]):.3g}-{max(r[gaps]):.3g}" for _, r in result.iterrows()]
write_atomic(out.md, table_markdown(result, {
    "method": "network", "fidelity": "simulator", "holdout_loss": "held-out loss",
    "holdout_loss_burner_shuffled": "with burner runs shuffled",
    "p_change_other_burner": "p change, another machine's burner run",
    "p_spread_other_systems": "p spread between machines",
    "real_gap": "real burner runs to nearest simulated [m]",
    "simulated_to_nearest_simulated_median": "simulated to nearest simulated, median [m]"},
    "Per network of the default split (its validation pairs): the held-out loss on simulated "
    "samples and with their burner runs shuffled across samples; the mean relative change of "
    "the predicted p when another known machine's burner run replaces the pair's own, beside "
    "how much the converged p of a task differs between the machines; and the L2 distance "
    "(metres over 150 samples) from each real burner run to its nearest simulated one."))
