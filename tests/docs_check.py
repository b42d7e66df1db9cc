"""Checks of the project's Markdown pages: every relative link resolves, and every rule, target,
output file and config key a page names in backticks exists in the workflow.

What a page names, and how it is checked:
- ``[text](path)`` and ``![alt](path)``: the file exists (relative to the page), and a
  ``#anchor`` is a heading of that page;
- a ``snakemake ...`` command (inline or in a code block): its targets are rules or files a rule
  writes, the rules after ``--forcerun``/``--until`` are rules, a ``--configfile`` exists and a
  ``--config`` key is a config key;
- a backticked name right after "rule"/"rules" or before "rule"/"target"/"targets" (and the first
  cell of a table whose header is "rule"): a rule;
- a backticked path under ``results/``, ``{study}/`` or ``{root}/``: a file or folder a rule writes
  (wildcards in braces, ``{a,b}`` alternatives);
- a backticked path whose first part is a file or folder of the repository: it exists;
- a backticked ``a/b`` whose first part is a config key: a key of the config schema (config keys
  are written with slashes; a dotted ``a.b`` of a config key is refused).

Run as a script, ``python tests/docs_check.py ROOT`` prints the workflow's rules and the file
patterns they write, as JSON (the tests call it in a subprocess: Snakemake's API changes the
working directory).
"""

from __future__ import annotations

import itertools
import json
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

# Sample values of the wildcards a page may write in a path, to match paths and patterns.
SAMPLES = {
    "system": ["1", "2"], "s": ["1"], "task": ["01", "11"], "tt": ["01"], "k": ["0"],
    "shard": ["0"], "study": ["results", "results/evidence/split1_k7"], "seed": ["1", "101"],
    "tasks": ["7"], "method": ["direct", "burner", "copy", "oracle", "segment0.5"],
    "fidelity": ["approximate", "consistent"], "step": ["control_step", "drive_control_step"],
    "substeps": ["1", "2"], "structure": ["d2_k10_play_lag_enc"], "lam": ["0.5"],
    "part": ["p"], "name": ["fig8_hotstart"], "figure": ["table1_intervals"],
    "ext": ["png"], "setting": ["base"], "unit": ["splits"], "member": ["1"], "repeat": ["1"],
    "size": ["5"],
    "twin": ["twin", "twin_param_network"],
    "root": ["results", "results/evidence/fleets/fleet101", "results/evidence/difficulty/base",
             "results/evidence/difficulty/base/fleets/fleet101",
             "results/evidence/reading/virtual"],
}
NO_VALUE = {"-n", "--dry-run", "--force", "-f", "--forceall", "-F", "--quiet", "-q", "--lint",
            "--list-rules", "--printshellcmds", "-p", "--rerun-incomplete", "--summary",
            "--dag", "--rulegraph", "--unlock", "--touch", "--keep-going", "-k"}
ONE_VALUE = {"--cores", "-c", "--jobs", "-j", "--report", "--workflow-profile", "--profile",
             "--directory", "-d", "--sdm", "--executor", "-e", "--snakefile", "-s",
             "--rerun-triggers", "--scheduler", "--latency-wait"}
RULE_VALUES = {"--forcerun", "-R", "--until", "-U", "--omit-from", "-O", "--allowed-rules"}
LIST_VALUES = {"--configfile", "--configfiles", "--config", "-C", *RULE_VALUES}


@dataclass
class Workflow:
    """What a page may name: rules, their file patterns, the config schema, the repository."""

    root: Path
    rules: set[str]
    patterns: list[str]
    schema: dict

    @classmethod
    def load(cls, root: Path) -> Workflow:
        out = subprocess.run([sys.executable, __file__, str(root)], capture_output=True,
                             text=True, timeout=300, check=True)
        data = json.loads(out.stdout.strip().splitlines()[-1])
        return cls(root, set(data["rules"]), data["patterns"], load_schema(root))


def load_schema(root: Path) -> dict:
    """The config schema as the library reads it: the evidence's own schema inlined."""
    sys.path.insert(0, str(root / "workflow" / "scripts"))
    from hotstart.study.config import load_schema as library_schema

    return library_schema(root / "workflow" / "schemas" / "config.schema.yaml")


