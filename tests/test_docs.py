"""The README and the docs pages: links resolve, and the rules, targets, output files and config
keys they name exist in the workflow (tests/docs_check.py says how each is recognised)."""

import re

import pytest

from conftest import ROOT
from docs_check import Workflow, check_page

PAGES = sorted([ROOT / "README.md", *(ROOT / "docs").rglob("*.md")])
EVIDENCE = ROOT / "docs" / "evidence"
FIXTURE = ROOT / "tests" / "fixtures" / "bad_page.md"


@pytest.fixture(scope="module")
def workflow():
    return Workflow.load(ROOT)


@pytest.mark.parametrize("page", PAGES, ids=[str(p.relative_to(ROOT)) for p in PAGES])
def test_page_names_only_what_exists(workflow, page):
    assert check_page(workflow, page) == []


def test_the_changelog_links_resolve(workflow):
    assert check_page(workflow, ROOT / "CHANGELOG.md", names=False) == []


def test_the_check_fails_on_a_bad_page(workflow):
    errors = check_page(workflow, FIXTURE)
    expected = [
        "bad_page.md: dead link docs/nowhere.md",
        "bad_page.md: no heading #no-such-section in ../../docs/method.md",
        "bad_page.md: no rule train_forests",
        "bad_page.md: snakemake target results/table2.csv is no rule and no file a rule writes",
        "bad_page.md: --forcerun names no rule: tabel1",
        "bad_page.md: no config key simulator/fidelty",
        "bad_page.md: no rule writes results/benchmark/sys{system}/run{task}.json",
        "bad_page.md: write config key `network.real_weight` with slashes: `network/real_weight`",
    ]
    assert sorted(errors) == sorted(expected), errors


def test_pages_open_with_their_purpose_and_commands():
    for page in sorted((ROOT / "docs").rglob("*.md")):
        text = page.read_text()
        head = text.split("\n## ", 1)[0]
        assert re.match(r"# .+\n\nWhat this page holds: ", text), page.name
        assert "```bash" in head, f"{page.name}: no commands before its first section"


def test_the_evidence_is_an_index_of_short_pages():
    pages = sorted(EVIDENCE.glob("*.md"))
    assert pages, "no pages in docs/evidence/"
    for page in pages:
        lines = len(page.read_text().splitlines())
        assert lines < 350, f"{page.name}: {lines} lines"
    index = (ROOT / "docs" / "evidence.md").read_text()
    assert len(index.splitlines()) < 150
    linked = set(re.findall(r"\]\(evidence/([\w.-]+\.md)(?:#[^)]*)?\)", index))
    assert linked == {p.name for p in pages}, sorted(linked ^ {p.name for p in pages})


def test_readme_is_short_and_opens_with_the_finding():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 160
    first_table = next(i for i, line in enumerate(lines) if line.startswith("| start |"))
    assert first_table < 30, "the findings table is not on the README's first screen"
    rows = []
    for line in lines[first_table:]:
        if not line.startswith("|"):
            break
        rows.append(line)
    for start in ("direct", "`identified`", "`twin`", "`true_model`", "oracle"):
        assert any(start in row for row in rows), start
