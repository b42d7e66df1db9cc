"""Rules fig3_input_parametrization, fig5_tasks, fig6_benchmark_ilc: one figure, PNG and PDF."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart import figures  # noqa: E402
from hotstart.runfile import load  # noqa: E402
from hotstart.tasks import tasks_from_config  # noqa: E402

params = snakemake.params  # noqa: F821
record = load(snakemake.input.run)  # noqa: F821
if params.figure == "fig3":
    fig = figures.input_parametrization(record)
elif params.figure == "fig5":
    fig = figures.tasks_figure(tasks_from_config({"tasks": params.tasks}), int(params.N), record)
elif params.figure == "fig6":
    fig = figures.benchmark_ilc(record)
else:
    raise ValueError(f"unknown figure {params.figure!r}")
figures.save_figure(fig, snakemake.output.png, snakemake.output.pdf)  # noqa: F821
