"""Jupyter's "interrupt the kernel" stops `benthic.train` on a real ipykernel, and the run resumes.

Our users run long trainings in notebooks, where Ctrl-C is the toolbar's interrupt button: the
server calls `KernelManager.interrupt_kernel()`, which sends the kernel SIGINT (the kernelspec's
default `interrupt_mode`, "signal") or asks the kernel to send it to itself (`interrupt_mode`
"message"). The training runs in Rust without the GIL, so before the waiting thread looked at
Python's signals (benthic-py's interrupt.rs) the KeyboardInterrupt came only when the call
returned, here after a million episodes: the cell would not stop. This test starts a real kernel
with jupyter_client, running this interpreter, interrupts a training once it is under way and
checks what the notebook gets (the execute reply and the iopub error: a KeyboardInterrupt saying
where it stopped), then that the same kernel is alive and resumes the run from its checkpoint.

The subprocess test in test_learning.py sends SIGINT itself; this one checks that ipykernel's own
handling of the interrupt (its SIGINT handler around a cell, its control channel) reaches benthic.
"""

import ast
import json
import os
import queue
import re
import sys
import textwrap
import time

import pytest

for _module in ("jupyter_client", "ipykernel"):
    pytest.importorskip(_module, reason=f"{_module} is not installed (.ci/python-test installs it)")

from ipykernel.kernelspec import get_kernel_dict  # noqa: E402
from jupyter_client import KernelManager  # noqa: E402
from jupyter_client.kernelspec import KernelSpecManager  # noqa: E402

# Guards against a hang only: the wheel is a debug build and an episode takes up to a second or
# so; without the feature the interrupted cell would run for days and this is what fails.
TIMEOUT = 600

STOPPED = re.compile(
    r"stopped at episode (\d+) on request; the checkpoint is written, resume to go on"
)


def _reply(kc, msg_id, deadline):
    """The shell reply to `msg_id` (other replies are skipped)."""
    while True:
        try:
            msg = kc.get_shell_msg(timeout=max(deadline - time.monotonic(), 0))
        except queue.Empty:
            msg = None
        if msg is None:
            pytest.fail(f"no reply to the cell in {TIMEOUT} s: it is still running")
        if msg["parent_header"].get("msg_id") == msg_id:
            return msg


def _iopub(kc, msg_id, deadline):
    """The iopub messages of `msg_id`, up to its status "idle"."""
    got = []
    while True:
        try:
            msg = kc.get_iopub_msg(timeout=max(deadline - time.monotonic(), 0))
        except queue.Empty:
            msg = None
        if msg is None:
            pytest.fail(f"the cell was not idle in {TIMEOUT} s; its iopub messages: {got}")
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        got.append(msg)
        if msg["msg_type"] == "status" and msg["content"]["execution_state"] == "idle":
            return got


def _run(kc, code):
    """Executes `code` in the kernel; (the reply's content, the cell's iopub messages)."""
    deadline = time.monotonic() + TIMEOUT
    msg_id = kc.execute(code)
    reply = _reply(kc, msg_id, deadline)
    return reply["content"], _iopub(kc, msg_id, deadline)