def _pattern_regex(pattern: str) -> re.Pattern:
    """A Snakemake file pattern (``{name}`` or ``{name,regex}``) as a regex."""
    out, pos = "", 0
    for m in re.finditer(r"\{(\w+)(?:,((?:[^{}]|\{[^{}]*\})*))?\}", pattern):
        out += re.escape(pattern[pos:m.start()]) + (f"(?:{m[2]})" if m[2] else "(?:.+)")
        pos = m.end()
    return re.compile(out + re.escape(pattern[pos:]))


def _samples(path: str) -> list[str] | None:
    """Concrete paths for a page's path with wildcards (None: a wildcard without samples)."""
    alternatives = [path]
    while any(re.search(r"\{[^{}]*,[^{}]*\}", a) for a in alternatives):
        expanded = []
        for a in alternatives:
            m = re.search(r"\{([^{}]*,[^{}]*)\}", a)
            if m is None:
                expanded.append(a)
                continue
            expanded += [a[:m.start()] + alt + a[m.end():] for alt in m[1].split(",")]
        alternatives = expanded
    out = []
    for a in alternatives:
        names = re.findall(r"\{(\w+)\}", a)
        if any(n not in SAMPLES for n in names):
            return None
        for values in itertools.product(*(SAMPLES[n] for n in names)):
            s = a
            for n, v in zip(names, values, strict=True):
                s = s.replace("{" + n + "}", v, 1)
            out.append(s)
    return out


def output_exists(wf: Workflow, path: str) -> bool:
    """Whether a rule writes the file (or, for a path ending in ``/``, into the folder)."""
    samples = _samples(path)
    if samples is None:
        return False
    files = [s for s in samples if not s.endswith("/")]
    folders = [s for s in samples if s.endswith("/")]
    regexes = [_pattern_regex(p) for p in wf.patterns]
    if any(r.fullmatch(s) for r in regexes for s in files):
        return True
    written = [c for p in wf.patterns
               for c in _samples(re.sub(r"\{(\w+),(?:[^{}]|\{[^{}]*\})*\}", r"{\1}", p)) or []]
    return any(c.startswith(f) for f in folders for c in written)


def _deref(schema: dict, node: dict) -> dict:
    while "$ref" in node:
        node = schema[node["$ref"].split("/")[1]][node["$ref"].split("/")[2]]
    return node


def config_key_exists(schema: dict, key: str) -> bool:
    """Whether ``a/b/c`` walks the config schema (properties, maps and list items)."""
    nodes = [schema]
    for part in key.strip("/").split("/"):
        nxt = []
        for node in nodes:
            node = _deref(schema, node)
            for alt in node.get("anyOf", []) + node.get("oneOf", []):
                nodes.append(alt)
            props = node.get("properties", {})
            if part in props:
                nxt.append(props[part])
            elif isinstance(node.get("additionalProperties"), dict):
                nxt.append(node["additionalProperties"])
            elif part.isdigit() and isinstance(node.get("items"), dict):
                nxt.append(node["items"])
        if not nxt:
            return False
        nodes = nxt
    return True


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(page: Path) -> set[str]:
    return {_slug(m[1]) for m in re.finditer(r"(?m)^#+\s+(.+)$", page.read_text())}


def check_links(page: Path, text: str) -> list[str]:
    errors = []
    for m in re.finditer(r"!?\[[^\]]*\]\(([^)\s]+)\)", text):
        link = m[1]
        if re.match(r"[a-z]+:", link):
            continue  # http(s), mailto: not checked here
        target, _, anchor = link.partition("#")
        path = (page.parent / target).resolve() if target else page
        if not path.exists():
            errors.append(f"{page.name}: dead link {link}")
        elif anchor and path.suffix == ".md" and anchor not in anchors(path):
            errors.append(f"{page.name}: no heading #{anchor} in {target or page.name}")
    return errors


def check_command(wf: Workflow, page: str, command: str) -> list[str]:
    """The targets, rules, config files and config keys of one ``snakemake`` command."""
    try:
        words = shlex.split(command, comments=True)
    except ValueError:
        return [f"{page}: cannot parse command: {command}"]
    errors, i, option = [], 1, None
    while i < len(words):
        word = words[i]
        if word.startswith("-"):
            option = word.split("=")[0]
            if option in ONE_VALUE:
                i += 1
                option = None
            elif option in NO_VALUE:
                option = None
            elif option not in LIST_VALUES:
                errors.append(f"{page}: unknown snakemake option {word} (add it to docs_check)")
                option = None
        elif option in RULE_VALUES:
            if word not in wf.rules:
                errors.append(f"{page}: {option} names no rule: {word}")
        elif option in ("--configfile", "--configfiles"):
            if not (wf.root / word).is_file():
                errors.append(f"{page}: no config file {word}")
        elif option in ("--config", "-C"):
            key = word.split("=")[0]
            if not config_key_exists(wf.schema, key):
                errors.append(f"{page}: --config names no config key: {key}")
        elif word not in wf.rules and not output_exists(wf, word):
            errors.append(f"{page}: snakemake target {word} is no rule and no file a rule writes")
        i += 1
    return errors


