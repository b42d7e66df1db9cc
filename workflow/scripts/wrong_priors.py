"""Rule wrong_priors: the larger networks under wrong priors, beside today's network and
identified under the same prior (default split)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402
from hotstart.study.wrong_priors import wrong_prior_markdown, wrong_prior_table  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
methods = list(dict.fromkeys(m for s in params.settings for m, _ in s["starts"]))
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, methods)
boot = params.bootstrap
table = wrong_prior_table(benchmark, hot, params.settings, int(boot["samples"]),
                          int(boot["seed"]), float(boot["level"]))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, wrong_prior_markdown(table))
