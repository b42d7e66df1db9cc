"""Table I (Sec. V): iterations saved and initial-motion improvement of each hot-start method.

Per system s and method m, over the validation pairs P_s of s:
    iterations saved = 1 - sum_{P_s} it_m / sum_{P_s} it_benchmark
    initial motion   = 1 - sum_{P_s} d_m  / sum_{P_s} d_benchmark
with it the iterations to converge (budget + 1 for a run that did not converge) and
d = ||x_slider,1 - x_slider,last||_2 of each run against its own last iteration (a run cut short
by a failed solve: against its benchmark's last iteration). "average" is the
mean of the system values (the paper's Avg. column); "pooled" applies the formulas over all
validation pairs at once. Values in percent.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .runfile import initial_motion, load

PAPER = {  # Table I of the paper, percent, by system id and "average"
    ("direct", "iterations_saved"): {1: 25, 2: 2, 3: 37, "average": 21},
    ("direct", "initial_motion"): {1: 53, 2: 43, 3: 61, "average": 52},
    ("burner", "iterations_saved"): {1: 42, 2: 26, 3: 64, "average": 44},
    ("burner", "initial_motion"): {1: 62, 2: 68, 3: 75, "average": 68},
}
METRICS = ("iterations_saved", "initial_motion")
MAX_SYSTEM_COLUMNS = 6  # more systems: the Markdown table shows the average and pooled only


def shown_systems(systems: list[str]) -> list[str]:
    """The system columns a table or figure shows: every system, or with more than
    ``MAX_SYSTEM_COLUMNS`` systems only the summary columns (average, pooled)."""
    if sum(s.isdigit() for s in systems) > MAX_SYSTEM_COLUMNS:
        return [s for s in systems if not s.isdigit()]
    return list(systems)


def paper_method(method: str) -> str:
    """The paper's approach a method belongs to (every simulator variant of ``burner``)."""
    return "burner" if method.startswith("burner") else method


def iterations(record: dict) -> int:
    """Iterations to converge, budget + 1 when the run did not converge."""
    it = record["iterations_to_converge"]
    return int(it) if it is not None else int(record["budget"]) + 1


def motion(record: dict, reference: dict) -> float:
    """d of a run: against its own last iteration, or, when a solve cut it short, against the
    last iteration of ``reference`` (the pair's benchmark run); NaN if neither ran to the end."""
    if not record["n_iterations"]:
        return float("nan")
    if record["n_iterations"] == record["budget"]:
        return initial_motion(record)
    if reference["n_iterations"] == reference["budget"]:
        first = np.asarray(record["x_slider"][0])
        return float(np.linalg.norm(first - np.asarray(reference["x_slider"][-1])))
    return float("nan")


def _saved(hot: list[dict], bench: list[dict]) -> dict[str, float]:
    """Both metrics over a set of pairs; pairs without a defined d leave the motion sums."""
    it_h = sum(iterations(r) for r in hot)
    it_b = sum(iterations(r) for r in bench)
    d = np.array([(motion(h, b), motion(b, b)) for h, b in zip(hot, bench, strict=True)])
    d = d[np.isfinite(d).all(axis=1)]
    d_h, d_b = d[:, 0].sum(), d[:, 1].sum()
    return {"iterations_saved": 100 * (1 - it_h / it_b),
            "initial_motion": 100 * (1 - d_h / d_b) if len(d) else float("nan")}


def table1(benchmark: dict[tuple[int, int], dict],
           hot: dict[str, dict[tuple[int, int], dict]], paper: bool = True) -> pd.DataFrame:
    """Tidy Table I: one row per method x metric x system (each system, average, pooled).

    ``benchmark`` maps (system, task) to benchmark run records; ``hot`` maps a method to its
    hot-started run records over the validation pairs. ``paper``: whether the systems are the
    paper's three machines, whose Table I values then stand beside ours (else NaN).
    """
    rows = []
    for method, runs in hot.items():
        pairs = sorted(runs)
        systems = sorted({s for s, _ in pairs})
        per_system = {}
        for s in systems:
            mine = [p for p in pairs if p[0] == s]
            per_system[s] = (_saved([runs[p] for p in mine], [benchmark[p] for p in mine]), mine)
        pooled = _saved([runs[p] for p in pairs], [benchmark[p] for p in pairs])
        for metric in METRICS:
            values_paper = PAPER.get((paper_method(method), metric)) if paper else None
            for s in systems:
                values, mine = per_system[s]
                rows.append({"method": method, "metric": metric, "system": str(s),
                             "value": values[metric],
                             "paper": (float(values_paper.get(s, np.nan)) if values_paper
                                       else np.nan),
                             "n_pairs": len(mine),
                             "n_not_converged": sum(not runs[p]["converged"] for p in mine)})
            rows.append({"method": method, "metric": metric, "system": "average",
                         "value": float(np.mean([per_system[s][0][metric] for s in systems])),
                         "paper": float(values_paper["average"]) if values_paper else np.nan,
                         "n_pairs": len(pairs),
                         "n_not_converged": sum(not runs[p]["converged"] for p in pairs)})
            rows.append({"method": method, "metric": metric, "system": "pooled",
                         "value": pooled[metric], "paper": np.nan, "n_pairs": len(pairs),
                         "n_not_converged": sum(not runs[p]["converged"] for p in pairs)})
    return pd.DataFrame(rows, columns=["method", "metric", "system", "value", "paper", "n_pairs",
                                       "n_not_converged"])


