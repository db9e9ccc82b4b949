"""Hostile input to the lower-level API (StepMap, Walker, DragBody, Env, VecEnv, the kinematics
arrays): a clean ValueError of one line, never a crash of the interpreter, a hang, an unbounded
allocation or a NaN returned in silence. Calls that once crashed or hung run in a subprocess with
a memory limit and a timeout, so that a regression fails the test instead of killing pytest."""

import ast
import inspect
import itertools
import pathlib
import re
import resource
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import benthic

PARTS = ["pelvis", "mouth", "left_foot", "right_foot"]


def isolated(expr, timeout=60):
    """Evaluates `expr` in a fresh interpreter limited to 2 GB of address space; returns
    ("ok", repr) or (exception type name, message), or ("crash", stderr) / ("hang", "")."""
    code = textwrap.dedent(
        """
        import sys, numpy as np, benthic
        try:
            r = eval(sys.argv[1])
            print("ok"); print(repr(r)[:200])
        except BaseException as e:
            print(type(e).__name__); print(str(e))
        """
    )

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    try:
        p = subprocess.run(
            [sys.executable, "-c", code, expr],
            capture_output=True,
            text=True,
            timeout=timeout,
            preexec_fn=limit,
        )
    except subprocess.TimeoutExpired:
        return "hang", ""
    if p.returncode != 0:
        return "crash", p.stderr[-500:]
    kind, _, message = p.stdout.partition("\n")
    return kind, message.rstrip("\n")


@pytest.mark.parametrize(
    "expr,message",
    [
        # A list of about v_max / pi gaits: aborted the interpreter allocating gigabytes.
        ("benthic.zero_cost_gaits(2.25, 1e18)", r"invalid v_max = 1e18: expected a finite number in \[0, 10000\]"),
        # A fixed point about every pi of speed up to 1e12: never returned.
        ("benthic.StepMap(2.25, 0.1).fixed_points(v_max=1e12, samples=10**7)", r"invalid v_max = 1e12: expected at most 10000"),
        ("benthic.bifurcation_diagram(v_max=1e300)", r"invalid v_max = 1e300: expected a speed above v_min, at most 10000"),
        # The same period rule as the CLI's `bifurcation` (the library's DiagramSettings::validate).
        ("benthic.bifurcation_diagram(max_period=3)", r"invalid max_period = 3: expected 1, 2, 4, \.\.\. up to 64"),
        ("benthic.bifurcation_diagram(h_init=float('nan'))", r"invalid h_init = NaN: expected a finite step > 0"),
        # 10^7 stances (4.4 GB): aborted the interpreter; the limit is benthic simulate's.
        ("benthic.Walker.alternating(2.25, 0.3, 10**7)", r"invalid steps = 10000000: expected 0 to 100000"),
        # 10^5 stances x 10^5 samples each: aborted the interpreter allocating 1 TB.
        ("benthic.Walker.alternating(2.25, 0.3, 10**5).sample(per_stance=100000)", r"invalid per_stance = 100000 for 100000 stances: 10000000001 samples, at most 2000000"),
        # Each count in range, their product days of map evaluations: refused before any work.
        ("benthic.orbit_diagram(columns=19000, transient=10**7)", r"invalid columns x \(transient \+ samples\) = 19000 x 10001000 = 1.9e11 map evaluations: at most 2e10"),
        ("benthic.basins(grid=[4000, 4000], max_steps=10**7)", r"invalid grid x max_steps = 4000 x 4000 x 10000000 = 1.6e14 map evaluations: at most 2e10"),
        # 1000 frames of 4096 x 4096 (50 GB).
        ("benthic.VecEnv(1000).render(4096, 4096)", r"invalid render of 1000 environments at 4096 x 4096: 50331 MB of frames, at most 1000 MB"),
        # 11 gammas x 2 starts x 2^63 trials overflowed before the range check: a panic.
        ("benthic.robot(trials=2**63)", r"invalid protocol.trials = 9.223372036854776e18: expected an integer in \[1, 10000\]"),
        # Each count in range, their product days of work and hundreds of GB.
        ("benthic.robot(gammas=[0.1], trials=200, protocol={'steps': 10000})", r"invalid gammas x starts x trials x steps = 1 x 2 x 200 x 10000 = 4.0e6 leg transitions: at most 1e6"),
        # The summary (JSON) of 10^6 steps took 3.1 GB.
        ("benthic.iterate(gamma=0.1, steps=10**6)", r"invalid steps = 1000000: expected an integer in \[1, 100000\]"),
        # Two frames of the pelvis near the largest float overflowed the LOESS's FFT: a panic.
        ("benthic.kinematics.reduce(np.array([[[1.7e308 if k in (50, 51) else k, 0.0], [k + 1, 0.0], [k, 1.0], [k, -1.0]] for k in range(100)]), np.arange(100) * 0.04, parts=['pelvis', 'mouth', 'left_foot', 'right_foot'], units='cm')", r"track: row 51, column pelvis x / pelvis y: the point \(1.7e308, 0\) is \(1.7e308, 0\) cm: expected coordinates of at most 1e9 cm"),
        # Settings that hold themselves, or nest without end: the conversion recursed until the
        # stack overflowed (a segmentation fault).
        ("(lambda l: (l.append(l), benthic.iterate(steps=l)))([])", r"invalid steps(\[0\])+: nested deeper than 32 levels"),
        ("(lambda d: (d.__setitem__('x', d), benthic.robot(protocol=d)))({})", r"invalid protocol(\.x)+: nested deeper than 32 levels"),
        ("benthic.iterate(steps=__import__('functools').reduce(lambda x, _: [x], range(2000), 1))", r"nested deeper than 32 levels"),
        ("benthic.iterate(gamma=type('T', (), {'tolist': lambda self: type(self)()})())", r"invalid gamma: nested deeper than 32 levels"),
        # NumPy 2 allows 64 dimensions, rust-numpy 32: past them it panicked (PanicException).
        ("benthic.StepMap(2.25, 0.1).next(np.zeros((1,) * 40))", r"^invalid array array\(.*\): 40 dimensions: expected at most 32$"),
        ("benthic.Env().step(np.zeros((1,) * 33))", r": 33 dimensions: expected at most 32$"),
        ("benthic.rollout(actions=np.zeros((1,) * 40))", r": 40 dimensions: expected at most 32$"),
        ("benthic.kinematics.reduce(np.zeros((1,) * 40), np.arange(1.0), parts=['pelvis', 'mouth', 'left_foot', 'right_foot'])", r"^track: invalid points: 40 dimensions: expected at most 32$"),
    ],
)
def test_no_crash_hang_or_unbounded_allocation(expr, message):
    kind, text = isolated(expr)
    assert kind == "ValueError", (kind, text)
    assert "\n" not in text
    assert re.search(message, text), text


