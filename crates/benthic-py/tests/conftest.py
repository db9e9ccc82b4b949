"""Shared fixtures: the golden files written by the Rust CLI (tests/data/regenerate.sh) and, when
one is built, the CLI itself, so that the same comparisons also run live."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

DATA = pathlib.Path(__file__).parent / "data"
REPO = pathlib.Path(__file__).resolve().parents[3]


def plain_track(path):
    """A benthic plain track (`# ...` comments, a header `frame,time_s,part_x,part_y,...`) as
    arrays: (rows as floats with NaN for gaps, part names, points of shape (frames, parts, 2))."""
    import numpy as np

    lines = [l for l in pathlib.Path(path).read_text().splitlines() if not l.startswith("#")]
    header = lines[0].split(",")
    rows = np.array([[float(c) if c else np.nan for c in l.split(",")] for l in lines[1:]])
    parts = [h[:-2] for h in header[2::2]]
    return rows, parts, rows[:, 2:].reshape(len(rows), len(parts), 2)


def find_cli():
    """The `benthic` binary: $BENTHIC_CLI, else a build under $CARGO_TARGET_DIR or target/, else
    one on PATH; None if there is none."""
    env = os.environ.get("BENTHIC_CLI")
    if env:
        return env
    dirs = [os.environ.get("CARGO_TARGET_DIR"), str(REPO / "target")]
    for d in filter(None, dirs):
        for profile in ("release", "debug"):
            p = pathlib.Path(d) / profile / "benthic"
            if p.is_file() and os.access(p, os.X_OK):
                return str(p)
    return shutil.which("benthic")


@pytest.fixture(scope="session")
def golden():
    """Loads tests/data/NAME.json."""

    def load(name):
        with open(DATA / f"{name}.json") as f:
            return json.load(f)

    return load


@pytest.fixture(scope="session")
def cli_json():
    """Runs the CLI with `--json` (in tests/data) and parses its output; skips without a CLI."""
    exe = find_cli()

    def run(*args):
        if exe is None:
            pytest.skip("no benthic CLI built (set BENTHIC_CLI to compare live)")
        out = subprocess.run(
            [exe, *args, "--json"], cwd=DATA, check=True, capture_output=True, text=True
        )
        return json.loads(out.stdout)

    return run
