"""The vertical-plane plant against an independent integration of the model in docs/references.md.

The right-hand side below is written afresh from the reference equations (named
coefficients, an explicit 2 x 2 mass matrix solved with ``numpy.linalg.solve``, the
ballast ramp of section 5 evaluated from the ``Ballast`` attributes); it never calls
``plants.vertical.rhs``, ``ballast_mass`` or ``PlantParams.mass_matrix``.  It is
integrated by DOP853 at rtol = atol = 1e-12, piecewise between control instants with
the elevator held (ZOH) and split at the kinks of the ballast fill ramp.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import warnings
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from _support import NUMPY_TWIN
from omegaconf import OmegaConf
from scipy.integrate import solve_ivp

import plants
from controllers.replay import DEFAULT_FILE, load_elevator_csv
from plants import plant as plant_module
from plants.params import PlantParams

CONF = Path(__file__).resolve().parents[1] / "conf" / "plant"
G = 9.81  # m/s^2, the ballast weight dm g (docs/references.md)
H = 0.05  # control period (s)
T_END = 30.0


def plant_config(name: str) -> dict:
    cfg = OmegaConf.to_container(OmegaConf.load(CONF / f"{name}.yaml"))
    cfg.pop("_target_")
    return cfg


def make_plant(name: str = "remus100", **overrides) -> plants.VerticalPlane:
    cfg = plant_config(name)
    cfg.update(overrides)
    return plants.make_plant(**cfg)


def quiet_trim(plant: plants.VerticalPlane):
    """Trim without the 'more than half the elevator range' warning (REMUS trims at -8.7 deg)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return plant.trim()


# --------------------------------------------------------------------------------------
# independent model (docs/references.md: the model, the ballast disturbance)
# --------------------------------------------------------------------------------------
class IndependentModel:
    """Heave-pitch equations of docs/references.md (Prestero 2001) with the ballast water."""

    def __init__(self, p: PlantParams, ballast: plants.Ballast | None = None) -> None:
        self.p = p
        self.mass = np.array([
            [p.m - p.Zwd, -(p.m * p.xg + p.Zqd)],
            [-(p.m * p.xg + p.Mwd), p.Iyy - p.Mqd],
        ])
        if ballast is None:
            self.onset, self.fill, self.water, self.xt, self.zt = 0.0, 0.0, 0.0, 0.0, 0.0
        else:
            self.onset = ballast.onset
            self.fill = ballast.fill_time
            self.water = ballast.mass_fraction * p.m
            self.xt = ballast.x_fraction * p.length
            self.zt = ballast.z_tank

    def kinks(self) -> list[float]:
        """Times where the fill ramp is not smooth."""
        return [self.onset, self.onset + self.fill] if self.water > 0 else []

    def dm(self, t: float) -> float:
        if self.water == 0.0:
            return 0.0
        if self.fill == 0.0:
            return self.water if t >= self.onset else 0.0
        return self.water * min(1.0, max(0.0, (t - self.onset) / self.fill))

    def forces(self, w, q, th, delta, dm):
        p = self.p
        u = p.u
        s, c = math.sin(th), math.cos(th)
        heave = (
            (p.W - p.B) * c
            + p.Zww * w * abs(w)
            + p.Zqq * q * abs(q)
            + p.Zuw * u * w
            + (p.Zuq + p.m) * u * q
            + p.m * p.zg * q**2
            + p.Zuuds * u**2 * delta
            + dm * G * c  # Z_d
        )
        pitch = (
            -(p.zg * p.W - p.zb * p.B) * s
            - (p.xg * p.W - p.xb * p.B) * c
            + p.Mww * w * abs(w)
            + p.Mqq * q * abs(q)
            + (p.Muq - p.m * p.xg) * u * q
            + p.Muw * u * w
            - p.m * p.zg * w * q
            + p.Muuds * u**2 * delta
            - dm * G * (self.zt * s + self.xt * c)  # M_d
        )
        return heave, pitch

    def f(self, t, x, delta):
        w, q, z, th = x
        heave, pitch = self.forces(w, q, th, delta, self.dm(t))
        w_dot, q_dot = np.linalg.solve(self.mass, [heave, pitch])
        z_dot = -self.p.u * math.sin(th) + w * math.cos(th)
        return np.array([w_dot, q_dot, z_dot, q])

    def integrate(self, x0, deltas, h):
        """States at every control instant ``k h`` (rows), elevator ``deltas[k]`` held on ``[kh, kh+h)``."""
        x = np.array(x0, float)
        out = [x.copy()]
        for k, delta in enumerate(deltas):
            a, b = k * h, (k + 1) * h
            cuts = [a] + [c for c in self.kinks() if a < c < b] + [b]
            for t0, t1 in itertools.pairwise(cuts):
                sol = solve_ivp(self.f, (t0, t1), x, method="DOP853", rtol=1e-12, atol=1e-12,
                                args=(float(delta),))
                assert sol.success, sol.message
                x = sol.y[:, -1]
            out.append(x.copy())
        return np.array(out)