@pytest.mark.parametrize(
    "call,message",
    [
        # NaN in, NaN out hid the mistake.
        (lambda: benthic.StepMap(2.25, 0.1).next(float("nan")), r"invalid v = NaN: expected a finite number"),
        (lambda: benthic.StepMap(2.25, 0.1).next([1.0, float("inf")]), r"invalid v = inf: expected a finite number"),
        (lambda: benthic.StepMap(2.25, 0.1).next(None), r"invalid v = None"),
        (lambda: benthic.StepMap(2.25, 0.1).multiplier(float("nan")), r"invalid v = NaN"),
        (lambda: benthic.StepMap(2.25, 0.1).impact_angle(np.array([np.inf])), r"invalid v = inf"),
        (lambda: benthic.DragBody().cd_for_kappa(float("nan")), r"invalid kappa = NaN"),
        (lambda: benthic.DragBody().cd_for_kappa(-1.0), r"invalid kappa = -1: expected a finite number >= 0"),
        (lambda: benthic.DragBody().force(float("nan")), r"invalid speed = NaN"),
        (lambda: benthic.stance_motion(0.2, 0.3, 0.8, float("nan")), r"invalid tau = NaN: expected fractions of the stance in \[0, 1\]"),
        (lambda: benthic.stance_motion(0.2, 0.3, 0.8, 1e300), r"invalid tau = 1e300: expected fractions"),
        (lambda: benthic.stance_motion(0.2, 0.3, 0.8, [0.0, np.nan]), r"invalid tau = NaN"),
        (lambda: benthic.Env().command([np.nan, 0, 0, 0]), r"action component NaN: expected a finite number in \[-1, 1\]"),
        (lambda: benthic.VecEnv(2).command([0, np.inf, 0, 0]), r"action component inf"),
        (lambda: benthic.Env().action(float("nan"), 1.0, 2.0, 1), r"command torque = NaN, omega = 1, alpha0 = 2: expected within"),
        (lambda: benthic.Env().action(0.5, 1e-300, 2.0, 1), r"command torque = 0.5, omega = 1e-300, alpha0 = 2: expected within"),
        # The engine overflowed to NaN positions and returned them.
        (lambda: benthic.Walker().step(0.3, 1e-300, 2.25, 1), r"invalid gamma = inf: expected a stance that stays finite \(torque 0.3, frequency 1e-300"),
        (lambda: benthic.Walker.alternating(2.25, 0.3, 5, v0=1e300), r"expected a stance that stays finite"),
        (lambda: benthic.Walker.alternating(2.25, 0.3, 5, kappa=1e300), r"invalid kappa = 1e300: expected a finite number >= 0 and at most 100"),
        # A NumPy array's repr spans lines; the message stays on one.
        (lambda: benthic.Env(obs_scale=np.ones((2, 2))), r"invalid obs_scale = array\(\[\[1., 1.\], \[1., 1.\]\]\): expected four"),
        # Wrong types to the kinematics arrays.
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts="pelvis"), r"invalid parts = 'pelvis': expected a list of part names"),
        (lambda: benthic.kinematics.from_movement(3), r"invalid ds = int: expected a movement pose dataset"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts=None), r"invalid parts = None: expected a list of part names"),
        (lambda: benthic.kinematics.reduce("abc", np.arange(30.0), parts=PARTS), r"track: invalid points: expected real numbers, not dtype <U3"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)) + 1j, np.arange(30.0), parts=PARTS), r"track: invalid points: expected real numbers, not dtype complex128"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2), dtype=bool), np.arange(30.0), parts=PARTS), r"^track: invalid points: expected real numbers, not dtype bool$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.ma.masked_array(np.arange(30.0)), parts=PARTS), r"track: invalid time: a masked array"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4)), np.arange(30.0), parts=PARTS), r"^track: points of shape \[30, 4\]: expected \(frames, parts, 2\) \(3 dimensions\)$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 3, 2)), np.arange(30.0), parts=PARTS), r"^invalid parts = \['pelvis', .*\]: more than the 3 part\(s\) the points have$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 5, 2)), np.arange(30.0), parts=PARTS), r"^track: points of shape \[30, 5, 2\] for 4 part name\(s\): expected \(frames, 4, 2\)$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts=PARTS, confidence=np.ones(30)), r"^track: confidence of shape \[30\]: expected \(frames, parts\) \(2 dimensions\)$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts=PARTS, confidence=np.ones((30, 4)) * 1j), r"^track: invalid confidence: expected real numbers, not dtype complex128$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts=3), r"^invalid parts = 3: expected a list of part names$"),
        # An endless iterator of part names was followed until memory ran out.
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), np.arange(30.0), parts=itertools.count()), r"^invalid parts = count\(\d+\): more than the 4 part\(s\) the points have$"),
        (lambda: benthic.kinematics.reduce(np.zeros((30, 4, 2)), parts=PARTS), r"^track: time is given as frame numbers: give fps \(--fps\), the frames per second$"),
        # serde's flatten named no allowed keys.
        (lambda: benthic.iterate(gamma=0.1, bogus=1), r"^iterate: unknown field `bogus`, expected one of `alpha0`, `gamma`, `impact`, `kappa`, `steps`, `sweep`, `v0`$"),
        (lambda: benthic.fixed_points(2.25, 0.1, bogus=2), r"unknown field `bogus`, expected one of .*`samples`"),
        # A list filled a section of settings field by field, in declaration order.
        (lambda: benthic.train("unused", env=[20]), r"a list where a dict of settings is expected \(keys: "),
        (lambda: benthic.robot(protocol=[2]), r"a list where a dict of settings is expected"),
        # A fixed-size setting took the first elements of a longer list and dropped the rest.
        (lambda: benthic.train("unused", agent={"obs_scale": [1, 0, 1, 1, 1e308]}), r"agent.obs_scale: invalid length 5, expected 4 elements"),
        # Speeds far beyond the map's range overflowed to NaN (or inf) and were returned.
        (lambda: benthic.StepMap(2.25, 100, kappa=100).next(1e300), r"invalid v = 1e300: expected a finite number in \[-10000, 10000\]"),
        (lambda: benthic.StepMap(2.25, 0.1).partials(1e300), r"invalid v = 1e300: expected a finite number in \[-10000, 10000\]"),
        (lambda: benthic.StepMap(2.25, 0.1).multiplier(-1e5), r"invalid v = -100000: expected a finite number in \[-10000, 10000\]"),
        (lambda: benthic.stance_motion(1e300, 0.3, 0.8, 0.5), r"invalid w0 = 1e300: expected a finite number in \[-10000, 10000\]"),
        (lambda: benthic.DragBody(rho=1e300, area=1e300), r"invalid rho = 1e300: expected a finite number in \[0.001, 100000\] \(kg/m\^3\)"),
        (lambda: benthic.DragBody(area=5e-324), r"invalid area = 5e-324: expected a finite number in \[1e-12, 100\] \(m\^2\)"),
        (lambda: benthic.DragBody().force(1e300), r"invalid speed = 1e300: expected a finite number in \[-10000, 10000\] \(m/s\)"),
        (lambda: benthic.Walker(heading_rate=1e300), r"invalid heading_rate = 1e300: expected a finite number in \[-1e4, 1e4\]"),
        (lambda: benthic.Walker(velocity=(0.0, -1e5)), r"invalid velocity.y = -100000: expected a finite number in \[-1e4, 1e4\]"),
        # Complex numbers lost their imaginary part, masked arrays their mask, and strings were
        # read as numbers.
        (lambda: benthic.Env().step(np.array([0.5, 0, 0, 1 + 1j])), r"invalid array .*: expected real numbers, not dtype complex128"),
        (lambda: benthic.VecEnv(1).step(np.array([[0.5, 0, 0, 1 + 1j]])), r"expected real numbers, not dtype complex128"),
        (lambda: benthic.StepMap(2.25, 0.1).next(1 + 5j), r"invalid array \(1\+5j\): expected real numbers, not dtype complex128"),
        (lambda: benthic.StepMap(2.25, 0.1).next("1.0"), r"invalid array '1.0': expected real numbers, not dtype <U3"),
        (lambda: benthic.Env().step(np.ma.masked_array([0.9, 0, 0, 1], mask=[1, 0, 0, 0])), r"a masked array, whose mask would be dropped"),
        (lambda: benthic.stance_motion(0.2, 0.3, 0.8, None), r"invalid array None: expected real numbers, not dtype object"),
        # An array of bools (a mask in the wrong place) was read as 0 and 1.
        (lambda: benthic.Env().step(np.array([True, False, False, True])), r"^invalid array array\(\[ True, False, False,\s+True\]\): expected real numbers, not dtype bool$"),
        (lambda: benthic.StepMap(2.25, 0.1).next([True, False]), r"^invalid array \[True, False\]: expected real numbers, not dtype bool$"),
        (lambda: benthic.DragBody().force(np.ones(3, dtype=bool)), r"expected real numbers, not dtype bool$"),
        # The robot's config given as a number showed a Rust debug print.
        (lambda: benthic.robot(config=3), r"^invalid config = 3: expected the path of a rig TOML file$"),
        # A path holding a line break is quoted on one line.
        (lambda: benthic.kinematics("/tmp/no\nsuch.csv"), r"/tmp/no\\nsuch\.csv: cannot read"),
        # A bool read by hand where a number is expected was taken as 1 or 0 (True: the right leg).
        (lambda: benthic.Env().step_command(0.3, 1.0, 2.25, True), r"^invalid leg = True: expected -1, 1, \"left\" or \"right\"$"),
        (lambda: benthic.Walker.alternating(2.25, 0.3, 5, first_leg=np.False_), r"^invalid leg = (np\.)?False_?: expected -1, 1"),
        (lambda: benthic.StepMap(2.25, 0.1).next(True), r"^invalid v = True: expected a number or an array of numbers, not a bool$"),
        (lambda: benthic.DragBody().force(np.True_), r"^invalid speed = (np\.)?True_?: expected a number or an array of numbers, not a bool$"),
        (lambda: benthic.stance_motion(0.2, 0.3, 0.8, True), r"^invalid tau = True: expected a number or an array of numbers, not a bool$"),
        (lambda: benthic.Env(target_speed=np.True_), r"^invalid target_speed = (np\.)?True_?: expected a finite number$"),
        (lambda: benthic.Env(torque=(np.False_, 1.0)), r"^invalid torque lo = (np\.)?False_?: expected a finite number$"),
        (lambda: benthic.Env(obs_scale=np.array([True, False, True, True])), r"^invalid obs_scale = array\(\[ True, False, True, True\]\): expected four finite numbers"),
        (lambda: benthic.VecEnv(2, max_steps=True), r"^invalid max_steps = True: expected an integer 1 to 100000$"),
        # The settings of the capabilities (serde) already refused them.
        (lambda: benthic.iterate(gamma=True), r"^iterate: gamma: invalid type: boolean `true`, expected f64$"),
        (lambda: benthic.robot(trials=np.True_), r"^robot trials: invalid type: boolean `true`, expected usize$"),
        (lambda: benthic.fixed_points(2.25, 0.1, v_max=False), r"^fixed_points: v_max: invalid type: boolean `false`, expected f64$"),
        # 2**63 samples were passed on as -2**63 (and named so in the message).
        (lambda: benthic.fixed_points(2.25, 0.1, samples=2**63), r"^invalid samples = 9223372036854775808: expected an integer in \[16, 10000000\]$"),
        # A leg of 1e308 was written out in 309 digits.
        (lambda: benthic.rollout(actions=np.full((3, 4), 1e308)), r"^invalid leg = 1e308: expected -1 \(left\) or 1 \(right\)$"),
        (lambda: benthic.Walker().run([[0.3, 1.0, 2.25, -1e300]]), r"^invalid leg = -1e300: expected -1 \(left\) or 1 \(right\)$"),
        # Each end finite, the width not: the seeds came out as NaN and the message named gamma = NaN.
        (lambda: benthic.bifurcation_diagram(p_min=-1e308, p_max=1e308), r"^invalid p_max = 1e308: expected a number above p_min = -1e308 by a finite width$"),
        # A tiny inertia under a large torque: every state finite, the rotational energy of the
        # samples infinite.
        (lambda: benthic.Walker.alternating(2.25, 1e6, 5, mass=1e300, inertia=1e-300, leg_length=1e-100), r"^invalid gamma = [0-9.e-]+: expected a stance that stays finite \(torque 1e6, frequency 1, entry speed 0"),
    ],
)
def test_bad_values_raise_one_line(call, message):
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert "\n" not in str(e.value)


