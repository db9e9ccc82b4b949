"""The step map (eq. 2), its multiplier (eq. 5), fixed points (eq. 4) and bifurcation diagram
(Fig. 3) through the bindings, against closed forms, known values and the Rust CLI."""

import math

import numpy as np
import pytest

import benthic

PI = math.pi


def eq2(alpha0, gamma, v):
    d = 2 * alpha0 - v - gamma / 2 - PI
    return abs(math.cos(d)) * (v + gamma)


def test_next_is_eq2_by_hand():
    m = benthic.StepMap(2.25, 0.3)
    for v in [0.0, 0.4, 0.8, 1.7, 3.1]:
        assert m.next(v) == pytest.approx(eq2(2.25, 0.3, v), abs=1e-15)
    # Vectorised: same numbers as the scalar calls, same shape.
    vs = np.linspace(0.0, 3.0, 31).reshape(31, 1)
    out = m.next(vs)
    assert out.shape == (31, 1) and out.dtype == np.float64
    assert all(out[i, 0] == m.next(float(vs[i, 0])) for i in range(31))
    assert isinstance(m.next(0.5), float)
    assert m.next([0.5])[0] == m.next(0.5)


def test_multiplier_closed_form():
    m = benthic.StepMap(2.25, 0.4)
    for v in [0.1, 0.9, 1.7, 2.6]:
        d = 4.5 - v - 0.2 - PI
        closed = abs(math.cos(d)) + (v + 0.4) * math.copysign(1.0, math.cos(d)) * math.sin(d)
        assert m.multiplier(v) == pytest.approx(closed, abs=1e-13)
    p = m.partials(0.9)
    assert p["value"] == m.next(0.9) and p["d_speed"] == m.multiplier(0.9)
    h = 1e-6
    fd = (benthic.StepMap(2.25, 0.4 + h).next(0.9) - benthic.StepMap(2.25, 0.4 - h).next(0.9)) / (2 * h)
    assert p["d_gamma"] == pytest.approx(fd, rel=1e-7)


def test_iterate_and_run():
    m = benthic.StepMap(2.25, 0.1)
    vs = m.iterate(2.4, 30)
    assert vs.shape == (31,) and vs[0] == 2.4
    for a, b in zip(vs[:-1], vs[1:]):
        assert b == m.next(a)
    r = m.run(2.4, 30)
    assert np.array_equal(r["v_start"], vs[:-1]) and np.array_equal(r["v_post"], vs[1:])
    assert np.array_equal(r["index"], np.arange(1, 31))
    # Energy bookkeeping without drag: torque work = kinetic energy gained over the stance.
    assert np.allclose(r["torque_work"], r["ke_pre"] - r["ke_start"], atol=1e-14)
    assert np.allclose(r["impact_loss"], r["ke_pre"] - r["ke_post"], atol=1e-15)


def test_iterate_equals_the_cli(golden):
    g = golden("iterate_g0.1")
    vs = benthic.StepMap(2.25, 0.1).iterate(2.4, 30)
    speeds = g["speeds"]
    assert len(speeds) in (30, 31)
    tail = vs[-len(speeds):]
    # Bit for bit: the same Rust code computes both.
    assert list(tail) == speeds


def test_iterate_live_cli(cli_json):
    g = cli_json("iterate", "--alpha0", "2.0", "--gamma", "0.2", "--v0", "0.3", "--steps", "12")
    speeds = g["speeds"]
    vs = benthic.StepMap(2.0, 0.2).iterate(0.3, 12)
    assert list(vs[-len(speeds):]) == speeds


def fp_keys():
    return ["v", "multiplier", "stability", "family", "multiplicity", "delta", "cost_of_transport", "residual"]


@pytest.mark.parametrize(
    "name,alpha0,gamma,kwargs",
    [
        ("fixed_points_g0.1", 2.25, 0.1, {}),
        ("fixed_points_g0", 2.25, 0.0, {"v_max": 12.0}),
        ("fixed_points_drag", 2.0, 0.05, {"kappa": 0.1}),
    ],
)
def test_fixed_points_equal_the_cli(golden, name, alpha0, gamma, kwargs):
    g = golden(name)
    fps = benthic.fixed_points(alpha0, gamma, **kwargs)
    assert len(fps) == len(g["fixed_points"])
    for a, b in zip(fps, g["fixed_points"]):
        for k in fp_keys():
            if b[k] is None:  # JSON has no infinity: serde writes null (zero displacement)
                assert not math.isfinite(a[k]), (k, a, b)
            else:
                assert a[k] == b[k], (k, a, b)