def doublet_sequence(plant: plants.VerticalPlane, n_steps: int, h: float) -> np.ndarray:
    """Bundled doublet plus trim, sampled (ZOH) at the control instants, within the limit."""
    t_file, d_file = load_elevator_csv(DEFAULT_FILE)
    _, d0 = quiet_trim(plant)
    t = h * np.arange(n_steps)
    idx = np.searchsorted(t_file, t + 1e-9, side="right") - 1
    deltas = d_file[np.maximum(idx, 0)] + d0
    assert np.all(np.abs(deltas) <= plant.delta_max)  # no clipping needed: a clean test input
    return deltas


def run_kernel(plant: plants.VerticalPlane, x0, deltas, h, dvec, batch: int = 1) -> np.ndarray:
    """Drive the plant's kernel; returns the states of run 0 at every control instant."""
    kernel = plant.kernel()
    n_sub = plant.substeps(h)
    x = np.repeat(np.asarray(x0, float)[:, None], batch, axis=1)
    out = [x[:, 0].copy()]
    for k, delta in enumerate(deltas):
        kernel(x, np.full(batch, delta), k * h, h, n_sub, plant.p, dvec)
        # every column saw the same input: they must stay identical
        assert np.array_equal(x, np.repeat(x[:, :1], batch, axis=1))
        out.append(x[:, 0].copy())
    return np.array(out)


BALLAST = plants.Ballast(onset=5.0, fill_time=5.0)  # kinks at 5 s and 10 s, inside the window


@pytest.fixture(scope="module")
def remus() -> plants.VerticalPlane:
    return make_plant("remus100", dt=0.01, backend="numpy")


@pytest.fixture(scope="module")
def doublet(remus):
    n = round(T_END / H)
    return doublet_sequence(remus, n, H)


@pytest.fixture(scope="module")
def reference(remus, doublet):
    """High-accuracy states at the control instants over 30 s (doublet + ballast)."""
    x0, _ = quiet_trim(remus)
    return IndependentModel(remus.params, BALLAST).integrate(x0, doublet, H)


