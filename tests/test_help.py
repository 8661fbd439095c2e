"""depthbench --help is depthbench's own page; every option of every script has a help line."""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import pytest
import yaml
from _support import cli

from bench.helptext import fast_page

ROOT = Path(__file__).resolve().parent.parent
INTERNAL = ("hydra", "gains", "table2", "claims", "suite", "vehicles")
"""conf/ folders that are not user-facing groups (gains is listed, but its tuned/ sets are internal)."""
SCRIPTS = ("bench/report/cli.py", "bench/claims/cli.py", "bench/tune/cli.py", "benchmarks/perf.py")


@pytest.fixture(scope="module")
def page(tmp_path_factory) -> str:
    proc = cli(["--help"], tmp_path_factory.mktemp("help"))
    return proc.stdout


def test_help_lists_every_user_facing_group_and_key_once(page):
    groups = sorted(p.name for p in (ROOT / "conf").iterdir() if p.is_dir() and p.name not in INTERNAL
                    and not p.name.startswith("_")) + ["gains"]
    for group in groups:
        lines = [line for line in page.splitlines() if re.match(rf"\s+\+?{group}\s", line)]
        assert len(lines) == 1, f"--help has {len(lines)} lines for the group {group!r}"
    config = yaml.safe_load((ROOT / "conf" / "config.yaml").read_text())
    for key in (k for k in config if k not in ("defaults", "hydra")):
        assert re.search(rf"^\s+{key}\s", page, flags=re.MULTILINE), f"--help has no line for {key!r}"


def test_help_hides_internal_groups_and_hydras_stock_page(page):
    assert "gains/tuned" not in page and "row1_proposed_proposed" not in page
    assert "powered by Hydra" not in page and "_target_" not in page
    assert re.search(r"^\s+guidance\s.*alos \| ilos \| los \| proposed", page, flags=re.MULTILINE)


def _hydra_page(args: list[str], capsys) -> str:
    """The page Hydra renders (composition, resolvers), bypassing the fast path of ``depthbench``."""
    from bench.app import main

    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_:
        main(["--help", *args])
    assert not exit_.value.code, capsys.readouterr().err[-3000:]
    return capsys.readouterr().out


@pytest.mark.parametrize("args", [[], ["plant=qu_prototype", "gains=tuned", "seeds=3", "log=metrics"]])
def test_fast_page_is_the_page_hydra_renders(args, tmp_path, monkeypatch, capsys):
    fast = cli([*args, "--help"], tmp_path).stdout  # the console command's own fast path
    assert fast == fast_page([*args, "--help"]) + "\n"
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", list(sys.argv))  # the command line sets it
    assert fast == _hydra_page(args, capsys)


@pytest.mark.parametrize("argv, added", [
    (["--help"], ["hydra/help=depthbench"]), (["-m", "seeds=3", "-h"], ["hydra/help=depthbench"]),
    (["--help", "hydra/help=default"], []),  # a page the user chose
    (["seeds=3"], []), (["--hydra-help"], []),  # no --help: the page is not composed
])
def test_the_help_page_is_selected_only_for_the_help(argv, added):
    from bench.app import help_page

    assert help_page(argv) == added


@pytest.mark.parametrize("args", [["--hydra-help"], ["+experiment=table2", "--help"],
                                  ["guidance.tf=6", "--help"], ["plant=nosuch", "--help"], ["seeds=3"]])
def test_fast_page_leaves_other_command_lines_to_hydra(args):
    assert fast_page(args) is None


def _add_argument_calls(path: Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "add_argument":
            yield node


@pytest.mark.parametrize("script", SCRIPTS)
def test_every_script_option_has_help(script):
    missing = [ast.unparse(n.args[0]) for n in _add_argument_calls(ROOT / script)
               if not any(k.arg == "help" for k in n.keywords)]
    assert missing == [], f"{script}: options without help= {missing}"
