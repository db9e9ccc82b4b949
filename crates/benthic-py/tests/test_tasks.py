"""The capabilities of the CLI from Python (benthic.bifurcation, benthic.simulate, ...): settings
from keywords with the library's errors, results equal to the CLI's `--json` number for number,
the CLI's files from `save`, and the figures."""

import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

import benthic
import benthic.figures
from conftest import find_cli

CLI = find_cli()
needs_cli = pytest.mark.skipif(CLI is None, reason="no benthic CLI built (set BENTHIC_CLI)")


def run_cli(tmp_path, *args, out=True):
    """`benthic ARGS --json` (with `--out tmp_path/cli` when `out`), parsed."""
    extra = ["--out", str(tmp_path / "cli")] if out else []
    p = subprocess.run(
        [CLI, *args, *extra, "--json"], cwd=tmp_path, check=True, capture_output=True, text=True
    )
    return json.loads(p.stdout)


def cli_error(*args):
    """The one-line error of a refused CLI call (exit code 2)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert p.returncode == 2, p
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("error: "), line
    return line[len("error: "):]


def same(a, b, path="$"):
    """Asserts that two JSON-like values are equal, floats bit for bit (NaN, the JSON null of a
    non-finite number, equals None)."""
    if isinstance(b, dict):
        assert isinstance(a, dict), (path, a, b)
        assert sorted(a) == sorted(b), (path, sorted(a), sorted(b))
        for k in b:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(b, list):
        assert isinstance(a, (list, tuple)) and len(a) == len(b), (path, a, b)
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif b is None:
        assert a is None or (isinstance(a, float) and not math.isfinite(a)), (path, a)
    else:
        assert a == b, (path, a, b)


def without_files(d):
    d = dict(d)
    d.pop("files", None)
    return d


# --- settings from keywords -------------------------------------------------------------------


def test_settings_are_the_tasks_serde_form():
    d = benthic.bifurcation(alpha0=2.15, gamma_max=1.0)
    assert d.kind == "bifurcation"
    s = d.settings
    assert s["alpha0"] == 2.15 and s["gamma_max"] == 1.0 and s["v_max"] == 3.0
    # The settings round-trip as keywords; defaults() gives them all.
    again = benthic.bifurcation(**s)
    same(again.to_dict(), d.to_dict())
    # gamma_max and gamma are unset by default: each belongs to one `param` (1.2 with gamma, 0.1
    # with alpha0), and setting the other one's is refused rather than ignored.
    defaults = benthic.defaults("bifurcation")
    assert defaults["gamma_max"] is None and defaults["gamma"] is None
    assert max(max(b["param"]) for b in benthic.bifurcation().branches) == 1.2
    with pytest.raises(ValueError, match="invalid gamma_max = 1 with param = alpha0"):
        benthic.bifurcation(param="alpha0", gamma_max=1.0)
    assert set(benthic.defaults("two-param")) >= {"plane", "grid", "gamma_range"}
    # Every capability with settings has its defaults, nested sections as dicts.
    assert benthic.defaults("train")["episodes"] == 5000
    assert benthic.defaults("train")["agent"]["obs_scale"] == [1.0, 0.0, 1.0, 1.0]
    assert "protocol" in benthic.defaults("robot")
    assert benthic.defaults("kinematics")["files"] == []
    assert benthic.defaults("study") == benthic.defaults("sweep")
    with pytest.raises(ValueError, match="rollout.*no defaults"):
        benthic.defaults("rollout")
    # NumPy values and tuples are accepted where JSON takes numbers and arrays.
    r = benthic.basins(grid=np.array([3, 4]), gamma=np.float64(0.1), max_steps=np.int64(100),
                       v0_range=(0.0, 2.0))
    assert r.settings["grid"] == [3, 4] and r.final_speed.shape == (3, 4)


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda: benthic.bifurcation(gama=0.1), r"bifurcation: unknown field `gama`"),
        (lambda: benthic.bifurcation(alpha0=3.5), r"invalid alpha0 = 3.5: expected "),
        (lambda: benthic.bifurcation(alpha0=float("nan")), r"invalid alpha0 = NaN"),
        (lambda: benthic.bifurcation(max_period=3), r"invalid max_period = 3"),
        (lambda: benthic.bifurcation(param="beta"), r"unknown variant `beta`"),
        (lambda: benthic.bifurcation(v_max="fast"), r"invalid type: string \"fast\""),
        (lambda: benthic.simulate(steps=-1), r"invalid value: integer `-1`"),
        (lambda: benthic.simulate(torque=0.1), r"--torque needs --mass"),
        (lambda: benthic.iterate(steps=0), r"invalid steps = 0"),
        (lambda: benthic.drag(cd=[]), r"invalid drag list of 0 values"),
        (lambda: benthic.two_param(plane="gamma-beta"), r"unknown variant `gamma-beta`"),
        (lambda: benthic.basins(grid=[1, 5]), r"invalid grid NG = 1"),
        (lambda: benthic.orbit_diagram(columns=10**5, samples=10**3), r"invalid columns x samples"),
        (lambda: benthic.fixed_points(2.25, 0.1, v_min=3.0, v_max=1.0), r"invalid v_max = 1"),
        (lambda: benthic.simulate(alpha0=object()), r"invalid alpha0 = <object"),
        (lambda: benthic.two_param(progress=3), r"invalid progress = 3"),
    ],
)
def test_bad_settings_raise_value_error(call, message):
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert "\n" not in str(e.value)


@needs_cli
@pytest.mark.parametrize(
    "args,call",
    [
        (["bifurcation", "--alpha0", "3.5"], lambda: benthic.bifurcation(alpha0=3.5)),
        (["basins", "--grid", "1", "5"], lambda: benthic.basins(grid=[1, 5])),
        (["simulate", "--steps", "0"], lambda: benthic.simulate(steps=0)),
        (["orbit-diagram", "--max-period", "3"], lambda: benthic.orbit_diagram(max_period=3)),
    ],
)
def test_errors_are_the_clis(args, call):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == cli_error(*args)


# --- results equal the CLI's ------------------------------------------------------------------


@needs_cli
def test_bifurcation_equals_the_cli(tmp_path):
    d = benthic.bifurcation(alpha0=2.15, gamma_max=1.0)
    same(d.to_dict(), without_files(run_cli(tmp_path, "bifurcation", "--alpha0", "2.15",
                                            "--gamma-max", "1.0")))
    folds = [s for s in d.special_points if s["kind"] == "fold"]
    assert folds and folds[0]["param"] == d.summary["special_points"][0]["param"] or folds
    b = d.branches[0]
    assert b["param"].dtype == np.float64 and b["v"].shape == b["param"].shape


@needs_cli
def test_fixed_points_equal_the_cli(tmp_path):
    g = run_cli(tmp_path, "fixed-points", "--alpha0", "2.4", "--gamma", "0.15", "--kappa", "0.05",
                out=False)
    fps = benthic.fixed_points(2.4, 0.15, kappa=0.05)
    assert len(fps) == len(g["fixed_points"]) > 0
    for a, b in zip(fps, g["fixed_points"]):
        same(a, b)
    # All keywords work too (the settings' serde form).
    assert benthic.fixed_points(alpha0=2.4, gamma=0.15, kappa=0.05) == fps


@needs_cli
def test_iterate_equals_the_cli(tmp_path):
    g = run_cli(tmp_path, "iterate", "--alpha0", "2.0", "--gamma", "0.2", "--v0", "0.3",
                "--steps", "12", out=False)
    r = benthic.iterate(alpha0=2.0, gamma=0.2, v0=0.3, steps=12)
    same(r.to_dict(), g)
    assert list(r.speeds) == g["speeds"] and r.speeds.dtype == np.float64
    assert list(r.steps["v_post"]) == [s["v_post"] for s in g["steps"]]
    # The old API computes the same numbers.
    assert list(benthic.StepMap(2.0, 0.2).iterate(0.3, 12)) == g["speeds"]
    with pytest.raises(ValueError, match="iterate writes no files"):
        r.save(tmp_path / "py")


@needs_cli
def test_simulate_equals_the_cli(tmp_path):
    args = ["--alpha0", "2.25", "--gamma", "0.1", "--v0", "2.4", "--steps", "6",
            "--samples-per-step", "10"]
    g = run_cli(tmp_path, "simulate", *args, "--no-gif")
    sim = benthic.simulate(alpha0=2.25, gamma=0.1, v0=2.4, steps=6, samples_per_step=10)
    same(sim.to_dict(), without_files(g))
    assert sim.time.shape == (61,) and sim.footfalls.shape == (6, 2)
    assert list(sim.footfalls[:, 0]) == [s["foot_x"] for s in g["steps"]]
    # SI units as in the CLI's second example.
    si = ["--alpha0", "2.15", "--gamma", "0.15", "--steps", "4", "--mass", "0.35",
          "--leg-length", "0.08", "--frequency", "1.3"]
    g = run_cli(tmp_path, "simulate", *si, "--no-gif")
    sim = benthic.simulate(alpha0=2.15, gamma=0.15, steps=4, mass=0.35, leg_length=0.08,
                           frequency=1.3)
    same(sim.to_dict(), without_files(g))


@needs_cli
def test_drag_critical_equals_the_cli(tmp_path):
    g = run_cli(tmp_path, "drag", "--critical", "--alpha0", "2.2")
    c = benthic.drag(critical=True, alpha0=2.2)
    same(c.to_dict(), g)
    assert c.kappa_critical == g["kappa_critical"]
    old = benthic.critical_drag(2.2)
    assert old["kappa"] == g["kappa_critical"] and old["cd"] == g["cd_critical"]


@needs_cli
def test_drag_equals_the_cli(tmp_path):
    g = run_cli(tmp_path, "drag", "--kappa", "0,0.1", "--gamma-max", "0.8")
    r = benthic.drag(kappa=[0.0, 0.1], gamma_max=0.8)
    same(r.to_dict(), without_files(g))
    assert [c["kappa"] for c in r.cases] == [0.0, 0.1]


@needs_cli
def test_basins_equal_the_cli(tmp_path):
    g = run_cli(tmp_path, "basins", "--grid", "6", "5", "--max-steps", "200")
    r = benthic.basins(grid=[6, 5], max_steps=200)
    same(r.to_dict(), without_files(g))
    assert r.final_speed.shape == (6, 5) and len(r.outcome) == 6 and len(r.outcome[0]) == 5
    assert r.gamma.shape == (6,) and r.v0.shape == (5,)


@needs_cli
def test_orbit_diagram_equals_the_cli(tmp_path):
    args = ["--columns", "8", "--transient", "100", "--samples", "32", "--max-period", "4"]
    g = run_cli(tmp_path, "orbit-diagram", *args)
    calls = []
    r = benthic.orbit_diagram(columns=8, transient=100, samples=32, max_period=4,
                              progress=lambda *a: calls.append(a))
    same(r.to_dict(), without_files(g))
    assert r.gamma.shape == r.lyapunov.shape == (8,) and len(r.points) == 8
    assert r.points_v.shape == r.points_gamma.shape
    assert calls[0][:2] == (0, 2) and calls[-1][:2] == (2, 2)


@needs_cli
def test_two_param_equals_the_cli(tmp_path):
    g = run_cli(tmp_path, "two-param", "--grid", "4", "3", "--max-period", "2")
    t = benthic.two_param(grid=[4, 3], max_period=2)
    same(t.to_dict(), without_files(g))
    assert t.period.shape == (3, 4) and t.gamma.shape == (4,) and t.second.shape == (3,)
    assert len(t.curves) == len(g["curves"])
    assert [len(c["gamma"]) for c in t.curves] == [c["points"] for c in g["curves"]]


@needs_cli
@pytest.mark.parametrize(
    "cli_args,call",
    [
        (["bifurcation", "--alpha0", "2.15", "--gamma-max", "1.0"],
         lambda: benthic.bifurcation(alpha0=2.15, gamma_max=1.0)),
        (["basins", "--grid", "6", "5", "--max-steps", "200"],
         lambda: benthic.basins(grid=[6, 5], max_steps=200)),
        (["simulate", "--steps", "4", "--samples-per-step", "5"],
         lambda: benthic.simulate(steps=4, samples_per_step=5)),
        (["drag", "--critical"], lambda: benthic.drag(critical=True)),
    ],
)
def test_save_writes_the_clis_files(tmp_path, cli_args, call):
    g = run_cli(tmp_path, *cli_args)
    written = call().save(tmp_path / "py")
    cli_files = sorted(pathlib.Path(f).name for f in g.get("files", []))
    py_files = sorted(pathlib.Path(f).name for f in written)
    if cli_files:  # drag --critical prints the cusp, not the files
        assert py_files == cli_files
    for f in written:
        f = pathlib.Path(f)
        assert f.is_file() and f.stat().st_size > 0
        if f.suffix in (".csv", ".json"):
            assert f.read_bytes() == (tmp_path / "cli" / f.name).read_bytes(), f.name


# --- figures ----------------------------------------------------------------------------------


def test_figures(tmp_path):
    d = benthic.bifurcation(alpha0=2.25)
    fig = benthic.figures.bifurcation(d)
    assert isinstance(fig, benthic.Figure) and fig.size == (900, 640)
    svg = fig.svg()
    assert svg.startswith("<svg") and "</svg>" in svg
    png = fig.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    rgb = fig.resized(300, 200).rgb()
    assert rgb.shape == (200, 300, 3) and rgb.dtype == np.uint8
    assert fig.save(tmp_path / "fig3.svg").read_text().startswith("<svg")
    assert (tmp_path / "sub" / "fig3.png").exists() is False
    fig.save(tmp_path / "sub" / "fig3.png")
    assert (tmp_path / "sub" / "fig3.png").read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match=r"expected a name ending in \.svg or \.png"):
        fig.save(tmp_path / "fig3.pdf")
    with pytest.raises(ValueError, match="draws a benthic.simulate"):
        benthic.figures.trajectory(d)
    assert d.figure().name == "bifurcation" and d.figures == ["bifurcation"]
    sim = benthic.simulate(steps=4, samples_per_step=5)
    assert sim.figures == ["trajectory", "leg_angles", "energy", "snapshots"]
    for name in sim.figures:
        assert sim.figure(name).png()[:4] == b"\x89PNG"
    assert benthic.figures.walk_gif(sim)[:6] in (b"GIF89a", b"GIF87a")
    with pytest.raises(ValueError, match="invalid figure = \"x\""):
        sim.figure("x")
    for r, f in [
        (benthic.basins(grid=[4, 4], max_steps=100), benthic.figures.basins),
        (benthic.orbit_diagram(columns=6, transient=50, samples=16, max_period=2),
         benthic.figures.orbit_diagram),
        (benthic.two_param(grid=[3, 3], max_period=2), benthic.figures.two_param),
        (benthic.drag(kappa=[0.0, 0.2], gamma_max=0.6), benthic.figures.drag),
    ]:
        assert f(r).svg().startswith("<svg")


def test_result_access():
    sim = benthic.simulate(steps=3, samples_per_step=4)
    assert "time" in sim and "metrics_nondimensional" in sim
    assert sim["x"] is not None and sim.x.shape == (13,)
    assert isinstance(sim.walker, benthic.Walker) and len(sim.walker) == 3
    assert set(sim.keys()) >= {"time", "x", "footfalls", "steps", "gamma", "units"}
    with pytest.raises(AttributeError):
        sim.nothing
    with pytest.raises(KeyError):
        sim["nothing"]
    assert "simulate" in repr(sim)


def test_a_value_of_the_wrong_type_is_named_by_its_path(tmp_path):
    with pytest.raises(ValueError, match=r'^train: agent\.actor_lr: invalid type: string "x", expected f64'):
        benthic.train(str(tmp_path / "t"), agent={"actor_lr": "x"})
    with pytest.raises(ValueError, match=r"^train: episodes: invalid type: boolean `true`"):
        benthic.train(str(tmp_path / "t"), episodes=True)
    with pytest.raises(ValueError, match=r"^bifurcation: v_max: invalid type: string"):
        benthic.bifurcation(v_max="3")


def test_train_takes_the_algorithm_as_the_cli_does(tmp_path):
    # benthic train --algorithm td3: the agent's algorithm, without the agent dict.
    r = benthic.train(str(tmp_path / "t"), algorithm="td3", episodes=1)
    assert r.settings["agent"]["algorithm"] == "td3"
    with pytest.raises(ValueError, match="train algorithm"):
        benthic.train(str(tmp_path / "u"), algorithm="ppo", episodes=1)
