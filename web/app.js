// The explorer page: controls <-> URL <-> the WebAssembly module (crates/benthic-web), which
// computes everything and draws the figures on the canvases. No physics here; no dependencies
// besides the module's generated glue (pkg/, built by scripts/build-web).
import init, { Page } from './pkg/benthic_web.js';

const $ = (id) => document.getElementById(id);
const NUMBERS = ['alpha0', 'gamma', 'kappa', 'v0'];
const CHOICES = ['impact', 'sweep', 'start'];
// Animation speed: nondimensional time units (one stance each) per second.
const STEPS_PER_SECOND = 2;

// Measurements the browser test reads (BENCHMARKS.md).
window.benthic = { redraws: [], frames: [], frameDraws: [], ready: false };

function showError(message) {
  const e = $('error');
  e.textContent = message;
  e.hidden = false;
}

function clearError() {
  $('error').hidden = true;
}

function stateToControls(page) {
  const s = JSON.parse(page.state_json());
  for (const k of NUMBERS) {
    $(k).value = s[k];
    $(k).nextElementSibling.textContent = s[k];
  }
  for (const k of CHOICES) $(k).value = s[k];
}

function controlsQuery() {
  return [...NUMBERS, ...CHOICES].map((k) => `${k}=${$(k).value}`).join('&');
}

function fmt(x, digits = 6) {
  const v = Number(x);
  // A value that rounds to zero is shown as 0, not "-0.000000" (SN0 sits at gamma ~ -1e-17).
  return (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits);
}

function showDiagramFacts(info) {
  $('special').replaceChildren(...info.special_points.map((p) => {
    const li = document.createElement('li');
    li.dataset.kind = p.kind;
    li.dataset.period = p.period;
    li.textContent = `${p.label} (${p.kind.replaceAll('_', ' ')}, period ${p.period}): ` +
      `γ = ${fmt(p.gamma)}, v = ${fmt(p.v)}, multiplier = ${fmt(p.multiplier, 4)}`;
    return li;
  }));
  const fixed = $('fixed');
  fixed.dataset.stable = info.stable;
  const list = info.fixed_points.map((f) => `${fmt(f.v, 4)} (${f.stability}, multiplier ${fmt(f.multiplier, 3)})`);
  fixed.textContent = `γ = ${info.gamma}: ${info.stable} stable of ${info.fixed_points.length} ` +
    `fixed point(s) with v < 3: ${list.join(', ')}`;
}

// The fast part, on every slider move: Fig. 3 and the cobweb.
function redrawFast(page) {
  const t0 = performance.now();
  const info = JSON.parse(page.draw_diagram($('diagram')));
  showDiagramFacts(info);
  const t1 = performance.now();
  page.draw_cobweb($('cobweb'));
  const t2 = performance.now();
  window.benthic.redraws.push({ diagram: t1 - t0, cobweb: t2 - t1 });
  $('timing').textContent = `Diagram recomputed and drawn in ${fmt(t1 - t0, 1)} ms, cobweb ${fmt(t2 - t1, 1)} ms.`;
}

// The slower parts, once the sliders rest: walks, basins, regime marker.
let walkStart = 0;
function redrawSlow(page) {
  const n = page.start_walks();
  walkStart = performance.now();
  $('walk1').hidden = page.walk_count() < 2;
  const b = JSON.parse(page.draw_basins($('basins')));
  $('threshold').textContent = b.threshold
    ? `Bistable: starts below v0 = ${fmt(b.threshold.unstable, 4)} (the unstable gait) settle on the slow gait ` +
      `${fmt(b.threshold.slow, 4)}, faster starts on the fast gait ${fmt(b.threshold.fast, 4)}.`
    : 'Not bistable at this torque: every start reaches the same attractor.';
  page.regime_start();
  regimeLoop(page);
  return n;
}

