"""benthic.kinematics over NumPy arrays and movement's pose datasets: the same Rust pipeline as
`benthic kinematics` on files, so the same numbers (issue 16)."""

import json
import subprocess

import pytest

import benthic
import benthic.kinematics as bk
from conftest import REPO, plain_track
from test_tasks import CLI

SKATE1_DLC = REPO / "data" / "synthetic" / "skate1_dlc.csv"
SKATE1_PLAIN = REPO / "data" / "synthetic" / "skate1_plain.csv"
TABLE = ["v_m", "v_m_sd", "phi_deg", "phi_deg_sd", "alpha_p", "alpha_p_sd", "slip_per_step",
         "slip_per_step_sd", "steps_used", "v_star", "step_period", "loess_span_points"]


def numbers(individual):
    return {k: individual[k] for k in TABLE}


def close(a, b, rel=1e-9):
    for k in TABLE:
        assert a[k] == pytest.approx(b[k], rel=rel, abs=1e-12), (k, a[k], b[k])


def test_the_module_is_callable_as_the_subcommand():
    assert benthic.kinematics is bk
    r = benthic.kinematics([SKATE1_PLAIN])
    assert r.individuals[0]["format"] == "plain"
    assert bk.files([SKATE1_PLAIN]).individuals == r.individuals


def test_auto_is_the_clis_word_for_detect():
    # `--format auto` and `--y-axis auto` are the CLI's defaults; the same word works here.
    r = benthic.kinematics([SKATE1_DLC], px_per_cm=40, fps=27.5)
    auto = benthic.kinematics([SKATE1_DLC], px_per_cm=40, fps=27.5, format="auto",
                              y_axis="auto")
    assert auto.individuals[0]["format"] == "dlc"
    close(numbers(auto.individuals[0]), numbers(r.individuals[0]), rel=0)
    with pytest.raises(ValueError, match=r"sideways.*`up` or `down` \(or `auto`\)"):
        benthic.kinematics([SKATE1_DLC], y_axis="sideways")


def test_movement_dlc_file_gives_the_cli_numbers(tmp_path):
    load_poses = pytest.importorskip("movement.io.load_poses")
    ds = load_poses.from_dlc_file(SKATE1_DLC, fps=27.5)
    r = bk.from_movement(ds, px_per_cm=40)
    assert [i["individual"] for i in r.individuals] == ["skate1_dlc"]
    assert r.individuals[0]["format"] == "arrays"
    files = benthic.kinematics([SKATE1_DLC], px_per_cm=40, fps=27.5)
    close(numbers(r.individuals[0]), numbers(files.individuals[0]))
    # The paper's quantities are there, near the true values of the synthetic skate 1.
    assert r.individuals[0]["alpha_p"] == pytest.approx(2.25, abs=0.01)
    if CLI:
        # --out: the CLI's default folder would be out/kinematics in the checkout.
        p = subprocess.run([CLI, "kinematics", str(SKATE1_DLC), "--px-per-cm", "40", "--fps",
                            "27.5", "--json", "--out", str(tmp_path / "cli")],
                           check=True, capture_output=True, text=True)
        close(numbers(r.individuals[0]), numbers(json.loads(p.stdout)[0]))
    # Frames instead of seconds: the dataset's fps is used.
    ds_frames = load_poses.from_dlc_file(SKATE1_DLC)
    with pytest.raises(ValueError, match="--fps"):
        bk.from_movement(ds_frames, px_per_cm=40)
    r2 = bk.from_movement(ds_frames, px_per_cm=40, fps=27.5)
    close(numbers(r2.individuals[0]), numbers(r.individuals[0]))


def test_arrays_give_the_numbers_of_the_file():
    rows, parts, points = plain_track(SKATE1_PLAIN)
    r = bk.reduce(points, rows[:, 1], parts=parts, px_per_cm=40, name="skate1")
    close(numbers(r.individuals[0]), numbers(benthic.kinematics([SKATE1_PLAIN]).individuals[0]))
    assert r.individuals[0]["individual"] == "skate1"
    with pytest.raises(ValueError, match="unknown body part"):
        bk.reduce(points, rows[:, 1], parts=["a", "b", "c", "d"], px_per_cm=40)
    with pytest.raises(ValueError, match="invalid units"):
        bk.reduce(points, rows[:, 1], parts=parts, units="furlong")
    with pytest.raises(ValueError, match="expected \\(frames, 4, 2\\)"):
        bk.reduce(points[:, :, :1], rows[:, 1], parts=parts, px_per_cm=40)