def test_walker_state_is_unchanged_by_a_refused_stance():
    w = benthic.Walker()
    w.step(0.3, 1.0, 2.25, 1)
    before = w.state
    with pytest.raises(ValueError):
        w.step(0.3, 1e-300, 2.25, -1)
    assert w.state == before and len(w) == 1


def test_a_walker_run_is_all_or_nothing_and_bounded():
    w = benthic.Walker()
    # The second stance fails in the engine: the first is taken back.
    with pytest.raises(ValueError, match=r"expected a stance that stays finite"):
        w.run([[0.3, 1.0, 2.25, 1], [0.3, 1e-300, 2.25, -1]])
    assert len(w) == 0 and w.state == benthic.Walker().state
    # 5 million rows kept 1.6 GB of stances; a walker keeps at most Walker.alternating's steps.
    with pytest.raises(ValueError, match=r"invalid commands: 100001 rows after 0 stances: expected at most 100000 stances a walker in all"):
        w.run(np.tile([0.3, 1.0, 2.25, 1.0], (100_001, 1)))
    w.run([[0.3, 1.0, 2.25, 1]])
    with pytest.raises(ValueError, match=r"100000 rows after 1 stances"):
        w.run(np.tile([0.3, 1.0, 2.25, 1.0], (100_000, 1)))
    assert len(w) == 1


