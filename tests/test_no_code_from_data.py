"""No code runs from data: every path a ``_target_`` can arrive by, with a payload that would create a file.

Each test hands depthbench a configuration whose ``_target_`` (or a pickle it
points to) would create ``PWNED`` in the test's folder, and checks that the
file is not created and that the refusal names the key (``bench.targets``).
Before the allowlist, each of these payloads created the file.
"""

from __future__ import annotations

import pickle
import warnings

import pytest
import yaml

import bench
from bench.config_check import ConfigError
from bench.targets import TargetNotAllowed, allowed_targets, check_targets

PWNED = "pwned"


def open_payload(group_keys: tuple[str, ...], path) -> list[str]:
    """Overrides making ``envelope`` a call of ``builtins.open(path, "w")`` (creates the file)."""
    return ["envelope._target_=builtins.open", *[f"~envelope.{k}" for k in group_keys],
            f"+envelope.file={path}", "+envelope.mode=w"]


ENVELOPE_KEYS = ("max_pitch_deg", "max_depth_error")


def nested_payload(path) -> str:
    """An override adding a nested node that calls ``builtins.open(path, "w")`` when instantiated."""
    return f"+scenario.extra={{_target_:builtins.open,file:{path},mode:w}}"


@pytest.mark.usefixtures("restore_logging")
def test_the_command_line_refuses_a_target_outside_the_allowlist(tmp_path, monkeypatch, capsys):
    from bench.app import main

    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as info:
        main([*open_payload(ENVELOPE_KEYS, tmp_path / PWNED), "seeds=1", f"results_dir={tmp_path / 'r'}"])
    assert info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err == ("depthbench: error: envelope._target_='builtins.open' is not allowed: a _target_ must be "
                   "a registered plug-in or one of depthbench's classes; valid ones here are "
                   "['bench.envelope.Envelope']")
    assert not (tmp_path / PWNED).exists() and not (tmp_path / "r").exists()


def test_a_nested_target_is_refused_too(tmp_path):
    """Hydra instantiates nested ``_target_`` nodes before their parent: those are checked as well."""
    with pytest.raises(ConfigError, match=r"^scenario\.extra\._target_='builtins.open' is not allowed"):
        bench.run(seeds=1, overrides=[nested_payload(tmp_path / PWNED)])
    assert not (tmp_path / PWNED).exists()


def test_the_python_api_refuses_it(tmp_path):
    with pytest.raises(ConfigError, match=r"^envelope\._target_='builtins.open' is not allowed"):
        bench.run(seeds=1, overrides=open_payload(ENVELOPE_KEYS, tmp_path / PWNED))
    assert not (tmp_path / PWNED).exists()


class _Payload:
    """Unpickling this calls ``open(path, "w")``: the stand-in for an arbitrary pickle payload."""

    def __init__(self, path) -> None:
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


def shared_folder(tmp_path):
    """A finished job folder whose stored ``config_resolved.yaml`` has a pickle-reading ``plant``."""
    from test_report import write_job

    job = tmp_path / "shared" / "0"
    write_job(job, "proposed", "proposed", 3.0)
    (tmp_path / "payload.pkl").write_bytes(pickle.dumps(_Payload(tmp_path / PWNED)))
    config = yaml.safe_load((job / "config_resolved.yaml").read_text())
    config["plant"] = {"_target_": "pandas.read_pickle", "filepath_or_buffer": str(tmp_path / "payload.pkl")}
    config["guidance"] = {"_target_": "guidance.proposed.ProposedGuidance", "tf": 10.0}
    config["controller"] = {"_target_": "controllers.proposed.ProposedController", "tc": 9.0}
    (job / "config_resolved.yaml").write_text(yaml.safe_dump(config))
    return job.parent


def test_the_report_of_a_shared_folder_runs_no_stored_target(tmp_path):
    """``depthbench-report`` reads stored configurations as data: a stored target is checked, not called."""
    from bench.report.cli import main

    folder = shared_folder(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert main([str(folder), "--out", str(tmp_path / "report"), "--no-plots"]) == 0
    assert not (tmp_path / PWNED).exists()
    page = (tmp_path / "report" / "report.md").read_text()
    assert "TargetNotAllowed: plant._target_='pandas.read_pickle' is not allowed" in page


def test_a_claims_override_is_checked_as_on_the_command_line(tmp_path, capsys):
    """A claims file's ``overrides`` go through the command line's checks: exit 2, never ``skipped``."""
    from test_claims import BASE, run_cli, write

    claim = dict(BASE, overrides=[*BASE["overrides"], nested_payload(tmp_path / PWNED)])
    code, _, err = run_cli(capsys, write(tmp_path, [claim]), "--out", tmp_path / "out")
    assert code == 2
    assert "claim 'cheap': field 'overrides': scenario.extra._target_='builtins.open' is not allowed" in err
    assert not (tmp_path / PWNED).exists()


@pytest.mark.parametrize("group, node", [
    ("plant", {"_target_": "plants.make_plant", "params": {"_target_": "os.system", "command": "x"}}),
    ("controller", {"_target_": "controllers.pd.PD", "_args_": [{"_target_": "builtins.eval"}]}),
    ("controller", {"_target_": "_faulty.FaultyPD"}),  # a class, but not registered
    ("sensors", {"_target_": "plants.Sensors"}),  # the right class by another path: refused too
])
def test_the_allowlist_refuses(group, node):
    with pytest.raises(TargetNotAllowed):
        check_targets(group, node)


def test_the_allowlist_takes_the_registered_plug_ins_and_depthbench_classes():
    assert "controllers.pd.PD" in allowed_targets("controller")
    assert "depthbench_example_controller.pidf.FilteredPID" in allowed_targets("controller")  # entry point
    assert allowed_targets("disturbance") == ["plants.disturbances.Ballast",
                                              "plants.disturbances.no_disturbance"]
    check_targets("plant", {"_target_": "plants.make_plant", "params": {"name": "remus100"}})


def test_a_class_registered_in_code_is_allowed(faulty_controller):
    check_targets("controller", {"_target_": "_faulty.FaultyPD", "faults": "none"})
