"""The model's parameter bounds through the bindings (docs/model.md section 1): gamma and kappa in
[0, 100] (benthic_model::params::GAMMA_MAX and KAPPA_MAX, the same bounds as the CLI's). Past them
the closed forms overflowed and StepMap, stance_motion and Walker returned NaN in silence; now the
value is refused by name on one line, and every value inside gives finite numbers."""

import math

import numpy as np
import pytest

import benthic

BOUND = r"expected a finite number >= 0 and at most 100"


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda: benthic.StepMap(2.25, 0.1, kappa=1e7), r"invalid kappa = 1e7: " + BOUND),
        (lambda: benthic.StepMap(2.25, 1e7), r"invalid gamma = 1e7: " + BOUND),
        (lambda: benthic.StepMap(2.25, 1e7, kappa=1e7), r"invalid gamma = 1e7: " + BOUND),
        (lambda: benthic.StepMap(2.25, 100.000001), r"invalid gamma = 100.000001: " + BOUND),
        (lambda: benthic.StepMap(2.25, 0.1, kappa=100.000001), r"invalid kappa = 100.000001: " + BOUND),
        (lambda: benthic.StepMap(2.25, 0.1).replace(kappa=1e7), r"invalid kappa = 1e7: " + BOUND),
        (lambda: benthic.StepMap(2.25, 0.1).replace(gamma=1e7), r"invalid gamma = 1e7: " + BOUND),
        (lambda: benthic.stance_motion(0.2, 0.3, 1e7, 0.5), r"invalid kappa = 1e7: " + BOUND),
        (lambda: benthic.stance_motion(0.2, 1e7, 0.8, 0.5), r"invalid gamma = 1e7: " + BOUND),
        (lambda: benthic.stance_motion(0.2, 1e7, 0.8, np.linspace(0, 1, 5)), r"invalid gamma = 1e7: " + BOUND),
        (lambda: benthic.terminal_speed(0.3, 1e7), r"invalid kappa = 1e7: " + BOUND),
        (lambda: benthic.DragBody().cd_for_kappa(1e7), r"invalid kappa = 1e7: " + BOUND),
    ],
)
def test_past_the_bounds_is_refused_by_name(call, message):
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert "\n" not in str(e.value)


# The engine's body (benthic_model::engine::Body::new) bounds kappa as the map does.
@pytest.mark.parametrize(
    "call",
    [
        lambda: benthic.Walker(kappa=1e7),
        lambda: benthic.Walker.alternating(2.25, 0.3, 5, kappa=1e7),
    ],
)
def test_walker_refuses_kappa_past_the_bound(call):
    with pytest.raises(ValueError, match=r"invalid kappa = 1e7: " + BOUND):
        call()


def test_walker_never_returns_nan_past_the_bound():
    # Whatever name the refusal carries, a NaN stance is never returned.
    with pytest.raises(ValueError, match=r"^invalid (kappa|gamma) = "):
        benthic.Walker.alternating(2.25, 0.3, 5, kappa=1e7)


CORNERS = [(g, k) for g in (0.0, 1e-12, 0.3, 100.0) for k in (0.0, 1e-12, 0.21, 100.0)]


@pytest.mark.parametrize("gamma,kappa", CORNERS)
@pytest.mark.parametrize("sweep", ["consistent", "velocity-only"])
@pytest.mark.parametrize("impact", ["magnitude", "signed"])
def test_step_map_is_finite_everywhere_in_range(gamma, kappa, sweep, impact):
    m = benthic.StepMap(2.25, gamma, kappa=kappa, sweep=sweep, impact=impact)
    v = np.concatenate([np.linspace(0.0, 1e4, 201), [1e-9, 0.5, 1.0, 3.0]])
    assert np.isfinite(m.next(v)).all()
    assert np.isfinite(m.multiplier(v)).all()
    assert np.isfinite(m.impact_angle(v)).all()


@pytest.mark.parametrize("gamma,kappa", CORNERS)
def test_stance_motion_is_finite_everywhere_in_range(gamma, kappa):
    for w0 in (0.0, 1.0, 1e4):
        s, a = benthic.stance_motion(w0, gamma, kappa, np.linspace(0.0, 1.0, 11))
        assert np.isfinite(s).all() and np.isfinite(a).all()


def test_the_corner_is_the_stance_it_should_be():
    # gamma = kappa = 100 from rest: the terminal speed sqrt(gamma/kappa) = 1 is reached within a
    # tenth of the stance, and the swept angle is ln(cosh 100) / 100 = 1 - ln 2 / 100.
    s, a = benthic.stance_motion(0.0, 100.0, 100.0, 1.0)
    assert s == pytest.approx(1.0, abs=1e-15)
    assert a == pytest.approx(1.0 - math.log(2.0) / 100.0, abs=1e-13)
    assert benthic.terminal_speed(100.0, 100.0) == 1.0


@pytest.mark.parametrize("gamma,kappa", CORNERS)
def test_walker_is_finite_everywhere_in_range(gamma, kappa):
    # m = L = omega = 1, so the torque is gamma.
    w = benthic.Walker.alternating(2.25, gamma, 30, v0=1.0, inertia=0.5, kappa=kappa)
    st = w.stances()
    assert len(w) == 30
    for k in ("w_start", "w_end", "swept_angle", "impact_loss", "torque_work", "x_end", "y_end"):
        assert np.isfinite(st[k]).all(), k
    # The engine is the signed map, step by step.
    m = benthic.StepMap(2.25, gamma, kappa=kappa, impact="signed")
    for a, b in zip(st["w_start"][:-1], st["w_start"][1:]):
        assert b == pytest.approx(m.next(a), rel=1e-9, abs=1e-9)