def test_messages_are_bounded():
    # A key of a million characters was quoted whole.
    with pytest.raises(ValueError) as e:
        benthic.iterate(**{"x" * 10**6: 1})
    assert len(str(e.value)) < 2100 and str(e.value).endswith("more characters)")
    with pytest.raises(ValueError) as e:
        benthic.Env(obs_scale=list(range(10**6)))
    assert len(str(e.value)) < 2100


def test_a_named_pipe_without_a_writer_does_not_hang(tmp_path):
    # The open waited for a writer forever, and Ctrl-C did not end it.
    import os

    fifo = tmp_path / "track.csv"
    os.mkfifo(fifo)
    kind, text = isolated(f"benthic.kinematics({str(fifo)!r})", timeout=30)
    assert kind == "ValueError" and "\n" not in text, (kind, text)


def test_good_values_still_pass():
    m = benthic.StepMap(2.25, 0.1)
    assert m.next(0.5) == 0.4143906579363045
    assert m.next(np.zeros((2, 2))).shape == (2, 2)
    assert len(benthic.zero_cost_gaits(2.25, 1e4)) > 3000
    s, a = benthic.stance_motion(0.2, 0.3, 0.8, np.linspace(0, 1, 11))
    assert np.isfinite(s).all() and np.isfinite(a).all()
    env = benthic.Env()
    assert env.command([0.0, 0.0, 0.0, 1.0])[3] == 1
    np.testing.assert_allclose(env.action(*env.command([0.2, -0.4, 0.6, -1.0])), [0.2, -0.4, 0.6, -1.0])
    w = benthic.Walker.alternating(2.25, 0.3, 100_000)
    assert len(w.sample(per_stance=19)["time"]) == 1_900_001
    assert len(benthic.VecEnv(4).render(64, 48)) == 4