def markdown(table: pd.DataFrame, benchmark_not_converged: int) -> str:
    """Table I as the paper lays it out, ours beside the paper's in each cell.

    With more than ``MAX_SYSTEM_COLUMNS`` systems only the average and pooled columns are shown
    (the CSV keeps every system).
    """
    names = {"direct": "Direct", "burner": "Burner-run", "mean": "Mean (baseline)",
             "copy": "Copy (baseline)", "oracle": "Oracle (ceiling)",
             "identified": "Identified (no learning)", "twin": "Twin start"}
    labels = {"iterations_saved": "iterations saved", "initial_motion": "initial motion"}
    all_cols = list(table["system"].unique())
    n_systems = sum(c.isdigit() for c in all_cols)
    cols = shown_systems(all_cols)
    head = ["", *[f"Sys. {c}" if c.isdigit() else c.capitalize() for c in cols]]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (method, metric), block in table.groupby(["method", "metric"], sort=False):
        cells = []
        for c in cols:
            row = block[block["system"] == c].iloc[0]
            paper = "" if np.isnan(row["paper"]) else f" ({row['paper']:.0f}%)"
            cells.append(f"{row['value']:.0f}%{paper}")
        name = f"{names.get(method, method)}: {labels[metric]}"
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    counts = [f"{names.get(m, m)} {int(b[b['system'] == 'pooled']['n_not_converged'].iloc[0])}"
              for m, b in table.groupby("method", sort=False)]
    has_paper = bool(table["paper"].notna().any())
    lines.append("")
    lines.append(("Ours, with the paper's value in brackets. " if has_paper else "")
                 + "Not converged within the budget "
                 f"(counted as budget + 1): {', '.join(counts)}; benchmark "
                 f"{benchmark_not_converged} (validation pairs).")
    if len(cols) < len(all_cols):
        lines.append(f"The {n_systems} systems' own columns are in table1.csv.")
    return "\n".join(lines) + "\n"


def markdown_to_html(text: str, title: str) -> str:
    """A standalone HTML page of a Markdown pipe table and the paragraphs after it, so that the
    Snakemake report shows the table itself rather than a file to download."""
    from html import escape

    lines = text.strip().splitlines()
    rows = [line for line in lines if line.startswith("|")]
    notes = [line for line in lines if line.strip() and not line.startswith("|")]
    cells = [[escape(c.strip()) for c in row.strip("|").split("|")] for row in rows
             if not set(row.replace("|", "").strip()) <= {"-"}]
    head, body = cells[0], cells[1:]
    out = ["<!DOCTYPE html>", "<html><head><meta charset=\"utf-8\">",
           f"<title>{escape(title)}</title>",
           "<style>body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}"
           "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
           "td:first-child,th:first-child{text-align:left}</style></head><body>",
           f"<h3>{escape(title)}</h3>", "<table>",
           "<tr>" + "".join(f"<th>{c}</th>" for c in head) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in body]
    out.append("</table>")
    out += [f"<p>{escape(n)}</p>" for n in notes]
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def markdown_to_rst(text: str, title: str) -> str:
    """A Markdown pipe table and the paragraphs after it as reStructuredText (a list-table), so
    that the report's opening page can include the table itself."""
    lines = text.strip().splitlines()
    rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in lines
            if line.startswith("|") and not set(line.replace("|", "").strip()) <= {"-"}]
    notes = [line for line in lines if line.strip() and not line.startswith("|")]

    def cell(text: str) -> str:
        return text.replace("\\", "\\\\").replace("*", "\\*").replace("`", "\\`") or " "

    out = [f".. list-table:: {title}", "   :header-rows: 1", ""]
    for row in rows:
        out.append(f"   * - {cell(row[0])}")
        out += [f"     - {cell(c)}" for c in row[1:]]
    out.append("")
    out += [cell(n) + "\n" for n in notes]
    return "\n".join(out).rstrip() + "\n"


def load_study_runs(pairs: list[tuple[int, int]], benchmark: list[str], hotstart: list[str],
                    methods: list[str]) -> tuple[dict, dict[str, dict]]:
    """The benchmark and each method's run records of a study's validation pairs, by pair.

    ``benchmark`` lists one run file per pair in ``pairs`` order; ``hotstart`` the same for each
    method (paths contain ``/hotstart/<method>/``).
    """
    bench = {pair: load(path) for pair, path in zip(pairs, benchmark, strict=True)}
    hot = {}
    for method in methods:
        paths = [p for p in hotstart if f"/hotstart/{method}/" in p]
        hot[method] = {pair: load(path) for pair, path in zip(pairs, paths, strict=True)}
    return bench, hot