# interrupt_mode "signal": the kernelspec's default, jupyter_client sends SIGINT to the kernel's
# process group; "message": jupyter_client sends an interrupt_request on the control channel and
# ipykernel's control thread sends SIGINT to the kernel.
# progress: with a callable, whose first call marks that training is under way, or without one
# (the usual cell), when the run's folder appearing does (train makes it just before episode 1).
# Without the waiting thread, the second never returns (the cell runs on for a million episodes)
# and the first raises a bare KeyboardInterrupt from inside the callable, which then ran on the
# kernel's main thread, with no message saying where it stopped.
@pytest.mark.parametrize("progress", [True, False], ids=["progress", "no-progress"])
@pytest.mark.parametrize("interrupt_mode", ["signal", "message"])
def test_interrupting_the_kernel_stops_train_after_its_episode_and_it_resumes(
    tmp_path, interrupt_mode, progress
):
    # The kernelspec `python -m ipykernel install` writes for this interpreter (the test venv's),
    # in a folder of its own so that no kernel installed on the machine is picked instead.
    spec = get_kernel_dict()
    assert spec["argv"][0] == sys.executable
    if interrupt_mode != "signal":
        spec["interrupt_mode"] = interrupt_mode
    kernels = tmp_path / "kernels"
    (kernels / "benthic-test").mkdir(parents=True)
    (kernels / "benthic-test" / "kernel.json").write_text(json.dumps(spec))
    km = KernelManager(
        kernel_name="benthic-test",
        kernel_spec_manager=KernelSpecManager(kernel_dirs=[str(kernels)]),
        connection_file=str(tmp_path / "connection.json"),
    )
    assert km.kernel_spec.interrupt_mode == interrupt_mode

    out = tmp_path / "run"
    marker = tmp_path / "started"
    under_way = marker if progress else out
    work = tmp_path / "work"
    work.mkdir()
    km.start_kernel(cwd=str(work), env={**os.environ, "IPYTHONDIR": str(tmp_path / "ipython")})
    try:
        kc = km.blocking_client()
        kc.start_channels()
        try:
            kc.wait_for_ready(timeout=TIMEOUT)
            content, _ = _run(kc, f"import sys; assert sys.executable == {sys.executable!r}")
            assert content["status"] == "ok", content

            code = textwrap.dedent(
                f"""
                import pathlib, benthic
                out = pathlib.Path({str(out)!r})
                def progress(episode, total, stats):
                    marker = pathlib.Path({str(marker)!r})
                    if not marker.exists():
                        marker.write_text(str(episode))
                r = benthic.train(
                    out, episodes=1_000_000, seed=5, progress={"progress" if progress else None}
                )
                """
            )
            deadline = time.monotonic() + TIMEOUT
            msg_id = kc.execute(code)
            while not under_way.exists():
                assert time.monotonic() < deadline, f"training did not start in {TIMEOUT} s"
                assert km.is_alive(), "the kernel died before training started"
                # A reply now means the cell ended before its first episode (say, an ImportError).
                try:
                    early = kc.get_shell_msg(timeout=0.2)
                except queue.Empty:
                    continue
                assert early["parent_header"].get("msg_id") != msg_id, early["content"]

            km.interrupt_kernel()
            reply = _reply(kc, msg_id, deadline)["content"]
            iopub = _iopub(kc, msg_id, deadline)

            assert reply["status"] == "error", reply
            assert reply["ename"] == "KeyboardInterrupt", reply
            m = STOPPED.fullmatch(reply["evalue"])
            assert m, f"evalue {reply['evalue']!r}"
            stopped = int(m.group(1))
            assert 1 <= stopped < 1_000_000
            # What the notebook shows under the cell: the same error on iopub.
            errors = [msg["content"] for msg in iopub if msg["msg_type"] == "error"]
            assert [(e["ename"], e["evalue"]) for e in errors] == [
                ("KeyboardInterrupt", reply["evalue"])
            ], iopub
            assert (out / "checkpoint.bin").is_file()

            # The same kernel (its `out` is the cell's above) goes on from the checkpoint.
            content, iopub = _run(
                kc,
                f"r = benthic.train(out, resume=True, episodes={stopped + 1})\n"
                "r.curve['episode'].tolist()",
            )
            assert content["status"] == "ok", content
            results = [
                msg["content"]["data"]["text/plain"]
                for msg in iopub
                if msg["msg_type"] == "execute_result"
            ]
            assert len(results) == 1, iopub
            episodes = ast.literal_eval(results[0])
            assert len(episodes) == stopped + 1
            assert episodes == list(range(1, stopped + 2))
            assert km.is_alive()
        finally:
            kc.stop_channels()
    finally:
        km.shutdown_kernel(now=True)