def test_a_device_as_an_input_file_is_refused(tmp_path):
    # /dev/zero never ends: the read stopped only when memory ran out; a device is refused unread.
    with pytest.raises(ValueError, match=r"/dev/zero: a device, not a file"):
        benthic.train(tmp_path / "t", config="/dev/zero")
    with pytest.raises(ValueError, match=r"/dev/zero: cannot read: a device, not a file"):
        benthic.kinematics("/dev/zero")


@pytest.mark.parametrize(
    "call,name",
    [
        (lambda: benthic.VecEnv(-1), "num_envs"),
        (lambda: benthic.Walker.alternating(2.25, 0.3, -5), "steps"),
    ],
)
def test_a_negative_count_names_its_argument(call, name):
    # PyO3 converts positional counts before the library sees them; its error carries a note
    # naming the argument (docs/python.md).
    with pytest.raises(OverflowError) as e:
        call()
    assert f"while processing '{name}'" in getattr(e.value, "__notes__", []), e.value


# A bool where a number is expected passed as 1 or 0 (`benthic.terminal_speed(True, 0.5)` was
# terminal_speed(1.0, 0.5)): PyO3 converts a bool as an int. Now the argument types of the compiled
# module refuse Python and NumPy bools (TypeError; PyO3's note names the argument). One function or
# method of each module of crates/benthic-py/src; test_every_numeric_argument_refuses_a_bool covers
# all of them.
BOOL_MESSAGE = r"expected (a number|an integer), not the bool ((np\.)?(True|False)_?|array\((True|False)\))"


