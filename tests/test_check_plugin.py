"""bench.testing.check_plugin fails, naming the check, on deliberately broken plug-ins."""

from __future__ import annotations

import numpy as np
import pytest

from bench import testing
from bench.perrun import per_run
from bench.plugin import ChannelSample, Controller, Estimator, Guidance, Observation, check_positive
from bench.testing import CHECKS, Context, PluginCheckError, check_plugin, default_plant

REFERENCES = """

    References
    ----------
    Astrom, K. J. and Murray, R. M. (2008) Feedback Systems. Princeton University Press.
    """


class Proportional(Controller):
    __doc__ = "Saturated proportional elevator law (a conforming test plug-in)." + REFERENCES
    tunable = {"gain": 0.5}

    def __init__(self, gain: float = 0.5) -> None:
        self.gain = gain

    def reset(self, plant, h: float, batch: int) -> None:
        self.gain_ = per_run("proportional", "gain", self.gain, batch)
        self.delta_max_ = plant.delta_max

    def step(self, t: float, obs: Observation) -> np.ndarray:
        return np.clip(self.gain_ * obs.theta_e, -self.delta_max_, self.delta_max_)


class FirstGainOnly(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t: float, obs: Observation) -> np.ndarray:  # an array gain: only its first value
        gain = float(np.ravel(self.gain_)[0])
        return np.clip(gain * obs.theta_e, -self.delta_max_, self.delta_max_)


class WrongShape(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t, obs):
        return super().step(t, obs)[:, None]


class NoReferences(Proportional):
    """Saturated proportional elevator law, citing nothing."""


class AcceptsBadGain(Proportional):
    __doc__ = Proportional.__doc__

    def reset(self, plant, h, batch):  # no validation
        self.gain_ = self.gain
        self.delta_max_ = plant.delta_max


class NaNOutput(Proportional):
    __doc__ = Proportional.__doc__

    def reset(self, plant, h, batch):
        super().reset(plant, h, batch)
        self.k_ = 0

    def step(self, t, obs):
        out = super().step(t, obs)
        self.k_ += 1
        if self.k_ > 10:
            out[0] = np.nan
        return out


class NotVerbatim(Proportional):
    __doc__ = Proportional.__doc__

    def __init__(self, gain: float = 0.5) -> None:
        self.gain = abs(gain)  # a copy, not the object given


class DerivesInInit(Proportional):
    __doc__ = Proportional.__doc__

    def __init__(self, gain: float = 0.5) -> None:
        self.gain = gain
        self.gain_ = 2 * gain


class Unsaturated(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t, obs):
        return self.gain * obs.theta_e


class WrongSign(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t, obs):
        return -super().step(t, obs)


class BatchDependent(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t, obs):
        return super().step(t, obs) + 1e-3 * np.mean(obs.theta_e)


class Random(Proportional):
    __doc__ = Proportional.__doc__

    def step(self, t, obs):
        return super().step(t, obs) + 1e-6 * np.random.default_rng().standard_normal(len(obs.theta_e))


class GuidanceUpsideDown(Guidance):
    __doc__ = "Pitch reference pointing the wrong way (a broken test plug-in)." + REFERENCES

    def __init__(self, lookahead: float = 3.0) -> None:
        self.lookahead = lookahead

    def reset(self, plant, h, batch):
        check_positive("upside-down guidance", lookahead=self.lookahead)

    def step(self, t, obs):
        return -np.arctan(obs.z_e / self.lookahead)


class EstimatorOneOutput(Estimator):
    __doc__ = "Returns the measured value only, not its rate (a broken test plug-in)." + REFERENCES

    def __init__(self) -> None:
        pass

    def reset(self, plant, h, batch):
        pass

    def step(self, t, sample: ChannelSample):
        return sample.y


class NotAPlugin:
    """A class that is not a plug-in."""


@pytest.fixture(scope="module")
def plant():
    return default_plant()


def test_a_conforming_plugin_passes_every_check(plant):
    results = check_plugin(Proportional, plant)
    assert results == {c.name: "passed" for c in CHECKS if "controller" in c.kinds}


