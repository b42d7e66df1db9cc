"""Which part of a hot start costs the ILC iterations: its p or its theta_ref?

A hybrid start takes one part from a method's prediction and the other from the pair's own
converged benchmark solution (the oracle): ``hybrid_p_<method>`` starts from the method's p with
the converged theta_ref, ``hybrid_theta_<method>`` from the converged p with the method's
theta_ref. Next to the method and the oracle in Table I, the two say whether the error of p or
the error of theta_ref (or their mismatch) is what the ILC takes iterations to learn away.
"""

from __future__ import annotations

HYBRID_PARTS = ("p", "theta")


def hybrid_document(predictions: dict, oracle: dict, part: str) -> dict:
    """The hybrid predictions of one method: ``part`` ("p" or "theta_ref"'s "theta") from
    ``predictions``, the other from ``oracle``, for every pair of ``predictions``."""
    if part not in HYBRID_PARTS:
        raise ValueError(f"hybrid part must be one of {HYBRID_PARTS}, not {part!r}")
    converged = {(e["system"], e["task"]): e for e in oracle["pairs"]}
    pairs = []
    for entry in predictions["pairs"]:
        own = converged[(entry["system"], entry["task"])]
        p, theta = (entry, own) if part == "p" else (own, entry)
        pairs.append({"system": entry["system"], "task": entry["task"], "p": p["p"],
                      "theta_ref": theta["theta_ref"]})
    return {"method": f"hybrid_{part}_{predictions['method']}", "pairs": pairs}
