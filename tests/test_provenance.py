"""Every default value in the configs states its provenance, by a rule a test can check.

The rule (``docs/references.md``, "How provenance is written"): the comment on a
key's line (with the indented comment lines right below it), or a header entry
that starts with the key's name (``#   name = value : why``), must hold a
citation (author and year), a ``docs/<page>.md`` link, a shared rule
``rule:<name>`` from the list in ``docs/references.md``, or ``ASSUMED:``
followed by a reason.  A comment that merely exists (``# kg``) is not enough.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
CONF = ROOT / "conf"
DOCS = ROOT / "docs" / "references.md"
GROUPS = ("guidance", "controller", "estimator", "disturbance", "sensors", "plant")
EXEMPT = {"_target_", "name", "backend", "ideal", "seed_base", "file", "relative_to_trim"}
"""Keys that choose what runs rather than carry a value with a source (docs/references.md)."""
CODE = ("bench", "plants", "guidance", "controllers", "estimators", "benchmarks", "hydra_plugins")

CITATION = re.compile(r"\b[A-Z][A-Za-z-]+(?:'s)?(?: et al\.)?,? \(?(?:19|20)\d\d\b")
DOCS_LINK = re.compile(r"\bdocs/[\w-]+\.md\b")
RULE = re.compile(r"\brule:([a-z][a-z-]*)")
ASSUMED = re.compile(r"\bASSUMED:\s*\S+(?:\s+\S+){2,}")
ENTRY = re.compile(r"^#\s{1,3}(?P<names>[A-Za-z_][\w]*(?:\s*,\s*[A-Za-z_]\w*)*)\s*(?:=|:)")


def shared_rules() -> set[str]:
    """The rule names defined in docs/references.md's "Shared rules" section."""
    text = DOCS.read_text()
    section = text.split("## Shared rules", 1)[1].split("\n## ", 1)[0]
    return set(re.findall(r"^- `rule:([a-z][a-z-]*)`", section, flags=re.MULTILINE))


def parameter_keys(data: dict, group: str) -> list[str]:
    """The keys whose values need a provenance (a plant's coefficients are under ``params``)."""
    keys = data.get("params", {}) if group == "plant" else data
    return [k for k in keys if k not in EXEMPT]


