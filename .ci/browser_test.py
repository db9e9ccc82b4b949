"""The explorer page (web/, crates/benthic-web) in headless Debian chromium, driven over the Chrome
DevTools protocol. Checks what issue 18 asks and docs/explore.md promises: no console errors or
warnings; Fig. 3 at alpha0 = 2.25 lists the fold and the period doubling at the numbers
`benthic bifurcation` prints; moving the gamma slider across the fold changes the number of stable
fixed points; a policy.json written by `benthic train` replays the steps of
`benthic rollout --policy`; a bad URL parameter shows a clear message. Saves screenshots and the
timings (BENCHMARKS.md) under $ARTIFACTS.

Environment: BENTHIC (the CLI binary), ARTIFACTS (output directory).
"""

import base64
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket  # websocket-client, pinned in .ci/browser-test

BENTHIC = os.environ["BENTHIC"]
ARTIFACTS = os.environ["ARTIFACTS"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """One page of a headless chromium over CDP, collecting console errors and warnings."""

    def __init__(self, profile):
        self.port = free_port()
        self.proc = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu",
             "--no-first-run", "--no-default-browser-check", f"--user-data-dir={profile}",
             f"--remote-debugging-port={self.port}", "--window-size=1200,900", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{self.port}/json") as r:
                    pages = [t for t in json.load(r) if t["type"] == "page"]
                if pages:
                    break
            except OSError:
                pass
            if time.time() > deadline:
                raise SystemExit("chromium did not open its DevTools port")
            time.sleep(0.2)
        self.ws = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=60)
        self.next_id = 0
        self.problems = []
        for domain in ["Runtime", "Log", "Page"]:
            self.call(f"{domain}.enable")

    def _event(self, m):
        method, p = m.get("method"), m.get("params", {})
        if method == "Runtime.consoleAPICalled" and p["type"] in ("error", "warning", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"])
            self.problems.append(f"console.{p['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.problems.append(f"exception: {d.get('exception', {}).get('description', d['text'])}")
        elif method == "Log.entryAdded" and p["entry"]["level"] in ("error", "warning"):
            self.problems.append(f"log.{p['entry']['level']}: {p['entry']['text']}")

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m["result"]
            self._event(m)

    def eval(self, expr):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expr}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def wait(self, expr, timeout=120):
        deadline = time.time() + timeout
        while not self.eval(expr):
            if time.time() > deadline:
                raise SystemExit(f"timed out waiting for {expr}")
            time.sleep(0.1)

    def open(self, url):
        self.call("Page.navigate", url=url)
        self.wait("document.readyState === 'complete' && "
                  "(document.body.dataset.ready === '1' || !document.getElementById('error').hidden)")

    def screenshot(self, name):
        height = self.eval("document.documentElement.scrollHeight")
        self.call("Emulation.setDeviceMetricsOverride", width=1200, height=height,
                  deviceScaleFactor=1, mobile=False)
        shot = self.call("Page.captureScreenshot", format="png", captureBeyondViewport=True)
        self.call("Emulation.clearDeviceMetricsOverride")
        path = os.path.join(ARTIFACTS, name)
        with open(path, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        return path

    def close(self):
        self.ws.close()
        self.proc.terminate()
        self.proc.wait(timeout=20)


def cli_json(*args):
    out = subprocess.run([BENTHIC, *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def move_slider(b, name, value):
    b.eval(f"(() => {{ const s = document.getElementById('{name}'); s.value = '{value}';"
           f" s.dispatchEvent(new Event('input')); }})()")


failures = []


def main():
    os.makedirs(ARTIFACTS, exist_ok=True)
    work = tempfile.mkdtemp(prefix="benthic-browser-")
    server = subprocess.Popen([BENTHIC, "explore", "--port", "0", "--no-build"],
                              stdout=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    url = line.split()[2]
    print(f"serving {url}", flush=True)
    b = Browser(os.path.join(work, "profile"))
    try:
        run(b, url, work)
    finally:
        b.close()
        server.terminate()
        server.wait(timeout=20)
        shutil.rmtree(work, ignore_errors=True)
    if failures:
        sys.exit(f"{len(failures)} browser check(s) failed: {failures}")
    print("all browser checks passed")


def run(b, url, work):
    # 1. Fig. 3 at alpha0 = 2.25: the special points of `benthic bifurcation`.
    b.open(url + "?alpha0=2.25&gamma=0.1&kappa=0")
    check(b.eval("document.getElementById('error').hidden"), "the page opens without an error")
    special = b.eval("[...document.querySelectorAll('#special li')].map(li => "
                     "({kind: li.dataset.kind, period: +li.dataset.period, text: li.textContent}))")
    cli = cli_json("bifurcation", "--alpha0", "2.25")["special_points"]
    for kind in ["fold", "period_doubling"]:
        want = next(p for p in cli if p["kind"] == kind and p["period"] == 1)["gamma"]
        shown = [s["text"] for s in special if s["kind"] == kind and s["period"] == 1]
        check(len(shown) == 1 and f"γ = {want:.6f}" in shown[0],
              f"{kind} shown at γ = {want:.6f} as `benthic bifurcation` prints: {shown}")
    check(any("0.216029" in s["text"] for s in special), "the fold γ = 0.216029 is shown")
    check(any("0.694864" in s["text"] for s in special), "the PD γ = 0.694864 is shown")
    b.wait("window.benthic.regimeProgress >= 1", timeout=300)
    b.screenshot("explorer-alpha0-2.25.png")

    # 2. Across the fold the number of stable fixed points changes (2 -> 1).
    stable = lambda: int(b.eval("document.getElementById('fixed').dataset.stable"))
    before = stable()
    move_slider(b, "gamma", "0.3")
    after = stable()
    check(before == 2 and after == 1,
          f"moving γ from 0.1 to 0.3 (across the fold at 0.216) changes the stable fixed points: {before} -> {after}")
    b.wait("location.search.includes('gamma=0.3')", timeout=10)
    check(True, "the URL holds the new γ")
    b.screenshot("explorer-gamma-0.3.png")

    # 3. Timings: diagram recompute + redraw per slider move (alpha0 moves recompute the whole
    # continuation), and the animation's frame rate.
    b.eval("window.benthic.redraws = []")
    for i in range(40):
        move_slider(b, "alpha0", f"{2.05 + 0.01 * i:.3f}")
    alpha_moves = b.eval("window.benthic.redraws.map(r => r.diagram)")
    b.eval("window.benthic.redraws = []")
    for i in range(40):
        move_slider(b, "gamma", f"{0.02 + 0.02 * i:.3f}")
    gamma_moves = b.eval("window.benthic.redraws.map(r => r.diagram)")
    b.eval("window.benthic.frames = []; window.benthic.frameDraws = []")
    time.sleep(3)
    frames = b.eval("window.benthic.frames")
    draws = b.eval("window.benthic.frameDraws")
    intervals = [y - x for x, y in zip(frames, frames[1:])]
    refresh = b.eval("new Promise(r => { const t = []; const f = (n) => { t.push(n); "
                     "if (t.length < 61) requestAnimationFrame(f); else r((t[60] - t[0]) / 60); }; "
                     "requestAnimationFrame(f); })")
    timings = {
        "diagram_ms_alpha0_move": summary(alpha_moves),
        "diagram_ms_gamma_move": summary(gamma_moves),
        "frame_interval_ms": summary(intervals),
        "walker_draw_ms_per_frame": summary(draws),
        "empty_raf_interval_ms": refresh,
        "browser": b.call("Browser.getVersion")["product"],
    }
    with open(os.path.join(ARTIFACTS, "timings.json"), "w") as f:
        json.dump(timings, f, indent=2)
    print(json.dumps(timings, indent=2), flush=True)
    check(timings["diagram_ms_alpha0_move"]["median"] < 16,
          "diagram recompute + redraw after an α0 move under 16 ms (median)")

    # 4. A policy written by `benthic train` replays the steps of `benthic rollout --policy`.
    out = os.path.join(work, "train")
    subprocess.run([BENTHIC, "train", "--episodes", "30", "--seed", "3", "--out", out],
                   check=True, capture_output=True)
    policy = os.path.join(out, "policy.json")
    want = cli_json("rollout", "--policy", policy)
    b.call("DOM.enable")
    doc = b.call("DOM.getDocument")
    node = b.call("DOM.querySelector", nodeId=doc["root"]["nodeId"], selector="#policy-file")
    b.call("DOM.setFileInputFiles", nodeId=node["nodeId"], files=[policy])
    b.wait("!!document.getElementById('policy-steps').dataset.json")
    got = json.loads(b.eval("document.getElementById('policy-steps').dataset.json"))
    worst = max_difference(got["steps"], want["steps"])
    # The actor is f32: the browser's WebAssembly sums its products in another order than the
    # native SIMD kernels (and without FMA), so the steps agree to f32 rounding, not bit for bit
    # (measured: 7.4e-7 over 30 steps).
    check(len(got["steps"]) == len(want["steps"]) and worst <= 1e-5,
          f"the page replays the {len(want['steps'])} steps of `benthic rollout --policy` "
          f"(largest difference {worst:.1e})")
    check(got["gait"] == want["gait"], f"the same gait: {got['gait']} / {want['gait']}")
    b.screenshot("explorer-policy.png")

    # 5. A bad URL parameter gets a clear message, and the page still works.
    for query, words in [("?alpha0=abc", ["alpha0", "abc", "number"]),
                         ("?gamma=-1", ["gamma"]),
                         ("?impact=hard", ["impact", "magnitude or signed"]),
                         ("?colour=red", ["colour", "alpha0"])]:
        b.open(url + query)
        msg = b.eval("document.getElementById('error').hidden ? '' : "
                     "document.getElementById('error').textContent")
        check(all(w in msg for w in words), f"{query} shows a clear message: {msg!r}")
    check(b.eval("document.querySelectorAll('#special li').length") > 0,
          "after a bad parameter the page shows the defaults")
    b.screenshot("explorer-bad-url.png")

    check(not b.problems, f"no console errors or warnings: {b.problems}")


def summary(xs):
    xs = sorted(xs)
    return {"n": len(xs), "median": statistics.median(xs), "p90": xs[int(0.9 * (len(xs) - 1))],
            "max": xs[-1]} if xs else {"n": 0}


def max_difference(a, b):
    worst = 0.0
    if len(a) != len(b):
        return float("inf")
    for x, y in zip(a, b):
        if x.keys() != y.keys():
            return float("inf")
        for k in x:
            if isinstance(x[k], (int, float)) and isinstance(y[k], (int, float)):
                worst = max(worst, abs(x[k] - y[k]) / max(1.0, abs(y[k])))
            elif x[k] != y[k]:
                return float("inf")
    return worst


if __name__ == "__main__":
    main()