@pytest.mark.parametrize(
    "call,name",
    [
        (lambda b: benthic.StepMap(b, 0.1), "alpha0"),  # analysis
        (lambda b: benthic.StepMap(2.25, 0.1).iterate(0.5, b), "steps"),
        (lambda b: benthic.bifurcation_diagram(p_min=b), "p_min"),
        (lambda b: benthic.terminal_speed(b, 0.5), "gamma"),  # drag
        (lambda b: benthic.DragBody(cd=b), "cd"),
        (lambda b: benthic.Env().step_command(b, 1.0, 2.25, 1), "torque"),  # env
        (lambda b: benthic.Env().reset(seed=b), "seed"),
        (lambda b: benthic.VecEnv(b), "num_envs"),
        (lambda b: benthic.fixed_points(2.25, b), "gamma"),  # tasks
        (lambda b: benthic.fixed_points(2.25, 0.1, samples=b), "samples"),
        (lambda b: benthic.Walker.alternating(2.25, 0.3, b), "steps"),  # walker
        (lambda b: benthic.Walker(position=(0.0, b)), "position"),
        (lambda b: benthic.Walker().step(0.3, b, 2.25, 1), "frequency"),
        (lambda b: benthic.bifurcation().figure().resized(b, 400), "width"),  # figure
        (lambda b: benthic.explore(port=b), "port"),  # explore
        (lambda b: benthic.study("unused", threads=b), "threads"),  # domains
    ],
)
@pytest.mark.parametrize(
    "flag",
    [True, False, np.True_, np.False_, np.array(True)],
    ids=["True", "False", "np.True_", "np.False_", "np.array(True)"],
)
def test_a_bool_is_not_a_number(call, name, flag):
    with pytest.raises(TypeError) as e:
        call(flag)
    assert re.fullmatch(BOOL_MESSAGE, str(e.value)), e.value
    assert f"while processing '{name}'" in getattr(e.value, "__notes__", []), e.value


@pytest.mark.parametrize(
    "one", [1, 1.0, np.float64(1.0), np.int64(1), np.float32(1.0), np.uint8(1), np.array(1.0)], ids=repr
)
def test_numbers_of_every_kind_still_pass(one):
    assert benthic.terminal_speed(one, one) == 1.0
    assert benthic.StepMap(2.25, one).gamma == 1.0
    assert benthic.StepMap(2.25, 0.1).replace(kappa=one).kappa == 1.0
    assert benthic.StepMap(2.25, 0.1).partials(one) == benthic.StepMap(2.25, 0.1).partials(1.0)
    assert benthic.DragBody(cd=one).cd == 1.0
    assert benthic.Walker(mass=one, position=(one, 0)).state["position"] == (1.0, 0.0)
    assert benthic.Walker().step(0.3, one, 2.25, one)["frequency"] == 1.0
    assert benthic.Env().step_command(0.3, one, 2.25, one)[4]["omega"] == 1.0
    assert benthic.fixed_points(2.25, one) == benthic.fixed_points(2.25, 1.0)


