"""Parity of the front ends: every CLI subcommand (the table benthic_tasks::capabilities, which the
CLI's tests check against its clap subcommands) has its Python counterpart in `benthic`."""

import inspect

import benthic


def test_every_capability_has_its_python_counterpart():
    caps = benthic._capabilities()
    clis = [c["cli"] for c in caps]
    for name in ["fixed-points", "iterate", "bifurcation", "reproduce", "drag", "two-param",
                 "basins", "orbit-diagram", "simulate", "kinematics", "robot", "train",
                 "rollout", "study", "explore"]:
        assert name in clis, name
    missing = [c["python"] for c in caps if not callable(getattr(benthic, c["python"], None))]
    assert not missing, f"CLI subcommands without a Python counterpart: {missing}"
    for c in caps:
        f = getattr(benthic, c["python"])
        assert c["python"] in benthic.__all__, c
        assert inspect.getdoc(f), f"benthic.{c['python']} has no docstring"
        assert c["python"] == c["cli"].replace("-", "_")
    assert benthic.capabilities()[0] == (caps[0]["cli"], caps[0]["python"], caps[0]["what"])
