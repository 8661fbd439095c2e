"""The generated "Measured" sentence of claims comments (bench.claims.comments), and split composition."""

from __future__ import annotations

import json
import time

from omegaconf import OmegaConf

from bench.api import compose_config
from bench.claims import comments
from bench.claims.configs import arm_overrides, compose_split
from bench.claims.schema import DEFAULT_FILE, load_claims

FILE = """\
seeds: 3
claims:
  - id: first
    sentence: x
    # The hand-written prose stays. Measured (full tier, 9 seeds per member, recorded 2000-01-01 at
    # commit abc): remus100/paper pass (1 cm, N = 8). A stale note after it goes.
    expected:
      remus100/paper: pass
      qu_prototype/paper: refuted
  - id: second
    sentence: y
    expected: pass
  - id: third
    sentence: z
    # Not measured: left alone. Measured (old): kept.
    expected: pass
"""


def record(claim, plant, verdict, effect, members=8):
    return {"claim": claim, "plant": plant, "gains": "paper", "verdict": verdict, "effect_text": effect,
            "members": members}


MEASURED = [record("first", "remus100", "refuted", "-2.5 [-3, -2] cm"),
            record("first", "qu_prototype", "inconclusive", "0.1 [-1, 1] cm"),
            record("second", "remus100", "pass", "", 1),
            record("third", "remus100", "skipped", "")]


def test_sentence_replaces_the_old_one_and_what_follows_keeping_the_prose():
    text, changed = comments.commented_text(FILE, MEASURED, 3, "recorded 2026-12-17 at commit 1234567")
    assert changed == 2
    assert text == FILE.replace(
        "    # The hand-written prose stays. Measured (full"
        " tier, 9 seeds per member, recorded 2000-01-01 at\n"
        "    # commit abc): remus100/paper pass (1 cm, N = 8). A stale note after it goes.\n",
        "    # The hand-written prose stays. Measured (full tier,"
        " 3 seeds per member, recorded 2026-12-17 at commit\n"
        "    # 1234567): remus100/paper refuted (-2.5 [-3, -2] cm,"
        " N = 8); qu_prototype/paper inconclusive (0.1 [-1, 1]\n"
        "    # cm, N = 8).\n",
    ).replace(
        "    sentence: y\n",
        "    sentence: y\n    # Measured (full tier, 3 seeds per member, recorded"
        " 2026-12-17 at commit 1234567): remus100/paper pass (no\n"
        "    # value, N = 1).\n",
    )
    again, changed = comments.commented_text(text, MEASURED, 3, "recorded 2026-12-17 at commit 1234567")
    assert again == text and changed == 0


def test_lines_are_wrapped_at_the_width():
    long = [record("first", "remus100", "refuted", "-2.5 [-3, -2] cm")] * 12
    text, _ = comments.commented_text(FILE, long, 3, "recorded today")
    assert max(len(line) for line in text.splitlines()) <= comments.WIDTH


def test_the_module_rewrites_a_file_from_a_stored_claims_json(tmp_path, capsys):
    path = tmp_path / "claims.yaml"
    path.write_text(DEFAULT_FILE.read_text())
    claim = load_claims(path).claims[0]
    measured = [record(claim.id, "remus100", "refuted", "-1 [-2, -0.5] cm")]
    (tmp_path / "claims.json").write_text(json.dumps(measured))
    assert comments.main([str(tmp_path / "claims.json"), str(path)]) == 0
    assert "rewrote 1 comment(s)" in capsys.readouterr().out
    flat = " ".join(path.read_text().replace("\n    # ", " ").split())
    today = time.strftime("%Y-%m-%d", time.gmtime())
    assert (f"Measured (full tier, 10 seeds per member, read from claims.json of {today}): "
            "remus100/paper refuted (-1 [-2, -0.5] cm, N = 8). expected:") in flat
    assert load_claims(path).claims[0].expected == claim.expected
    assert comments.main([str(tmp_path / "missing.json"), str(path)]) == 2


def test_split_composition_equals_the_whole_one():
    """Methods and scenario entries composed apart give the resolved configuration of the whole."""
    spec = load_claims(DEFAULT_FILE)
    by_id = {c.id: c for c in spec.claims}
    cases = [(by_id["pitch-ranking"], "qu_prototype", "paper", 1, -2),  # an entry with z0 and amplitude
             (by_id["pitch-ranking"], "remus100", "paper", 3, 4),       # a staircase, no disturbance
             (by_id["tf-ordering-noiseless"], "remus100", "paper", 0, 0)]  # a parameter, ideal sensors
    for claim, plant, gains, arm, entry in cases:
        overrides = arm_overrides(claim, plant, gains, claim.arms[arm], claim.entries[entry])
        whole = OmegaConf.to_yaml(compose_config(overrides), resolve=True)
        assert OmegaConf.to_yaml(compose_split(overrides), resolve=True) == whole, overrides
