"""The findings table: each cell from the table it names, the hardest level apart, the report's
figures inline."""

from __future__ import annotations

import base64

import numpy as np
import pandas as pd

from hotstart.study.findings import figure_rst, findings_markdown, findings_table, start_label

SUMMARY = pd.DataFrame([
    # Table I over the splits: the paper's approaches at the average column, and a system's
    {"method": "direct", "fidelity": "", "metric": "iterations_saved", "system": "average",
     "mean": -12.2, "ci_low": -19.4, "ci_high": -4.1, "n_splits": 10, "paper": 21.0},
    {"method": "direct", "fidelity": "", "metric": "iterations_saved", "system": "1",
     "mean": 50.0, "ci_low": 40.0, "ci_high": 60.0, "n_splits": 10, "paper": 25.0},
    {"method": "burner", "fidelity": "approximate", "metric": "iterations_saved",
     "system": "average", "mean": 3.6, "ci_low": 0.2, "ci_high": 7.4, "n_splits": 10,
     "paper": 44.0},
    {"method": "burner", "fidelity": "consistent", "metric": "iterations_saved",
     "system": "average", "mean": 99.0, "ci_low": 98.0, "ci_high": 100.0, "n_splits": 10,
     "paper": 44.0},
])
GAP = pd.DataFrame([
    {"kind": kind, "method": m, "metric": "iterations_saved", "system": "average", "mean": v,
     "ci_low": v - 1, "ci_high": v + 1, "n": 10}
    for m, v in (("identified", 62.4), ("burner/consistent", 33.0), ("oracle", 62.6))
    for kind, v in (("saving", v), ("minus reference", v - 60))
])


def conditions() -> pd.DataFrame:
    rows = []
    # level: (identified, oracle); the oracle saves least at shaft
    for name, ident, oracle in (("today", 69.5, 69.9), ("stribeck", 69.1, 70.1),
                                ("shaft", 23.0, 30.0), ("cogging", 71.4, 72.0)):
        for m, v in (("identified", ident), ("oracle", oracle)):
            rows.append({"condition": name, "method": m, "machines_saved": v + 5, "fleets": 3,
                         "fleets_mean": v, "fleets_low": v - 3, "fleets_high": v + 3})
    return pd.DataFrame(rows)


def table(levels=("stribeck", "shaft", "cogging")) -> pd.DataFrame:
    return findings_table(SUMMARY, GAP, conditions(),
                          ["direct", "burner", "burner_consistent", "identified", "oracle",
                           "param_network"], list(levels), "approximate")


def test_each_cell_comes_from_the_table_it_names():
    t = table().set_index("method")
    assert t.loc["direct", "splits_mean"] == -12.2 and t.loc["direct", "paper"] == 21.0
    assert t.loc["burner", "splits_mean"] == 3.6  # the default fidelity's network, not consistent
    assert t.loc["burner_consistent", "splits_mean"] == 33.0  # the gap table's saving
    assert np.isnan(t.loc["burner_consistent", "paper"])
    assert t.loc["identified", "splits_mean"] == 62.4 and t.loc["identified", "splits"] == 10
    assert t.loc["identified", "fleets_mean"] == 69.5  # today's fleets
    assert np.isnan(t.loc["direct", "fleets_mean"])  # not in the conditions table
    assert "param_network" not in t.index  # measured nowhere: no row


def test_the_hardest_level_by_the_oracle_stands_apart():
    t = table().set_index("method")
    assert set(t["hardest_level"]) == {"shaft"}
    assert t.loc["identified", "levels_low"] == 69.1 and t.loc["identified", "levels_high"] == 71.4
    assert t.loc["identified", "hardest_saved"] == 23.0 and t.loc["identified", "levels"] == 2
    md = findings_markdown(table(), "95%", "")
    assert "| 3 levels the simulator lacks (shaft) |" in md.splitlines()[0] + " |"
    row = next(line for line in md.splitlines() if line.startswith("| `identified`"))
    assert row.endswith("| 62 [61, 63] | 70 [66, 72] | 69 to 71 (23) |  |"), row


def test_one_level_is_no_range_and_has_no_hardest():
    t = table(levels=("cogging",)).set_index("method")
    assert set(t["hardest_level"]) == {""}
    md = findings_markdown(t.reset_index(), "95%", "")
    assert "| 1 level the simulator lacks |" in md
    row = next(line for line in md.splitlines() if line.startswith("| oracle"))
    assert "| 72 |" in row


def test_the_sized_network_is_named_by_its_set():
    assert start_label("burner_consistent_n10000") == (
        "the same, 10,000 simulated machines", "all four")
    assert start_label("identified")[1] == "burner run, structure"


def test_a_figure_is_inline_in_lines_docutils_takes():
    png = bytes(range(256)) * 40
    text = figure_rst(png, "the gap figure", "How far  each\nstart is.")
    assert max(len(line) for line in text.splitlines()) < 200
    start = text.index("base64,") + len("base64,")
    data = "".join(text[start:text.index('"', start)].split())
    assert base64.b64decode(data) == png
    assert text.rstrip().endswith("How far each start is.")


def test_a_value_that_rounds_to_zero_is_written_0():
    low = conditions()
    low.loc[(low["condition"] == "cogging") & (low["method"] == "identified"), "fleets_mean"] = -0.4
    t = findings_table(SUMMARY, GAP, low, ["identified"], ["stribeck", "shaft", "cogging"],
                       "approximate")
    assert "| 0 to 69 (23) |" in findings_markdown(t, "95%", "")
