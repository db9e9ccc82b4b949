"""The Python blocks of docs/python.md, run as a user pastes them into one session: every block
must run, and a value quoted in a comment right after an expression (`m.next(0.5)  # 0.41439...`)
must be what the expression gives, to the digits shown. The files and arrays a user brings
(`kinovea_export.csv`, `video_DLC.h5`, `points`, `time`) are stood in for by the synthetic tracks
in data/synthetic. The guide once named a result key that did not exist."""

import re

import pytest

from conftest import REPO, plain_track

DOC = REPO / "docs" / "python.md"
SYNTHETIC = REPO / "data" / "synthetic"


def blocks():
    text = DOC.read_text()
    return [
        (text[: m.start()].count("\n") + 2, m.group(1))
        for m in re.finditer(r"```python\n(.*?)```", text, re.S)
    ]


def stand_ins():
    """What the guide's kinematics block expects the user to have."""
    rows, _, points = plain_track(SYNTHETIC / "skate1_plain.csv")
    names = {
        "kinovea_export.csv": str(SYNTHETIC / "skate1_kinovea.csv"),
        "video_DLC.h5": str(SYNTHETIC / "skate1_dlc.csv"),
    }
    return {"points": points, "time": rows[:, 1]}, names


#: `expression  # number` where the comment opens with the value the expression gives.
QUOTED = re.compile(r"^(?P<expr>[^#=]+?)\s+#\s*(?P<value>-?\d+\.\d+(?:e-?\d+)?)(?:\s|;|$)")


def quoted_values(code):
    return [(m["expr"].strip(), m["value"]) for m in map(QUOTED.match, code.splitlines()) if m]


def test_the_guide_has_the_blocks_this_test_knows():
    found = blocks()
    assert len(found) >= 5, len(found)
    assert sum(len(quoted_values(code)) for _, code in found) >= 2


def test_the_guides_python_blocks_run_and_give_the_values_they_quote(tmp_path, monkeypatch):
    pytest.importorskip("movement.io.load_poses")
    monkeypatch.chdir(tmp_path)
    arrays, names = stand_ins()
    namespace = dict(arrays)
    for line, code in blocks():
        for name, path in names.items():
            code = code.replace(f'"{name}"', repr(path))
        try:
            exec(compile(code, f"{DOC}:{line}", "exec"), namespace)
        except Exception as e:  # noqa: BLE001 - the guide's line is the useful part of the report
            pytest.fail(f"docs/python.md block at line {line}: {type(e).__name__}: {e}")
        for expr, shown in quoted_values(code):
            got = float(eval(expr, namespace))
            decimals = len(shown.split(".")[1].split("e")[0])
            unit = 10.0 ** (-decimals) * (10.0 ** int(shown.split("e")[1]) if "e" in shown else 1.0)
            assert abs(got - float(shown)) <= 1.5 * unit, (line, expr, got, shown)
