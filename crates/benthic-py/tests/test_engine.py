"""The stance engine's trajectories and drag through the bindings."""

import math

import numpy as np
import pytest

import benthic


def test_alternating_walker_follows_the_signed_step_map():
    # docs/model.md section 2: under alternating legs and constant controls the engine's post-impact
    # speeds are the step map's (signed impact rule), step by step.
    for alpha0, gamma, v0 in [(2.25, 0.3, 0.0), (2.15, 0.05, 2.4), (1.9, 0.8, 1.3)]:
        w = benthic.Walker.alternating(alpha0, gamma, 25, v0=v0, inertia=0.5)
        st = w.stances()
        m = benthic.StepMap(alpha0, gamma, impact="signed")
        assert st["w_start"][0] == pytest.approx(v0, abs=1e-12)
        for a, b in zip(st["w_start"][:-1], st["w_start"][1:]):
            assert b == pytest.approx(m.next(a), abs=1e-12)
        # Without drag the stance adds gamma to the speed.
        assert np.allclose(st["w_end"], st["w_start"] + gamma, atol=1e-12)
        assert np.array_equal(st["leg"], np.array([1.0, -1.0] * 13)[:25])


def test_sample_shapes_and_consistency():
    w = benthic.Walker.alternating(2.25, 0.3, 10)
    s = w.sample(5)
    assert len(w) == 10
    for k, v in s.items():
        assert v.shape == (51,), k
    assert np.all(np.diff(s["time"]) > 0)
    st = w.stances()
    # The samples at the start of each stance sit where the stance started, at distance L from
    # its foot (the body circles the foot).
    assert np.allclose(s["x"][:-1:5], st["x_start"]) and np.allclose(s["y"][:-1:5], st["y_start"])
    r = np.hypot(s["x"][:-1] - s["foot_x"][:-1], s["y"][:-1] - s["foot_y"][:-1])
    assert np.allclose(r, 1.0, atol=1e-12)
    assert s["x"][-1] == w.state["position"][0]
    assert np.array_equal(w.footfalls(), np.stack([st["foot_x"], st["foot_y"]], axis=1))


def test_step_and_run_agree():
    cmds = np.array([[0.3, 1.0, 2.25, 1], [0.3, 1.0, 2.25, -1], [0.5, 2.0, 2.0, 1]], dtype=float)
    a = benthic.Walker(inertia=0.7)
    a.run(cmds)
    b = benthic.Walker(inertia=0.7)
    for t, f, al, leg in cmds:
        b.step(t, f, al, "right" if leg > 0 else "left")
    assert a.state == b.state
    with pytest.raises(ValueError, match="leg = 0.5"):
        benthic.Walker().run(np.array([[0.3, 1.0, 2.25, 0.5]]))
    with pytest.raises(ValueError, match=r"shape \[2, 3\]|shape \(2, 3\)"):
        benthic.Walker().run(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="alpha0"):
        benthic.Walker().step(0.3, 1.0, 4.0, 1)
    with pytest.raises(ValueError, match="mass"):
        benthic.Walker(mass=-1.0)


def test_step_from_rest_by_hand():
    # From rest, alpha0 = pi/2, T = 0.5, omega = 1, right leg: the body circles the foot at (1, 0)
    # clockwise, sweeping s = gamma/2 = 0.25 rad.
    w = benthic.Walker()
    st = w.step(0.5, 1.0, math.pi / 2, 1)
    s = 0.25
    assert st["foot"][0] == pytest.approx(1.0) and st["swept_angle"] == pytest.approx(s)
    x, y = w.state["position"]
    assert (x, y) == pytest.approx((1 - math.cos(s), math.sin(s)), abs=1e-12)


def test_drag_body():
    b = benthic.DragBody()
    assert b.kappa == pytest.approx(1025 * 0.5 * 4e-4 * 0.0115 / (2 * 0.012), rel=1e-15)
    assert b.cd_for_kappa(b.kappa) == pytest.approx(0.5, rel=1e-15)
    assert np.allclose(b.force(np.array([0.0, 0.1])), [0.0, 0.5 * 1025 * 0.5 * 4e-4 * 0.01])
    assert b.with_cd(1.0).kappa == pytest.approx(2 * b.kappa)
    with pytest.raises(ValueError, match="rho"):
        benthic.DragBody(rho=0.0)


def test_stance_motion_closed_forms():
    tau = np.linspace(0.0, 1.0, 11)
    g, k, w0 = 0.3, 0.8, 0.2
    vt = math.sqrt(g / k)
    speed, angle = benthic.stance_motion(w0, g, k, tau)
    want = vt * np.tanh(math.sqrt(g * k) * tau + math.atanh(w0 / vt))
    assert np.allclose(speed, want, atol=1e-13)
    # Swept angle: log-cosh form.
    c0 = math.atanh(w0 / vt)
    want_s = (np.log(np.cosh(math.sqrt(g * k) * tau + c0)) - math.log(math.cosh(c0))) / k
    assert np.allclose(angle, want_s, atol=1e-13)
    # No torque: w0 / (1 + kappa w0 tau).
    s0, _ = benthic.stance_motion(1.5, 0.0, 0.4, 0.5)
    assert s0 == pytest.approx(1.5 / (1 + 0.4 * 1.5 * 0.5), rel=1e-14)
    # kappa -> 0 is the ideal map: w0 + gamma tau.
    s1, a1 = benthic.stance_motion(0.7, 0.2, 0.0, 1.0)
    assert (s1, a1) == pytest.approx((0.9, 0.8), abs=1e-15)
    assert benthic.terminal_speed(g, k) == pytest.approx(vt)
    assert math.isinf(benthic.terminal_speed(g, 0.0))


def test_critical_drag_matches_the_paper():
    # The paper: bistability vanishes at Cd ~ 1.08 for a skate-sized body; with our skate estimate
    # (benthic_model::drag) the cusp converts to Cd = 1.088.
    c = benthic.critical_drag(2.25)
    assert c["kappa"] == pytest.approx(0.21374395, abs=1e-6)
    assert c["cd"] == pytest.approx(1.08, abs=0.02)
    assert c["cd"] == pytest.approx(benthic.DragBody().cd_for_kappa(c["kappa"]))
    # Above the critical drag there is one walking fixed point at the cusp torque, not three.
    below = [f for f in benthic.fixed_points(2.25, c["gamma"], kappa=0.9 * c["kappa"]) if f["family"] == 1]
    above = [f for f in benthic.fixed_points(2.25, c["gamma"], kappa=1.1 * c["kappa"]) if f["family"] == 1]
    assert len(above) == 1 and len(below) in (1, 3)


def test_walker_render():
    w = benthic.Walker.alternating(2.25, 0.3, 8)
    img = w.render(320, 240)
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    with pytest.raises(ValueError, match="render size"):
        w.render(8, 8)


def test_run_accepts_array_likes():
    a = benthic.Walker()
    a.run([[0.3, 1, 2.25, 1], [0.3, 1, 2.25, -1]])  # a list of lists, ints included
    b = benthic.Walker()
    b.run(np.array([[0.3, 1.0, 2.25, 1.0], [0.3, 1.0, 2.25, -1.0]]).T.copy().T)  # not C-contiguous
    assert a.state == b.state and len(a) == 2