@pytest.mark.parametrize("three", [3, np.int64(3), np.uint8(3)], ids=repr)
def test_integers_of_every_kind_still_pass(three):
    assert len(benthic.Walker.alternating(2.25, 0.3, three)) == 3
    assert len(benthic.StepMap(2.25, 0.1).iterate(0.5, three)) == 4
    assert benthic.VecEnv(three).num_envs == 3
    assert benthic.VecEnv(three).reset(seed=three).shape == (3, 4)
    assert benthic.Env().sample(per_stance=three) is not None


def test_a_float_is_still_not_a_count():
    # Unchanged: PyO3 refuses a float where an integer is expected.
    with pytest.raises(TypeError, match=r"'float' object cannot be interpreted as an integer") as e:
        benthic.VecEnv(2.0)
    assert "while processing 'num_envs'" in e.value.__notes__


STUB = pathlib.Path(benthic._benthic.__file__).with_name("_benthic.pyi")
NUMERIC = {"float": 1.0, "int": 1, "Optional[float]": 1.0, "Optional[int]": 1, "Tuple[float, float]": (1.0, 1.0)}
# A valid value of each type the sweep below gives to required arguments.
DUMMY = {**NUMERIC, "Sweep": "consistent", "LegLike": 1, "Any": "unused", "ArrayLike": 0.5, "overloaded": 0.5}
INSTANCES = {
    "StepMap": lambda: benthic.StepMap(2.25, 0.1),
    "Walker": benthic.Walker,
    "DragBody": benthic.DragBody,
    "Env": benthic.Env,
    "VecEnv": lambda: benthic.VecEnv(1),
    "Figure": lambda: benthic.bifurcation().figure(),
}


def stub_functions():
    """Every function and method of the stub that the compiled module has (slots such as
    __getattr__ are no attributes): (class or None, name, runtime object, {argument: (annotation,
    "keyword" or "positional", default source or None)}), overloads merged (an argument whose
    annotation differs between them is "overloaded")."""
    merged = {}
    tree = ast.parse(STUB.read_text())
    defs = [(None, n) for n in tree.body if isinstance(n, ast.FunctionDef)]
    for c in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        defs += [(c.name, n) for n in c.body if isinstance(n, ast.FunctionDef)]
    for owner, fn in defs:
        if "property" in [ast.unparse(d) for d in fn.decorator_list]:
            continue
        a = fn.args
        defaults = [None] * (len(a.args) - len(a.defaults)) + list(a.defaults)
        args = {}
        for x, d, kind in [(x, d, "positional") for x, d in zip(a.args, defaults)] + [
            (x, d, "keyword") for x, d in zip(a.kwonlyargs, a.kw_defaults)
        ]:
            if x.arg != "self":
                ann = ast.unparse(x.annotation) if x.annotation else ""
                args[x.arg] = (ann, kind, None if d is None else ast.unparse(d))
        old = merged.get((owner, fn.name))
        if old:
            args = {k: v if old.get(k) == v else ("overloaded",) + v[1:] for k, v in args.items()}
        merged[(owner, fn.name)] = args
    out = []
    for (owner, name), args in merged.items():
        obj = getattr(benthic._benthic, owner or name)
        if owner and name != "__init__":
            obj = getattr(obj, name, None)
        if obj is not None:
            out.append((owner, name, obj, args))
    return out


def numeric_arguments():
    for owner, name, obj, args in stub_functions():
        params = inspect.signature(obj).parameters
        for arg, (annotation, _, _) in args.items():
            # Keywords of **settings are read by serde (test_bad_values_raise_one_line).
            if annotation in NUMERIC and arg in params:
                yield pytest.param(owner, name, arg, id=f"{owner + '.' if owner else ''}{name}({arg})")


@pytest.mark.parametrize("owner,name,arg", list(numeric_arguments()))
def test_every_numeric_argument_refuses_a_bool(owner, name, arg):
    args = next(a for o, n, _, a in stub_functions() if (o, n) == (owner, name))
    f = getattr(benthic._benthic, owner or name)
    if owner and name != "__init__":
        f = getattr(INSTANCES[owner](), name)
    required = [p.name for p in inspect.signature(f).parameters.values() if p.default is p.empty]
    given = {p: DUMMY[args[p][0]] for p in required if p in args}
    given[arg] = (True, 1.0) if args[arg][0].startswith("Tuple") else True
    with pytest.raises(TypeError) as e:
        f(**given)
    assert re.fullmatch(BOOL_MESSAGE, str(e.value)), e.value
    assert f"while processing '{arg}'" in getattr(e.value, "__notes__", []), e.value


def test_the_sweep_covers_the_arguments():
    # 81 numeric arguments at the time of writing: a stub that no longer parses would pass vacuously.
    assert len(list(numeric_arguments())) >= 80