def test_fixed_points_live_cli(cli_json):
    g = cli_json("fixed-points", "--alpha0", "2.4", "--gamma", "0.15")
    fps = benthic.fixed_points(2.4, 0.15)
    assert [f["v"] for f in fps] == [f["v"] for f in g["fixed_points"]]


def test_known_fixed_points():
    # Zero-cost gait (gamma = 0): v = 2 alpha0 - pi, a double root (fold) with multiplier 1.
    fps = benthic.fixed_points(2.25, 0.0)
    # v = 0 (rest) is a fixed point too; the gait is the first positive one.
    assert fps[0]["v"] == 0.0
    walking = [f for f in fps if f["family"] == 1 and f["v"] > 0]
    assert walking[0]["v"] == pytest.approx(2 * 2.25 - PI, abs=1e-9)
    assert walking[0]["multiplicity"] == 2
    assert walking[0]["multiplier"] == pytest.approx(1.0, abs=1e-9)
    assert benthic.zero_cost_gaits(2.25, 10.0)[0] == (1, 2 * 2.25 - PI)
    # Bistable torque of Fig. 3: slow stable, unstable, fast stable walking gaits.
    w = [f for f in benthic.fixed_points(2.25, 0.1) if f["family"] == 1]
    assert [f["stability"] for f in w] == ["stable", "unstable", "stable"]
    for f in w:
        assert benthic.StepMap(2.25, 0.1).next(f["v"]) == pytest.approx(f["v"], abs=1e-12)
        # eq. 4: v (1 - |cos d|) = gamma |cos d|.
        c = abs(math.cos(f["delta"]))
        assert f["v"] * (1 - c) == pytest.approx(0.1 * c, abs=1e-12)


def test_bifurcation_diagram_fold():
    d = benthic.bifurcation_diagram(2.25, v_max=3.0)
    assert d["parameter"] == "gamma"
    folds = [s for s in d["special_points"] if s["kind"] == "fold"]
    assert len(folds) == 1
    # The fold where the slow and middle branches meet (paper: "for gamma <= 0.2 two branches").
    assert folds[0]["param"] == pytest.approx(0.216029181063, abs=1e-9)
    assert folds[0]["v"] == pytest.approx(0.2990758269, abs=1e-8)
    assert folds[0]["multiplier"] == pytest.approx(1.0, abs=1e-6)
    zc = [s for s in d["special_points"] if s["kind"] == "zero_cost_fold"]
    assert zc and zc[0]["v"] == pytest.approx(2 * 2.25 - PI, abs=1e-9)
    assert zc[0]["param"] == pytest.approx(0.0, abs=1e-12)
    b = d["branches"][folds[0]["branch"]]
    n = len(b["param"])
    assert b["v"].shape == (n,) and b["orbit"].shape == (n, b["period"])
    assert b["stable"].dtype == np.bool_ and b["multiplier"].shape == (n,)
    # Every point of a period-1 branch is a fixed point at its parameter.
    m = benthic.StepMap(2.25, 0.0)
    for i in range(0, n, max(1, n // 20)):
        g, v = b["param"][i], b["v"][i]
        assert m.replace(gamma=g).next(v) == pytest.approx(v, abs=1e-10)
        assert b["stable"][i] == (abs(m.replace(gamma=g).multiplier(v)) < 1)
    assert any(s["kind"] == "period_doubling" for s in d["special_points"])
    assert any(br["period"] == 2 for br in d["branches"])


def test_bad_map_arguments_raise_value_error():
    with pytest.raises(ValueError, match="alpha0"):
        benthic.StepMap(4.0, 0.1)
    with pytest.raises(ValueError, match="gamma"):
        benthic.StepMap(2.25, -0.1)
    with pytest.raises(ValueError, match=r'impact = "abs".*"magnitude" or "signed"'):
        benthic.StepMap(2.25, 0.1, impact="abs")
    with pytest.raises(ValueError, match="sweep"):
        benthic.StepMap(2.25, 0.1, sweep="fast")
    with pytest.raises(ValueError, match="invalid v0 = NaN: expected a finite number"):
        benthic.StepMap(2.25, 0.1).iterate(float("nan"), 3)
    with pytest.raises(ValueError, match=r"invalid v_max = 1: expected a finite number in \[3"):
        benthic.fixed_points(2.25, 0.1, v_min=3.0, v_max=1.0)
    with pytest.raises(ValueError, match='parameter = "beta"'):
        benthic.bifurcation_diagram(parameter="beta")
    with pytest.raises(ValueError, match="max_period = 0"):
        benthic.bifurcation_diagram(max_period=0)
