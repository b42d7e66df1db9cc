"""Rule predict: one method's hot-start (p, theta_ref) for every pair it covers."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study import predict  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
method = snakemake.wildcards.method  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
train = [(d["system"], d["task"]) for d in params.split["train"]]
if method == "direct":
    import joblib

    doc = predict.predict_direct(joblib.load(inp.model), pairs, params.tasks)
elif method.startswith("burner"):
    import torch

    from hotstart.learning.burner_data import load_burner_runs
    from hotstart.learning.network import TrainedNetwork

    torch.set_num_threads(snakemake.threads)  # noqa: F821
    net = TrainedNetwork.from_state(torch.load(inp.model, weights_only=True))
    burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
    doc = {**predict.predict_burner(net, burners, pairs, params.tasks), "method": method}
elif method.startswith("segment"):
    from hotstart.study.runfile import load

    runs = [load(path) for path in inp.benchmark]
    first = (np.array([r["p"][0] for r in runs]), np.array([r["theta_ref"][0] for r in runs]))
    last = (np.array([r["p"][-1] for r in runs]), np.array([r["theta_ref"][-1] for r in runs]))
    if [(r["system"], r["task"]) for r in runs] != pairs:
        raise ValueError("segment predictions: the benchmark runs are not the validation pairs")
    doc = predict.predict_segment(method, first, last, pairs, float(method.removeprefix("segment")))
elif method in ("mean", "copy", "oracle"):
    from hotstart.learning.training import (
        converged_flags,
        converged_targets,
        pair_records,
        usable_training_pairs,
    )

    table, refs = pd.read_csv(inp.dataset), np.load(inp.theta_ref)
    if method == "oracle":
        doc = predict.predict_oracle(*converged_targets(table, refs, pairs, False), pairs)
    else:
        train, dropped = usable_training_pairs(converged_flags(table), train)
        if method == "copy":
            doc = predict.predict_copy(*converged_targets(table, refs, train), train, pairs,
                                       params.tasks)
        else:
            doc = predict.predict_mean(*converged_targets(table, refs, train), pairs)
        doc["training_pairs_not_converged"] = pair_records(dropped)
elif method in ("twin", "twin_no_alpha", "oracle_alpha"):  # study.twin.LAST_ITERATION_METHODS
    from hotstart.study.runfile import load
    from hotstart.study.twin import predict_last_iteration

    doc = predict_last_iteration(method, [load(path) for path in inp.runs], pairs)
elif method.startswith("drive_model") or method == "true_model":
    from hotstart.control.drive_ocp import DriveControlStep
    from hotstart.control.model import ModelParams
    from hotstart.control.plant import PlantParams

    ex = params.extra
    model = ModelParams.from_dict(ex["model"])
    geometry = (model.l1, model.l2)  # the slider the rig measures: the encoder through P-hat

    def drive_step(library: str, delay: int) -> DriveControlStep:
        return DriveControlStep(int(ex["N"]), float(ex["dt"]), int(ex["ocp_substeps"]),
                                library=library, delay_ticks=delay,
                                ticks_per_sample=int(ex["ticks_per_sample"]))

    if method == "true_model":
        steps = {d: drive_step(lib, d) for d, lib in zip(ex["delays"], inp.drive, strict=True)}
        machines = {int(m["id"]): PlantParams.from_config(m) for m in ex["machines"]}
        doc = predict.predict_true_model(steps, machines, pairs, params.tasks, geometry)
    else:
        step = drive_step(inp.drive[0], int(ex["prior"]["delay_ticks"]))
        doc = predict.predict_drive_model(step, method, model, ex["prior"], pairs, params.tasks,
                                          geometry)
elif method == "transfer":
    from hotstart.control.model import ModelParams
    from hotstart.control.ocp import ControlStep
    from hotstart.learning.training import pair_records, usable_training_pairs
    from hotstart.study.runfile import load

    ex = params.extra
    step = ControlStep(int(ex["N"]), float(ex["dt"]), int(ex["model_substeps"]),
                       library=inp.control)
    runs = [load(path) for path in inp.train_runs]
    if [(r["system"], r["task"]) for r in runs] != train:
        raise ValueError("transfer predictions: the benchmark runs are not the training pairs")
    train, dropped = usable_training_pairs(
        {(r["system"], r["task"]): bool(r["converged"]) for r in runs}, train)
    donor_alpha = {(r["system"], r["task"]): np.asarray(r["alpha"][-1]) for r in runs}
    doc = predict.predict_transfer(step, ModelParams.from_dict(ex["model"]), donor_alpha, train,
                                   pairs, params.tasks)
    doc["training_pairs_not_converged"] = pair_records(dropped)
else:
    raise ValueError(f"unknown hot-start method {method!r}")
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