def test_the_stub_declares_the_runtime_signatures():
    # The sweep above reads the argument types from the stub: its names, order, kinds and defaults
    # must be those of the compiled module (whose **settings the stub spells out as keywords).
    for owner, name, obj, args in stub_functions():
        where = f"{owner}.{name}" if owner else name
        runtime = [
            p
            for p in inspect.signature(obj).parameters.values()
            if p.name != "self" and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
        ]
        assert [a for a in args if a in {r.name for r in runtime}] == [r.name for r in runtime], where
        for r in runtime:
            _, kind, default = args[r.name]
            assert (r.kind == r.KEYWORD_ONLY) == (kind == "keyword"), (where, r.name)
            assert (r.default is r.empty) == (default is None), (where, r.name)
            if default not in (None, "...") and r.default is not Ellipsis:
                assert ast.literal_eval(default) == r.default, (where, r.name)


def test_a_subnormal_drag_has_a_finite_terminal_speed():
    # gamma / kappa overflowed to inf; the terminal speed sqrt(0.1 / 5e-324) is about 1.4e161.
    v = benthic.terminal_speed(0.1, 5e-324)
    assert np.isfinite(v) and v == pytest.approx(np.sqrt(0.1) / np.sqrt(5e-324), rel=1e-15)
    assert benthic.terminal_speed(0.1, 0.0) == np.inf  # no drag: documented infinite


def interrupted(call, after):
    """Runs `call` (Python source) in a fresh interpreter that sends itself SIGINT `after` seconds
    in, and returns its exit code and what it printed: "KeyboardInterrupt: <message>" if the call
    raised it. Python's own handler is installed first: a process started from a background job
    inherits SIGINT ignored, and the signal would be lost."""
    code = textwrap.dedent(
        f"""
        import os, signal, threading, benthic
        signal.signal(signal.SIGINT, signal.default_int_handler)
        threading.Timer({after}, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        try:
            {call}
        except KeyboardInterrupt as e:
            print("KeyboardInterrupt:", e)
        """
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert "PanicException" not in p.stderr and "panicked" not in p.stderr, p.stderr[-500:]
    return p.returncode, p.stdout.strip(), p.stderr[-500:]


def test_ctrl_c_during_a_long_task_is_a_keyboard_interrupt():
    # A Ctrl-C pending when a task returned reached rust-numpy's first read of NumPy's C API,
    # which panicked ("Failed to access NumPy array API capsule"): a PanicException, not a
    # KeyboardInterrupt. The module now reads it on import. The simulation (several seconds in a
    # debug build) has no stop point, so the signal is pending when it returns.
    code, out, err = interrupted("benthic.simulate(steps=50_000)", after=0.5)
    assert (code, out) == (0, "KeyboardInterrupt:"), (code, out, err)


def test_ctrl_c_stops_the_basins_grid_at_its_next_cell():
    # The grid's cells look at the stop request (benthic_interrupt), so a Ctrl-C ends a picture
    # of 4 million cells (minutes in this debug build) at once, with the task's message, instead
    # of when it returns.
    code, out, err = interrupted("benthic.basins(grid=[2000, 2000], max_steps=5000)", after=1.0)
    assert (code, out) == (
        0,
        "KeyboardInterrupt: stopped on request during the basins; nothing of it is kept, run it again",
    ), (code, out, err)


def test_a_malformed_movement_dataset_is_refused_by_name():
    # xarray's KeyError (an individual the dataset lacks, no y coordinate) and TypeError
    # ("iteration over a 0-d array", a dimension selected away) named nothing of ours.
    load_poses = pytest.importorskip("movement.io.load_poses")
    dlc = pathlib.Path(__file__).resolve().parents[3] / "data" / "synthetic" / "skate1_dlc.csv"
    ds = load_poses.from_dlc_file(dlc, fps=27.5)
    with pytest.raises(ValueError, match=r"^invalid individual = 'nobody': expected one of the dataset's individuals \(.+\)$"):
        benthic.kinematics.from_movement(ds, px_per_cm=40, individual="nobody")
    with pytest.raises(ValueError, match=r"^invalid ds: position has dims \('time', 'space', 'individuals'\): expected time, space, keypoints and individuals"):
        benthic.kinematics.from_movement(ds.isel(keypoints=0), px_per_cm=40)
    with pytest.raises(ValueError, match=r"^invalid ds: space = \['x'\]: expected the coordinates x and y$"):
        benthic.kinematics.from_movement(ds.sel(space=["x"]), px_per_cm=40)