let regimeRunning = false;
let regimeGrid = '';
function regimeLoop(page) {
  // Redraw the marker on the finished map at once; go on refining in slices of about 8 ms.
  regimeGrid = page.draw_regime($('regime'));
  if (regimeRunning) return;
  regimeRunning = true;
  const slice = () => {
    const t0 = performance.now();
    let p = 0;
    try {
      do { p = page.regime_work(); } while (p < 1 && performance.now() - t0 < 8);
    } catch (e) {
      regimeRunning = false;
      showError(String(e));
      return;
    }
    if (p >= 1 || Math.floor(p * 3) > Math.floor((window.benthic.regimeProgress || 0) * 3)) {
      regimeGrid = page.draw_regime($('regime'));
    }
    window.benthic.regimeProgress = p;
    $('regime-status').textContent = p >= 1
      ? `Regime map done (${regimeGrid} grid); × marks the current (γ, α₀).`
      : `Computing the regime map: ${Math.round(p * 100)}% (showing the ${regimeGrid || 'first'} grid)...`;
    if (p < 1) setTimeout(slice, 0); else regimeRunning = false;
  };
  setTimeout(slice, 0);
}

function animate(page) {
  const frame = (now) => {
    const b = window.benthic;
    b.frames.push(now);
    if (b.frames.length > 240) b.frames.shift();
    const t = (now - walkStart) / 1000 * STEPS_PER_SECOND;
    const t0 = performance.now();
    for (let i = 0; i < page.walk_count(); i++) page.draw_walk($(`walk${i}`), i, t);
    b.frameDraws.push(performance.now() - t0);
    if (b.frameDraws.length > 240) b.frameDraws.shift();
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

function policyTable(out) {
  const cols = ['step', 'leg', 'gamma', 'alpha0', 'v', 'x', 'y', 'reward'];
  const head = document.createElement('tr');
  head.replaceChildren(...cols.map((c) => Object.assign(document.createElement('th'), { textContent: c })));
  const rows = out.steps.map((s) => {
    const tr = document.createElement('tr');
    tr.replaceChildren(...cols.map((c) => Object.assign(document.createElement('td'), {
      textContent: Number.isInteger(s[c]) ? s[c] : fmt(s[c], 4),
    })));
    return tr;
  });
  $('policy-steps').replaceChildren(head, ...rows);
  $('policy-steps').dataset.json = JSON.stringify(out);
}

async function main() {
  await init();
  const page = new Page();
  try {
    page.set_query(location.search);
  } catch (e) {
    showError(`This address has a bad parameter, so the explorer shows the defaults: ${e}`);
  }
  stateToControls(page);
  let slowTimer = 0;
  let query = '';
  const onChange = () => {
    for (const k of NUMBERS) $(k).nextElementSibling.textContent = $(k).value;
    try {
      query = page.set_query(controlsQuery());
      clearError();
      redrawFast(page);
    } catch (e) {
      showError(String(e));
      return;
    }
    clearTimeout(slowTimer);
    slowTimer = setTimeout(() => {
      // The address follows once the sliders rest (browsers throttle frequent rewrites).
      history.replaceState(null, '', `?${query}`);
      try { redrawSlow(page); } catch (e) { showError(String(e)); }
    }, 150);
  };
  for (const k of [...NUMBERS, ...CHOICES]) $(k).addEventListener('input', onChange);
  $('policy-file').addEventListener('change', async (ev) => {
    const file = ev.target.files[0];
    if (!file) return;
    try {
      const out = JSON.parse(page.load_policy(file.name, await file.text()));
      $('policy').hidden = false;
      page.draw_policy($('policy'));
      policyTable(out);
      $('policy-status').textContent = `${file.name}: ${out.steps.length} steps, gait ${out.gait}, ` +
        `total reward ${fmt(out.total_reward, 4)}; its steps are the circles on the diagram at its median α₀.`;
      clearError();
    } catch (e) {
      showError(String(e));
    }
  });
  try {
    redrawFast(page);
    redrawSlow(page);
  } catch (e) {
    showError(String(e));
  }
  animate(page);
  window.benthic.ready = true;
  document.body.dataset.ready = '1';
}

main().catch((e) => showError(`The explorer could not start: ${e}`));
