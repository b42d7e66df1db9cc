"""Leave-one-out over the training pairs: which inputs should forest 2 learn from?

Usage: python benchmarks/forest_loo.py   (after `snakemake --cores 2 results/benchmark/dataset.csv`)
For each choice of forest 2's training inputs (forest 1's out-of-bag p, or the converged p), the
whole direct model is trained on 13 of the 14 training pairs and predicts the 14th; the mean
errors over the 14 folds are printed. Only training pairs are used: the validation pairs stay
unseen. Takes about 80 s.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from hotstart.learning.forest import forest_inputs, train_direct  # noqa: E402
from hotstart.learning.training import converged_targets  # noqa: E402
from hotstart.study.split import split_pairs  # noqa: E402


def main() -> None:
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    train, _ = split_pairs(config)
    table = pd.read_csv(ROOT / "results" / "benchmark" / "dataset.csv")
    p, theta = converged_targets(table, np.load(ROOT / "results" / "benchmark" / "theta_ref.npz"),
                                 train)
    x = forest_inputs([config["tasks"][t - 1] for _, t in train], [s for s, _ in train])
    print("forest 2 inputs   LOO theta_ref RMSE [rad]   LOO p error [N m]")
    for mode in ("oob", "converged"):
        err_theta, err_p = [], []
        for i in range(len(train)):
            keep = np.arange(len(train)) != i
            model = train_direct(x[keep], p[keep], theta[keep],
                                 {**config["forest"], "theta_ref_inputs": mode})
            p_hat, theta_hat = model.predict(x[i: i + 1])
            err_theta.append(np.sqrt(np.mean((theta_hat[0] - theta[i]) ** 2)))
            err_p.append(np.linalg.norm(p_hat[0] - p[i]))
        print(f"{mode:<17} {np.mean(err_theta):>24.4f} {np.mean(err_p):>19.3f}")


if __name__ == "__main__":
    main()
