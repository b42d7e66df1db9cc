"""Rules fig3_input_parametrization ... fig8_hotstart: one figure, as PNG and PDF."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.control.tasks import tasks_from_config  # noqa: E402
from hotstart.study import figures  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402

params, inp = snakemake.params, snakemake.input  # noqa: F821
if params.figure == "fig7":
    import torch

    fig = figures.network_architecture(torch.load(inp.model, weights_only=True)["state_dict"])
elif params.figure == "fig8":
    runs = {"benchmark": load(inp.run)}
    runs.update({load(p)["method"]: load(p) for p in inp.hotstart})
    fig = figures.hotstart_comparison(runs)
elif params.figure == "fig3":
    fig = figures.input_parametrization(load(inp.run))
elif params.figure == "fig5":
    fig = figures.tasks_figure(tasks_from_config({"tasks": params.tasks}), int(params.N),
                               load(inp.run))
elif params.figure == "fig6":
    fig = figures.benchmark_ilc(load(inp.run))
elif params.figure == "network_loss":
    import json
    from pathlib import Path

    import pandas as pd

    fig = figures.loss_curves(pd.read_csv(inp.curves), json.loads(Path(inp.metrics).read_text()))
elif params.figure == "learning_curve":
    import pandas as pd

    fig = figures.learning_curve(pd.read_csv(inp.table))
elif params.figure in ("table1_intervals", "fleets"):
    import pandas as pd

    rows, summary = (pd.read_csv(path, dtype={"system": str, "fidelity": str}).fillna(
        {"fidelity": ""}) for path in (inp.rows, inp.summary))
    fig = figures.table1_intervals(rows, summary,
                                   "fleet" if params.figure == "fleets" else "split",
                                   float(params.level))
elif params.figure == "prior_shift":
    import pandas as pd

    fig = figures.prior_shift(pd.read_csv(inp.table), float(params.level))
elif params.figure in ("precision_curve", "training_fraction"):
    import pandas as pd

    table = pd.read_csv(inp.table, dtype={"fidelity": str}).fillna({"fidelity": ""})
    fig = (figures.precision_curve(table) if params.figure == "precision_curve"
           else figures.training_fraction(table, float(params.level)))
else:
    raise ValueError(f"unknown figure {params.figure!r}")
figures.save_figure(fig, *snakemake.output)  # noqa: F821
