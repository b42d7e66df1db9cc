"""Rule predict_ensemble: the mean start of the consistent network's seed ensemble."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import torch  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.burner_data import load_burner_runs  # noqa: E402
from hotstart.learning.network import TrainedNetwork  # noqa: E402
from hotstart.study.predict import predict_burner  # noqa: E402
from hotstart.study.reading import ensemble_document  # noqa: E402

torch.set_num_threads(snakemake.threads)  # noqa: F821
inp, params = snakemake.input, snakemake.params  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
members = [predict_burner(TrainedNetwork.from_state(torch.load(path, weights_only=True)), burners,
                          pairs, params.tasks) for path in inp.models]
doc = ensemble_document(members, f"burner_consistent_ensemble{snakemake.wildcards.size}")  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