def comment_blocks(text: str) -> dict[str, str]:
    """Provenance text per key: its line's comment and continuations, plus header entries naming it."""
    lines = text.splitlines()
    blocks: dict[str, list[str]] = {}
    # header entries: a comment line "#   a, b = ... : ..." (indent 1-3) and its deeper continuations
    i = 0
    while i < len(lines) and lines[i].startswith("#"):
        m = ENTRY.match(lines[i])
        if m:
            entry = [lines[i]]
            j = i + 1
            while j < len(lines) and re.match(r"^#\s{4,}\S", lines[j]):
                entry.append(lines[j])
                j += 1
            for name in re.split(r"\s*,\s*", m["names"]):
                blocks.setdefault(name, []).extend(entry)
        i += 1
    # inline comments of "key: value  # ..." and the indented comment-only lines below them
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*)([A-Za-z_]\w*):[^#]*#(.*)$", line)
        if not m:
            continue
        block = [m[3]]
        j = i + 1
        while j < len(lines) and re.match(r"^\s+#", lines[j]):
            block.append(lines[j].split("#", 1)[1])
            j += 1
        blocks.setdefault(m[2], []).extend(block)
    return {k: " ".join(v) for k, v in blocks.items()}


def provenance_problems(path: Path, group: str, rules: set[str]) -> list[str]:
    """What is wrong with the provenance of each parameter of one config file (empty: nothing)."""
    text = path.read_text()
    blocks = comment_blocks(text)
    problems = []
    for key in parameter_keys(yaml.safe_load(text) or {}, group):
        block = blocks.get(key, "")
        unknown = sorted(set(RULE.findall(block)) - rules)
        if unknown:
            problems.append(f"{path.name}: {key!r} names unknown shared rules {unknown}; "
                            f"docs/references.md defines {sorted(rules)}")
        elif not (CITATION.search(block) or DOCS_LINK.search(block) or RULE.search(block)
                  or ASSUMED.search(block)):
            problems.append(f"{path.name}: {key!r} has no provenance (a citation 'Author (year)', a "
                            "docs/ page, a rule:<name> or 'ASSUMED: <reason>'); its comments: "
                            f"{block.strip()!r}")
    return problems


CONFIGS = sorted((g, p) for g in GROUPS for p in (CONF / g).glob("*.yaml"))


def test_docs_define_the_shared_rules():
    assert {"lookahead", "bandwidth", "trim-start", "model-gain", "off"} <= shared_rules()


@pytest.mark.parametrize(("group", "path"), CONFIGS, ids=[f"{g}-{p.stem}" for g, p in CONFIGS])
def test_every_parameter_states_its_provenance(group, path):
    assert provenance_problems(path, group, shared_rules()) == []


BAD = """\
# A made-up law, Someone (2020).
# Gain provenance:
#   gain = 2 : Someone (2020), Table 3.
#   other = 1 : ASSUMED
_target_: x.Y
gain: 2.0
other: 1.0
speed: 1.5      # m/s
limit: 3.0      # deg, rule:nonexistent
window: 4.0     # ASSUMED: short against the plant's time constant
"""


def test_a_key_without_provenance_is_rejected(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    problems = provenance_problems(path, "controller", shared_rules())
    assert [p.split("'")[1] for p in problems] == ["other", "speed", "limit"]
    assert "ASSUMED: <reason>" in problems[0] and "'m/s'" in problems[1]
    assert "unknown shared rules ['nonexistent']" in problems[2]


def test_the_method_header_does_not_count_as_a_key_s_provenance(tmp_path):
    """A key named only in the header's description of the method (with its citation) still fails."""
    path = tmp_path / "bad.yaml"
    path.write_text("# Law of Someone (2020): y = kappa x.\n_target_: x.Y\nkappa: 0.1\n")
    assert len(provenance_problems(path, "guidance", shared_rules())) == 1
    path.write_text("# Law of Someone (2020): y = kappa x.\n#   kappa = 0.1 : Someone (2020), Eq. 4.\n"
                    "_target_: x.Y\nkappa: 0.1\n")
    assert provenance_problems(path, "guidance", shared_rules()) == []


@pytest.mark.parametrize("comment", ["Prestero (2001)", "Qu et al. (2025) Eq. 7", "Fossen & Aguiar 2024",
                                     "see docs/references.md", "rule:lookahead",
                                     "ASSUMED: no source gives it"])
def test_accepted_forms(tmp_path, comment):
    path = tmp_path / "good.yaml"
    path.write_text(f"_target_: x.Y\nvalue: 1.0  # {comment}\n")
    assert provenance_problems(path, "guidance", shared_rules()) == []


def slug(heading: str) -> str:
    """GitHub's anchor for a Markdown heading."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_docs_links_in_configs_and_code_resolve():
    """Every ``docs/<page>.md#anchor`` cited in conf/ or the code names an existing page and heading."""
    sources = [*CONF.rglob("*.yaml"), *(p for d in CODE for p in (ROOT / d).rglob("*.py"))]
    links = {m for path in sources for m in re.findall(r"docs/([\w-]+\.md)(?:#([\w-]+))?", path.read_text())}
    assert links
    for page, anchor in links:
        doc = ROOT / "docs" / page
        assert doc.is_file(), f"docs/{page} does not exist"
        if anchor:
            headings = {slug(h) for h in re.findall(r"^#+ (.+)$", doc.read_text(), flags=re.MULTILINE)}
            assert anchor in headings, f"docs/{page}#{anchor}: no such heading"


def test_nothing_cites_files_outside_the_repository():
    """Docs, configs and code cite papers and docs/ pages, never notes kept beside the repository."""
    outside = re.compile(r"REFERENCES(?:\.md| section| \d)|\.\./shared|/work/")
    files = [ROOT / "README.md", *(ROOT / "docs").rglob("*.md"), *CONF.rglob("*.yaml"),
             ROOT / "results" / "README.md", *(ROOT / "results" / "reference").rglob("*.md"),
             *(p for ext in ("*.md", "*.yaml", "*.py", "*.toml") for p in (ROOT / "examples").rglob(ext)
               if "build" not in p.parts),
             *(p for d in (*CODE, "tests") for p in (ROOT / d).rglob("*.py") if p != Path(__file__))]
    hits = [f"{p.relative_to(ROOT)}:{i}" for p in files
            for i, line in enumerate(p.read_text().splitlines(), 1) if outside.search(line)]
    assert hits == []


def test_readme_conventions_quote_the_configs():
    """docs/inside.md's "Conventions and decisions" numbers are the committed configs' values."""
    text = " ".join((ROOT / "docs" / "inside.md").read_text().split())
    remus = yaml.safe_load((CONF / "plant" / "remus100.yaml").read_text())["params"]
    noisy = yaml.safe_load((CONF / "sensors" / "noisy.yaml").read_text())
    ballast = yaml.safe_load((CONF / "disturbance" / "ballast.yaml").read_text())
    assert (f"REMUS 100 uses B = {remus['B']:g} N, Mqq = {remus['Mqq']:g} (adjusted), the appendix fin "
            f"derivatives and u = {remus['u']:g} m/s") in text
    assert (f"{1000 * noisy['depth_std']:g} mm depth and {noisy['pitch_std_deg']:g} deg pitch. The gyro has "
            f"{noisy['gyro_std_deg_s']:g} deg/s (assumed)") in text
    assert ballast["x_fraction"] == 0.25  # "L/4"
    assert (f"takes on {100 * ballast['mass_fraction']:g} % of the vehicle mass at a tank L/4 forward of "
            f"the CB, filling over {ballast['fill_time']:g} s from t = {ballast['onset']:g} s") in text
