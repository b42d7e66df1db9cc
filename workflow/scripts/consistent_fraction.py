"""Rule consistent_fraction: the consistent network's saving against the training tasks per
training system, beside the network of the simulated set alone."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.simulator import method_fidelity  # noqa: E402
from hotstart.study.fleet_data import fraction_curve, fraction_markdown  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
rows = pd.concat([pd.read_csv(p, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
                  for p in inp.tables], ignore_index=True)
rows["method"] = [m if not f else f"{m}/{f}" for m, f in zip(rows["method"], rows["fidelity"],
                                                            strict=True)]
rows = rows.rename(columns={"split_seed": "split"})
network = f"burner/{method_fidelity(params.network, params.fidelity)}"
sim_only = f"burner/{method_fidelity('burner_sim_only', params.fidelity)}"
curve = fraction_curve(rows, network, sim_only, float(params.level))
write_atomic(out.csv, curve.to_csv(index=False, float_format="%.6g"))
sections = [fraction_markdown(curve, network, sim_only, str(scope), int(params.n_pairs),
                              params.covers) for scope in params.scopes]
write_atomic(out.md, "\n".join(sections))