REPO_PATH = re.compile(r"[\w.{}*,-]+(/[\w.{}*,-]*)*")


def check_span(wf: Workflow, page: str, span: str) -> list[str]:
    """A backticked span that names a file, an output or a config key."""
    if span.startswith("snakemake "):
        return check_command(wf, page, span)
    if not REPO_PATH.fullmatch(span) or "/" not in span:
        return []
    first = span.split("/")[0]
    if first in ("results", "{study}", "{root}"):
        return [] if output_exists(wf, span) else [f"{page}: no rule writes {span}"]
    library = wf.root / "workflow" / "scripts" / "hotstart"
    for base in (wf.root, library):
        if (base / first).exists() and first not in wf.schema["properties"]:
            paths = _samples(span) if "{" in span else [span]
            if paths is None or not any(list(base.glob(p.rstrip("/"))) for p in paths):
                return [f"{page}: no file {span}"]
            return []
    if first in wf.schema["properties"]:
        if "." in span or "*" in span:
            return []
        return [] if config_key_exists(wf.schema, span) else [f"{page}: no config key {span}"]
    return []


def strip_code_blocks(text: str) -> tuple[str, list[str]]:
    """The text without fenced code blocks, and the lines of those blocks."""
    lines, prose, code, inside = [], [], [], False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            inside = not inside
            prose.append("")
            continue
        (code if inside else prose).append(line)
    lines = "\n".join(prose)
    return lines, code


RULE_BEFORE = re.compile(r"(?<![\w-])(?:rule|rules)\s+((?:`[^`]+`(?:,\s*|\s+and\s+|\s+or\s+)?)+)")
RULE_AFTER = re.compile(r"`([\w{}]+)`\s+(?:rule|target|targets|sub-target)\b")
DOTTED_KEY = re.compile(r"`([a-z_]+)\.([a-z_][a-z_0-9]*)`")


def check_page(wf: Workflow, page: Path, names: bool = True) -> list[str]:
    text = page.read_text()
    errors = check_links(page, text)
    if not names:
        return errors
    prose, code = strip_code_blocks(text)
    for line in code:
        if line.strip().startswith("snakemake"):
            errors += check_command(wf, page.name, line.strip())
    for m in RULE_BEFORE.finditer(prose):
        for name in re.findall(r"`([^`]+)`", m[1]):
            if name not in wf.rules:
                errors.append(f"{page.name}: no rule {name}")
    for m in RULE_AFTER.finditer(prose):
        if m[1] not in wf.rules:
            errors.append(f"{page.name}: no rule or target {m[1]}")
    header = None
    for line in prose.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if header is None:
                header = cells
            elif header[0] == "rule" and not set(cells[0]) <= set("-: "):
                for name in re.findall(r"`([^`]+)`", cells[0]):
                    if name not in wf.rules:
                        errors.append(f"{page.name}: no rule {name} (rules table)")
        else:
            header = None
    for span in re.findall(r"`([^`\n]+)`", prose):
        errors += check_span(wf, page.name, span)
    for m in DOTTED_KEY.finditer(prose):
        if m[1] in wf.schema["properties"] and config_key_exists(wf.schema, f"{m[1]}/{m[2]}"):
            errors.append(f"{page.name}: write config key {m[0]} with slashes: "
                          f"`{m[1]}/{m[2]}`")
    return errors


def _workflow_json(root: Path) -> str:
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings

    with SnakemakeApi(OutputSettings()) as api:
        wf = api.workflow(resource_settings=ResourceSettings(), config_settings=ConfigSettings(),
                          snakefile=root / "Snakefile", workdir=root)
        rules = wf._workflow.rules
        patterns = sorted({str(f) for r in rules for f in
                           [*r.output, *r.log, *([r.benchmark] if r.benchmark else [])]})
        return json.dumps({"rules": sorted(r.name for r in rules), "patterns": patterns})


if __name__ == "__main__":
    print(_workflow_json(Path(sys.argv[1]).resolve()))