# --------------------------------------------------------------------------------------
# plant against the independent integration
# --------------------------------------------------------------------------------------
def test_independent_model_agrees_with_plant_derivatives(remus):
    """Same equations, evaluated at random states: the independent rhs and the plant's agree."""
    rng = np.random.default_rng(1)
    model = IndependentModel(remus.params, BALLAST)
    dvec = BALLAST.pack(remus.params)
    for _ in range(50):
        x = rng.normal(0.0, [0.3, 0.3, 5.0, 0.5])
        delta = rng.uniform(-remus.delta_max, remus.delta_max)
        t = rng.uniform(0.0, 15.0)
        mine = model.f(t, x, delta)
        theirs = remus.derivatives(x, delta, t, dvec)
        np.testing.assert_allclose(theirs, mine, rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize("backend", [NUMPY_TWIN, "numba"])
def test_plant_matches_independent_integration(backend, doublet, reference):
    plant = make_plant("remus100", dt=0.01, backend=backend)
    x0, _ = quiet_trim(plant)
    states = run_kernel(plant, x0, doublet, H, BALLAST.pack(plant.params), batch=3)
    err = np.abs(states - reference).max(axis=0)
    # the doublet and the ballast really excite the model (not a trivially quiet run)
    assert np.ptp(reference[:, 2]) > 1.0 and np.ptp(reference[:, 3]) > 0.3
    assert err[2] < 1e-5, f"max depth error {err[2]:.3e} m ({backend})"
    assert np.all(err < 1e-6), f"max state errors {err} ({backend})"


def test_backends_agree(doublet):
    """The numpy and the compiled kernels agree to round-off, state by state at every instant.

    Lane 0 is the experiment the property tests integrate (the ballast doublet from trim, 30 s);
    lanes 1-4 start off trim and get their own offsets on the elevator.  This is what lets those
    tests run on the compiled backend alone in the default tier (``_support.NUMPY_TWIN``).
    """
    numpy_plant = make_plant("remus100", dt=0.01, backend="numpy")
    numba_plant = make_plant("remus100", dt=0.01, backend="numba")
    assert numba_plant.kernel() is not numpy_plant.kernel()
    x0, _ = quiet_trim(numpy_plant)
    x = np.repeat(x0[:, None], 5, axis=1)
    x[:, 1:] += np.random.default_rng(0).normal(0.0, 0.02, (4, 4))
    offsets = np.r_[0.0, 0.05 * np.sin(np.arange(1, 5))]
    dvec, n_sub = BALLAST.pack(numpy_plant.params), numpy_plant.substeps(H)
    states = np.empty((2, len(doublet) + 1, *x.shape))
    states[:, 0] = x
    for k, delta in enumerate(doublet):
        d = np.clip(delta + offsets, -numpy_plant.delta_max, numpy_plant.delta_max)
        for i, plant in enumerate((numpy_plant, numba_plant)):
            states[i, k + 1] = states[i, k]
            plant.kernel()(states[i, k + 1], d, k * H, H, n_sub, plant.p, dvec)
    np.testing.assert_allclose(states[0], states[1], rtol=1e-12, atol=1e-13)
    assert np.ptp(states[0, :, 2, 0]) > 1.0 and np.ptp(states[0, :, 3]) > 0.05  # the states moved


def test_simulate_replay_reproduces_independent_integration(doublet, reference):
    """The closed-loop engine with the replay controller is the same open-loop experiment."""
    from bench.scenario import Scenario
    from bench.simulate import simulate
    from controllers.replay import Replay
    from estimators.truth import Truth
    from guidance.proposed import ProposedGuidance

    plant = make_plant("remus100", dt=0.01)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        tr = simulate(plant, ProposedGuidance(), Replay(), Truth(),
                      Scenario(duration=T_END, final_window=10.0),
                      sensors=plants.Sensors(ideal=True), disturbance=BALLAST, seeds=1, h=H)
    assert tr.status[0] == "ok"
    np.testing.assert_array_equal(tr["delta_s"][0], doublet)
    assert np.max(np.abs(tr["z"][0] - reference[:-1, 2])) < 1e-5
    assert np.max(np.abs(tr["theta"][0] - reference[:-1, 3])) < 1e-6


# --------------------------------------------------------------------------------------
# order of convergence
# --------------------------------------------------------------------------------------
DTS = (0.05, 0.025, 0.0125, 0.00625)


def first_sign_change(x: np.ndarray, tiny: float = 1e-9) -> int | None:
    """Index of the first sign change of ``x``, ignoring round-off values ``|x| < tiny``.

    (At trim q is zero up to ~1e-18 residuals until the doublet starts.)
    """
    last = 0.0
    for i, v in enumerate(x):
        s = math.copysign(1.0, v) if abs(v) >= tiny else 0.0
        if s != 0.0:
            if last != 0.0 and s != last:
                return i
            last = s
    return None


def depth_errors(reference, doublet, n_steps, backend):
    errs = []
    for dt in DTS:
        plant = make_plant("remus100", dt=dt, backend=backend)
        x0, _ = quiet_trim(plant)
        states = run_kernel(plant, x0, doublet[:n_steps], H, BALLAST.pack(plant.params))
        errs.append(np.max(np.abs(states[:, 2] - reference[: n_steps + 1, 2])))
    errs = np.array(errs)
    return errs, np.log2(errs[:-1] / errs[1:])


@pytest.mark.parametrize("backend", [NUMPY_TWIN, "numba"])
def test_rk4_fourth_order_while_the_solution_is_smooth(reference, doublet, backend):
    """Observed order 4 on [0, T] before the first zero crossing of q or w.

    The quadratic damping ``q|q|`` and ``w|w|`` has a jump in its second derivative at
    zero, so the solution's third derivative jumps where q or w changes sign and RK4
    loses an order in the sub-step containing a crossing (see the next test).  The
    window therefore ends before the first crossing; it contains the doublet's first
    switch (2 s) and the ballast kink at 5 s, both on sub-step boundaries for every dt.
    """
    crossings = [i for i in (first_sign_change(reference[:, 0]), first_sign_change(reference[:, 1]))
                 if i is not None]
    n_steps = min(crossings) - 1
    assert n_steps * H > 6.0, "the smooth window must include the ballast onset"
    for kink in (2.0, BALLAST.onset):
        for dt in DTS:
            assert abs(kink / dt - round(kink / dt)) < 1e-9
    errs, orders = depth_errors(reference, doublet, n_steps, backend)
    assert np.all(errs > 1e-13), errs  # the smallest error is well above the reference's accuracy
    assert np.all((orders > 3.5) & (orders < 4.5)), f"errors {errs}, observed orders {orders}"


@pytest.mark.parametrize("backend", [NUMPY_TWIN, "numba"])
def test_rk4_converges_over_the_whole_doublet(reference, doublet, backend):
    """Over the full 30 s (several q, w sign changes) the error still falls at least like dt^2.5."""
    errs, orders = depth_errors(reference, doublet, round(T_END / H), backend)
    assert np.all(np.diff(errs) < 0), errs
    overall = math.log2(errs[0] / errs[-1]) / (len(DTS) - 1)
    assert 2.5 < overall < 4.5, f"errors {errs}, orders {orders}, overall {overall}"
    assert errs[-1] < 1e-7


# --------------------------------------------------------------------------------------
# trim and linearisation
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["remus100", "qu_prototype"])
def test_trim_residuals_and_limits(name):
    plant = make_plant(name)
    x0, d0 = quiet_trim(plant)
    assert x0[1] == 0.0 and x0[2] == 0.0
    assert abs(d0) <= plant.delta_max
    mine = IndependentModel(plant.params).f(0.0, x0, d0)
    theirs = plant.derivatives(x0, d0)
    assert np.all(np.abs(mine[:3]) < 1e-9), mine
    assert np.all(np.abs(theirs[:3]) < 1e-9), theirs
    assert mine[3] == 0.0  # theta_dot = q = 0
    # trim at another depth: same attitude and elevator, depth as asked
    x5, d5 = plant.trim(5.0)
    assert x5[2] == 5.0 and d5 == d0 and np.array_equal(x5[[0, 1, 3]], x0[[0, 1, 3]])