@pytest.mark.parametrize(("cls", "check", "reason"), [
    (WrongShape, "output_shapes", r"shape \(1, 1\), expected \(1,\)"),
    (NoReferences, "references", "lacks a numpydoc 'References' section"),
    (AcceptsBadGain, "bad_parameters", "gain=nan was accepted"),
    (NaNOutput, "finite_outputs", "non-finite output nan at run 0, step 10"),
    (NotVerbatim, "contract", "store parameter 'gain' verbatim"),
    (DerivesInInit, "contract", r"__init__ sets \['gain_'\]"),
    (Unsaturated, "saturation", "beyond the elevator limit"),
    (WrongSign, "sign_convention", "nose-up error must command a more positive"),
    (BatchDependent, "batch_invariance", "differs from the run alone"),
    (Random, "determinism", "two identical runs differ"),
    (GuidanceUpsideDown, "sign_convention", r"too deep \(z_e > 0\) must give nose up"),
    (EstimatorOneOutput, "output_shapes", "must return a tuple"),
    (NotAPlugin, "contract", "not a subclass of bench.plugin.Guidance"),
    (FirstGainOnly, "per_run_params", "differs"),
], ids=lambda v: v.__name__ if isinstance(v, type) else None)
def test_a_broken_plugin_fails_naming_the_check(plant, cls, check, reason):
    with pytest.raises(PluginCheckError, match=rf"failed check '{check}': .*{reason}") as info:
        check_plugin(cls, plant)
    assert isinstance(info.value, AssertionError)
    assert info.value.check == check


def test_an_instance_is_checked_with_its_parameters(plant):
    expected = r"failed check 'output_shapes': raised ValueError: proportional: gain must be a positive"
    with pytest.raises(PluginCheckError, match=expected):
        check_plugin(Proportional(gain=-1.0), plant)


def test_only_the_checks_asked_for_run(plant):
    assert check_plugin(NoReferences, plant, checks=["saturation"]) == {"saturation": "passed"}
    with pytest.raises(ValueError, match="unknown checks \\['nope'\\]; valid ones are"):
        check_plugin(Proportional, plant, checks=["nope"])


@pytest.fixture
def restore_checks():
    """Put the check list back as it was (the test below appends to the shared list in place)."""
    saved = list(testing.CHECKS)
    yield
    testing.CHECKS[:] = saved


@pytest.mark.usefixtures("restore_checks")
def test_a_check_can_be_appended(plant):
    @testing.check("gain_is_small", kinds=("controller",))
    def check_gain_is_small(ctx: Context) -> None:
        assert ctx.make().gain < 1, f"gain {ctx.params['gain']} is not small"

    assert check_plugin(Proportional, plant)["gain_is_small"] == "passed"
    with pytest.raises(PluginCheckError, match="failed check 'gain_is_small': gain 2.0 is not small"):
        check_plugin(Proportional(gain=2.0), plant)
    with pytest.raises(ValueError, match="already exists"):
        testing.check("gain_is_small")(check_gain_is_small)
    with pytest.raises(ValueError, match="unknown plug-in kinds"):
        testing.check("other", kinds=("plant",))


def test_docs_list_every_check_in_order():
    """docs/plugins.md's table of checks is bench.testing.CHECKS, one row per check, in order."""
    import re
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[1] / "docs" / "plugins.md").read_text()
    rows = re.findall(r"^\| `(\w+)` \| [\w ,]+ \| ", doc, flags=re.MULTILINE)
    assert rows == [c.name for c in CHECKS]


def test_strict_false_reports_a_missing_references_section_and_still_checks_behaviour():
    """An experiment without a References section passes with strict=False, with the failure named;
    a behavioural fault still raises."""
    results = check_plugin(NoReferences, checks=["contract", "references", "output_shapes"], strict=False)
    assert results["contract"] == "passed" and results["output_shapes"] == "passed"
    assert results["references"].startswith("failed (strict=False): NoReferences docstring lacks")
    with pytest.raises(PluginCheckError, match="references"):
        check_plugin(NoReferences, checks=["references"])
    with pytest.raises(PluginCheckError, match="output_shapes"):
        check_plugin(WrongShape, checks=["output_shapes"], strict=False)