def test_trim_is_not_trivial():
    """Positively buoyant vehicles need a nonzero trim (Prestero 2001: 7 N for REMUS)."""
    plant = make_plant("remus100")
    plant_module._WARNED_TRIM.clear()  # the warning is issued once per parameter set and process
    with pytest.warns(UserWarning, match="half the elevator range"):
        _, d0 = plant.trim()
    assert -plant.delta_max < d0 < -0.5 * plant.delta_max  # about -8.7 deg of 13.6
    _, dq = quiet_trim(make_plant("qu_prototype"))
    assert dq != 0.0


def linearise_independently(model: IndependentModel, x0, d0, eps=1e-7):
    a = np.zeros((4, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = eps
        a[:, j] = (model.f(0.0, x0 + e, d0) - model.f(0.0, x0 - e, d0)) / (2 * eps)
    return a


def unstable(eigs):
    return eigs[eigs.real > 1e-9]


def test_remus_linearisation_has_munk_unstable_pair():
    plant = make_plant("remus100")
    x0, d0 = quiet_trim(plant)
    a, b = plant.linearise(x0, d0)
    # central differences of q|q| at q = 0 give eps instead of 0: allow |Mqq / m22| eps ~ 1e-5
    np.testing.assert_allclose(a, linearise_independently(IndependentModel(plant.params), x0, d0),
                               rtol=1e-6, atol=1e-5)
    # input column: b = M^-1 [Zuuds u^2, Muuds u^2], zero for z and theta
    p = plant.params
    expected_b = np.linalg.solve(IndependentModel(p).mass, [p.Zuuds * p.u**2, p.Muuds * p.u**2])
    np.testing.assert_allclose(b[:2, 0], expected_b, rtol=1e-6)
    assert np.all(b[2:] == 0.0)
    assert b[1, 0] == pytest.approx(p.pitch_input_gain(), rel=1e-6)
    eigs = np.linalg.eigvals(a)
    pair = unstable(eigs)
    assert len(pair) == 2, eigs
    assert abs(pair[0].imag) > 1e-3 and pair[0] == pytest.approx(np.conj(pair[1]))
    # it is the Munk moment: without Muw the heave-pitch linearisation is stable
    no_munk = plants.VerticalPlane(dataclasses.replace(p, Muw=0.0))
    xn, dn = quiet_trim(no_munk)
    an, _ = no_munk.linearise(xn, dn)
    assert len(unstable(np.linalg.eigvals(an))) == 0


# --------------------------------------------------------------------------------------
# sub-steps and constructor checks
# --------------------------------------------------------------------------------------
def test_substeps():
    plant = make_plant("remus100", dt=0.01)
    assert plant.substeps(0.05) == 5
    assert plant.substeps(0.01) == 1
    assert plant.substeps(0.3) == 30
    assert make_plant("remus100", dt=0.00625).substeps(0.05) == 8
    for h in (0.055, 0.015, 0.005, 0.0101):
        with pytest.raises(ValueError, match=r"integer multiple of the plant sub-step dt=0\.01"):
            plant.substeps(h)
    for h in (0.0, -0.05, math.nan, math.inf, "0.05"):
        with pytest.raises(ValueError, match="control period h"):
            plant.substeps(h)


@pytest.mark.parametrize("dt", [0.0, -0.01, math.nan, math.inf, "0.01", None])
def test_bad_dt(dt):
    with pytest.raises(ValueError, match=r"^plant sub-step dt must be a positive number of seconds, got "):
        make_plant("remus100", dt=dt)


@pytest.mark.parametrize("rate", [0.0, -5.0, math.nan])
def test_bad_rate_limit(rate):
    with pytest.raises(ValueError, match=r"^elevator rate limit must be positive \(deg/s\) or None, got "):
        make_plant("remus100", rate_limit_deg=rate)


def test_bad_backend():
    with pytest.raises(ValueError, match=r"backend 'cuda'.*'auto', 'numba', 'numpy'"):
        make_plant("remus100", backend="cuda")


# --------------------------------------------------------------------------------------
# parameter sets
# --------------------------------------------------------------------------------------
def test_from_mapping_roundtrip():
    values = plant_config("remus100")["params"]
    p = PlantParams.from_mapping(values)
    assert p.Muw == 24.0 and p.name == "remus100"
    np.testing.assert_array_equal(p.vector(), [values[f] for f in plants.params.FIELDS])


def test_from_mapping_unknown_key_is_named():
    values = plant_config("remus100")["params"]
    values["Mqdot"] = -4.88
    values["zz_extra"] = 1.0
    with pytest.raises(ValueError, match=r"unknown plant parameters \['Mqdot', 'zz_extra'\]") as info:
        PlantParams.from_mapping(values)
    assert "Mqd" in str(info.value)  # the valid names are listed too


def test_from_mapping_missing_key_is_named():
    values = plant_config("qu_prototype")["params"]
    del values["Muuds"], values["Iyy"]
    with pytest.raises(ValueError, match=r"missing plant parameters \['Iyy', 'Muuds'\]"):
        PlantParams.from_mapping(values)


@pytest.mark.parametrize("field, value, match", [
    ("Iyy", -1.0, "'Iyy' must be positive"),
    ("u", 0.0, "'u' must be positive"),
    ("Zww", math.nan, "'Zww' must be a finite number"),
    ("Zwd", 40.0, "added mass"),
])
def test_bad_parameter_values(field, value, match):
    values = plant_config("remus100")["params"]
    values[field] = value
    with pytest.raises(ValueError, match=match):
        PlantParams.from_mapping(values)


# -- the compiled kernel's sine and cosine ------------------------------------------------

def _pi_over_2(bits: int = 300) -> Fraction:
    """pi/2 to ``bits`` bits from Machin's formula, pi/4 = 4 atan(1/5) - atan(1/239)."""
    def atan_inv(x: int) -> int:  # atan(1/x) * 2**(bits + 20), as an integer
        total, term, n, sign = 0, (1 << (bits + 20)) // x, 1, 1
        while term:
            total += sign * (term // n)
            term //= x * x
            n, sign = n + 2, -sign
        return total

    return Fraction(2 * (4 * atan_inv(5) - atan_inv(239)), 1 << (bits + 20))


def test_sincos_reduction_constants_split_pi_over_2():
    """PIO2_1 + PIO2_2 + PIO2_3 is pi/2 to ~2**-120; the first two have 33 significant bits,
    so that j * PIO2_1 and j * PIO2_2 are exact for |j| < 2**20."""
    kernels = pytest.importorskip("plants.kernels")
    half_pi = _pi_over_2()
    parts = [Fraction(v) for v in (kernels.PIO2_1, kernels.PIO2_2, kernels.PIO2_3)]
    assert abs(sum(parts) - half_pi) < Fraction(1, 2**120)
    for v in (kernels.PIO2_1, kernels.PIO2_2):
        mantissa = Fraction(v) / Fraction(2) ** math.floor(math.log2(v))  # in [1, 2)
        assert (mantissa * 2**32).denominator == 1
    assert kernels.TWO_OVER_PI == float(1 / half_pi)


@pytest.mark.parametrize("span", [math.pi / 4, 4.0, 100.0, 1e5, 1.6e6])
def test_sincos_within_two_ulp_of_numpy(span):
    kernels = pytest.importorskip("plants.kernels")
    x = np.random.default_rng(7).uniform(-span, span, 200_000)
    x[:4] = [0.0, math.pi / 4, math.pi / 2, -math.pi]
    s, c = kernels.sincos(x)
    for mine, ref in ((s, np.sin(x)), (c, np.cos(x))):
        ulp = np.spacing(np.maximum(np.abs(ref), np.finfo(float).tiny))
        assert np.max(np.abs(mine - ref) / ulp) <= 2.0
        assert np.max(np.abs(mine - ref)) <= 2.3e-16


def test_sincos_non_finite_or_beyond_exact_reduction_gives_nan():
    kernels = pytest.importorskip("plants.kernels")
    big = kernels.SINCOS_MAX
    s, c = kernels.sincos(np.array([np.nan, np.inf, -np.inf, np.nextafter(big, np.inf), -2 * big, 1e300]))
    assert np.all(np.isnan(s)) and np.all(np.isnan(c))
    s, c = kernels.sincos(np.array([big, -big]))
    np.testing.assert_allclose(s, np.sin([big, -big]), rtol=0, atol=1e-9)
    np.testing.assert_allclose(c, np.cos([big, -big]), rtol=0, atol=1e-9)
