//! The browser explorer (docs/explore.md): the WebAssembly module behind `web/index.html`.
//!
//! It only translates: the page's state (its URL query, [`state::PageState`]) to the settings of
//! `benthic-tasks`, whose `run` functions compute everything, and their results to the figures of
//! `benthic-figures`, drawn on the page's canvases through plotters' canvas backend. There is no
//! physics, no figure and no validation here: the tasks' `validate()` words every message.
//!
//! [`Explorer`] is the native core (tested natively); [`Page`] is its wasm-bindgen face.
//!
//! Not `forbid(unsafe_code)`: the code wasm-bindgen's macros generate for [`Page`] uses `unsafe`.

pub mod state;

use benthic_analysis::diagram::Diagram;
use benthic_analysis::Stability;
use benthic_figures::bifurcation::DiagramFigure;
use benthic_figures::cobweb::CobwebFigure;
use benthic_figures::two_param::RegimeFigure;
use benthic_figures::walker::{WalkerFrame, WalkerScene};
use benthic_figures::{basins::BasinFigure, Figure, Sized as AtSize};
use benthic_tasks::basins::{self, BasinsSettings};
use benthic_tasks::bifurcation::{self, BifurcationSettings};
use benthic_tasks::fixed_points::{self, FixedPointResult, FixedPointSettings};
use benthic_tasks::rollout::{self, RolloutResult, RolloutSettings};
use benthic_tasks::simulate::{self, SimulateSettings, Simulation};
use benthic_tasks::two_param::{self, TwoParam, TwoParamSettings};
use serde_json::{json, Value};
use state::{PageState, Start};
use wasm_bindgen::prelude::*;

/// The torque range of the diagram (Fig. 3's).
pub const GAMMA_MAX: f64 = 1.2;
/// The speed range of the diagram, the cobweb and the basins (the walking family).
pub const V_MAX: f64 = 3.0;
/// Stances of each walker animation.
pub const WALK_STEPS: usize = 40;
/// The regime map's grids, coarse to fine: the first comes from `two_param::run` with the
/// curves, the others are refined one row at a time.
pub const REGIME_GRIDS: [[usize; 2]; 3] = [[30, 20], [75, 50], [150, 100]];

type Result<T> = std::result::Result<T, String>;

fn err(e: impl std::fmt::Display) -> String {
    e.to_string().replace('\n', " ")
}

/// The regime map being computed: the finished picture and the rows of the next grid.
struct RegimeJob {
    settings: TwoParamSettings,
    done: Option<TwoParam>,
    next: Option<two_param::Refinement>,
}

/// The explorer's state and the results it keeps between redraws.
#[derive(Default)]
pub struct Explorer {
    state: PageState,
    diagram: Option<(BifurcationSettings, Diagram)>,
    walks: Vec<(String, Simulation)>,
    policy: Option<(RolloutResult, f64, Diagram)>,
    regime: Option<RegimeJob>,
}

impl Explorer {
    /// The current state.
    pub fn state(&self) -> &PageState {
        &self.state
    }

    /// Sets the state from a URL query; on error the state is unchanged.
    pub fn set_query(&mut self, query: &str) -> Result<String> {
        self.state = PageState::from_query(query)?;
        Ok(self.state.to_query())
    }

    /// Fig. 3 at the current alpha0 and drag (recomputed only when they change), the fixed points
    /// at the current gamma marked on it, and its special points and fixed points as JSON.
    pub fn diagram(&mut self) -> Result<(DiagramFigure, Value)> {
        let s = BifurcationSettings {
            map: self.state.map(),
            ..BifurcationSettings::fig3(self.state.alpha0, GAMMA_MAX)
        };
        if self.diagram.as_ref().is_none_or(|(k, _)| *k != s) {
            let d = bifurcation::run(&s).map_err(err)?;
            self.diagram = Some((s, d));
        }
        let d = &self.diagram.as_ref().expect("set above").1;
        let fp = self.fixed_points()?;
        let mut fig = DiagramFigure::new(d, V_MAX);
        fig.x_range = (0.0, GAMMA_MAX);
        fig.overlay = Some((
            format!("fixed points at γ = {}", self.state.gamma),
            fp.fixed_points
                .iter()
                .map(|f| (self.state.gamma, f.v))
                .collect(),
        ));
        let stable = fp
            .fixed_points
            .iter()
            .filter(|f| f.stability == Stability::Stable)
            .count();
        let info = json!({
            "special_points": d.special_points().iter().map(|s| json!({
                "kind": s.point.kind,
                "label": s.point.kind.label(),
                "period": s.point.period,
                "gamma": s.point.param,
                "v": s.point.v,
                "multiplier": s.point.multiplier,
            })).collect::<Vec<_>>(),
            "gamma": self.state.gamma,
            "fixed_points": fp.fixed_points,
            "stable": stable,
        });
        Ok((fig, info))
    }

    fn fixed_points(&self) -> Result<FixedPointResult> {
        fixed_points::run(&FixedPointSettings {
            map: self.state.map(),
            gamma: self.state.gamma,
            v_min: 0.0,
            v_max: V_MAX,
            ..FixedPointSettings::default()
        })
        .map_err(err)
    }

    /// The cobweb of the step map at the current parameters, from rest and the flying start.
    pub fn cobweb(&self) -> Result<CobwebFigure> {
        let fp = self.fixed_points()?;
        let run = |v0| benthic_tasks::iterate::run(&self.state.iterate(v0, 40)).map_err(err);
        let (rest, flying) = (run(0.0)?, run(self.state.v0)?);
        let flying_label = format!("flying start v0 = {}", self.state.v0);
        Ok(CobwebFigure::new(
            &fp,
            &[("from rest", &rest), (flying_label.as_str(), &flying)],
            V_MAX,
        ))
    }

    /// Runs the stance engine from the starts the state asks for; returns the duration of the
    /// longest walk (nondimensional time).
    pub fn start_walks(&mut self) -> Result<f64> {
        let (rest, flying) = ((0.0, "from rest"), (self.state.v0, "flying start"));
        let starts = match self.state.start {
            Start::Rest => vec![rest],
            Start::Flying => vec![flying],
            Start::Both => vec![rest, flying],
        };
        let mut walks = Vec::new();
        for (v0, label) in starts {
            let sim = simulate::run(&SimulateSettings {
                alpha0: self.state.alpha0,
                gamma: self.state.gamma,
                kappa: self.state.kappa,
                v0,
                steps: WALK_STEPS,
                ..SimulateSettings::default()
            })
            .map_err(err)?;
            walks.push((format!("{label}, v0 = {v0}"), sim));
        }
        self.walks = walks;
        Ok(self
            .walks
            .iter()
            .map(|(_, s)| end_time(s))
            .fold(0.0, f64::max))
    }

    /// How many walks there are.
    pub fn walk_count(&self) -> usize {
        self.walks.len()
    }

    /// The frame of walk `which` at time `t` (wrapped around its end), with its speed so far.
    pub fn walk_frame(&self, which: usize, t: f64, size: (u32, u32)) -> Result<WalkerFrame> {
        let (label, sim) = self.walks.get(which).ok_or("no such walk")?;
        let end = end_time(sim).max(1e-9);
        let t = t.rem_euclid(end);
        let idx = sim
            .samples
            .partition_point(|s| s.time <= t)
            .saturating_sub(1);
        let scene = WalkerScene::of_simulation(sim, idx, true);
        let step = sim
            .walker
            .stances
            .iter()
            .filter(|st| st.start.time <= t)
            .count();
        let speed = sim
            .walker
            .stances
            .get(step.saturating_sub(1))
            .map_or(0.0, |st| st.w_start.abs());
        Ok(WalkerFrame::following(
            scene,
            format!("{label}: step {step}, v = {speed:.3}"),
            size,
        ))
    }

    /// The basins in a narrow strip of torques around the current one, and the threshold speed.
    pub fn basins(&self) -> Result<(BasinsResultFigure, Value)> {
        let lo = (self.state.gamma - 0.02).max(0.0);
        let r = basins::run(&BasinsSettings {
            map: self.state.map(),
            gamma: self.state.gamma,
            gamma_range: [lo, lo + 0.04],
            v0_range: [0.0, V_MAX],
            grid: [5, 150],
            max_steps: 3000,
            ..BasinsSettings::default()
        })
        .map_err(err)?;
        let info = json!({
            "threshold": r.threshold,
            "convergence": r.convergence.iter().map(|(v0, end, steps)| json!({
                "v0": v0, "attractor": end, "steps": steps,
            })).collect::<Vec<_>>(),
        });
        Ok((BasinsResultFigure(r), info))
    }

    /// Starts the regime map of the (gamma, alpha0) plane at the current drag and sweep model
    /// (its seed line is the current alpha0, which `two_param::run` keeps within the plane).
    pub fn regime_start(&mut self) -> Result<()> {
        let settings = TwoParamSettings {
            alpha0: self.state.alpha0,
            kappa: self.state.kappa,
            sweep: self.state.sweep,
            grid: REGIME_GRIDS[0],
            ..TwoParamSettings::default()
        };
        settings.validate().map_err(err)?;
        if self.regime.as_ref().is_some_and(|j| {
            j.settings.kappa == settings.kappa && j.settings.sweep == settings.sweep
        }) {
            return Ok(());
        }
        self.regime = Some(RegimeJob {
            settings,
            done: None,
            next: None,
        });
        Ok(())
    }

    /// One unit of the regime map's work (the curves and the coarse grid, or one row of a finer
    /// grid); returns the fraction done (1 when finished).
    pub fn regime_work(&mut self) -> Result<f64> {
        let job = self
            .regime
            .as_mut()
            .ok_or("the regime map is not started")?;
        let Some(done) = &job.done else {
            job.done = Some(two_param::run(&job.settings).map_err(err)?);
            return Ok(progress(1.0));
        };
        let level = REGIME_GRIDS
            .iter()
            .position(|g| *g == [done.xs.len(), done.ys.len()])
            .unwrap_or(REGIME_GRIDS.len() - 1);
        if level + 1 >= REGIME_GRIDS.len() {
            return Ok(1.0);
        }
        let mut refinement = match job.next.take() {
            Some(r) => r,
            None => two_param::Refinement::new(&job.settings, done, REGIME_GRIDS[level + 1])
                .map_err(err)?,
        };
        let frac = (level + 1) as f64 + refinement.next_row();
        if refinement.is_finished() {
            job.done = Some(refinement.into_result().map_err(err)?);
        } else {
            job.next = Some(refinement);
        }
        Ok(progress(frac))
    }

    /// The finished regime map with the current (gamma, alpha0) marked, and its grid.
    pub fn regime_figure(&self) -> Option<(RegimeFigure, [usize; 2])> {
        let t = self.regime.as_ref()?.done.as_ref()?;
        Some((
            RegimeFigure::new(t).with_marker((self.state.gamma, self.state.alpha0)),
            [t.xs.len(), t.ys.len()],
        ))
    }

    /// Loads a `policy.json` written by `benthic train` and replays it greedily, as
    /// `benthic rollout --policy` does; returns its steps as that command's `--json` does.
    pub fn load_policy(&mut self, name: &str, text: &str) -> Result<Value> {
        let policy = rollout::parse_policy(name, text).map_err(err)?;
        let r = rollout::run(&RolloutSettings::Policy(policy)).map_err(err)?;
        let (alpha0, d) = rollout::episode_diagram(&r).map_err(err)?;
        let out = json!({
            "steps": r.rows,
            "total_reward": r.total_reward,
            "terminated": r.terminated,
            "truncated": r.truncated,
            "gait": r.gait.name(),
            "median_alpha0": alpha0,
        });
        self.policy = Some((r, alpha0, d));
        Ok(out)
    }

    /// The loaded policy's steps on the diagram at its median placement angle.
    pub fn policy_figure(&self) -> Option<DiagramFigure> {
        let (r, alpha0, d) = self.policy.as_ref()?;
        let mut fig = DiagramFigure::new(d, V_MAX);
        fig.title = format!("α₀ = {alpha0:.4} (median of the policy's episode)");
        fig.overlay = Some((
            format!("policy's steps ({}, {} steps)", r.gait.name(), r.rows.len()),
            r.rows.iter().map(|s| (s.gamma, s.v)).collect(),
        ));
        Some(fig)
    }
}

/// The basins figure owning its result.
pub struct BasinsResultFigure(pub benthic_tasks::basins::BasinResult);

impl BasinsResultFigure {
    /// The library's figure of the result.
    pub fn figure(&self) -> BasinFigure<'_> {
        BasinFigure { r: &self.0 }
    }
}

fn end_time(sim: &Simulation) -> f64 {
    sim.samples.last().map_or(0.0, |s| s.time)
}

/// The regime map's progress from the grids finished (a fraction for the one being refined).
fn progress(grids: f64) -> f64 {
    (grids / REGIME_GRIDS.len() as f64).min(1.0)
}

/// Draws `fig` on `canvas` at `size` pixels (the canvas is resized to it; CSS scales it).
fn draw<F: Figure>(canvas: web_sys::HtmlCanvasElement, fig: &F, size: (u32, u32)) -> Result<()> {
    use plotters::prelude::*;
    // Resizing reallocates the canvas: only when the size changes (not every animation frame).
    if (canvas.width(), canvas.height()) != size {
        canvas.set_width(size.0);
        canvas.set_height(size.1);
    }
    let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas)
        .ok_or("the element is not a 2D canvas")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| format!("{e:?}"))?;
    AtSize(fig, size).draw(&root).map_err(err)?;
    root.present().map_err(|e| format!("{e:?}"))
}

/// The explorer as the page sees it: every method takes or returns text (JSON) and draws on
/// canvases; errors are one-line strings.
#[wasm_bindgen]
pub struct Page {
    inner: Explorer,
}

#[wasm_bindgen]
impl Page {
    /// An explorer at the default state.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Page {
        Page {
            inner: Explorer::default(),
        }
    }

    /// Sets the state from a URL query; returns the full query of the state.
    pub fn set_query(&mut self, query: &str) -> Result<String> {
        self.inner.set_query(query)
    }

    /// The state as JSON (for the sliders).
    pub fn state_json(&self) -> String {
        serde_json::to_string(self.inner.state()).unwrap_or_default()
    }

    /// Draws Fig. 3 and returns its special points and fixed points as JSON.
    pub fn draw_diagram(&mut self, canvas: web_sys::HtmlCanvasElement) -> Result<String> {
        let (fig, info) = self.inner.diagram()?;
        draw(canvas, &fig, (900, 560))?;
        Ok(info.to_string())
    }

    /// Draws the cobweb.
    pub fn draw_cobweb(&self, canvas: web_sys::HtmlCanvasElement) -> Result<()> {
        draw(canvas, &self.inner.cobweb()?, (640, 560))
    }

    /// Runs the walks; returns the longest's duration.
    pub fn start_walks(&mut self) -> Result<f64> {
        self.inner.start_walks()
    }

    /// How many walks there are.
    pub fn walk_count(&self) -> usize {
        self.inner.walk_count()
    }

    /// Draws walk `which` at time `t`.
    pub fn draw_walk(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        which: usize,
        t: f64,
    ) -> Result<()> {
        let size = (420, 420);
        draw(canvas, &self.inner.walk_frame(which, t, size)?, size)
    }

    /// Draws the basins strip; returns the threshold and convergence as JSON.
    pub fn draw_basins(&self, canvas: web_sys::HtmlCanvasElement) -> Result<String> {
        let (fig, info) = self.inner.basins()?;
        draw(canvas, &fig.figure(), (900, 420))?;
        Ok(info.to_string())
    }

    /// Starts (or keeps, if its drag and sweep are unchanged) the regime map.
    pub fn regime_start(&mut self) -> Result<()> {
        self.inner.regime_start()
    }

    /// One unit of the regime map's work; returns the fraction done.
    pub fn regime_work(&mut self) -> Result<f64> {
        self.inner.regime_work()
    }

    /// Draws the regime map computed so far; returns its grid as "NX x NY" (empty if none yet).
    pub fn draw_regime(&self, canvas: web_sys::HtmlCanvasElement) -> Result<String> {
        match self.inner.regime_figure() {
            Some((fig, [nx, ny])) => {
                draw(canvas, &fig, (1000, 560))?;
                Ok(format!("{nx} x {ny}"))
            }
            None => Ok(String::new()),
        }
    }

    /// Loads and replays a policy; returns its steps as JSON.
    pub fn load_policy(&mut self, name: &str, text: &str) -> Result<String> {
        Ok(self.inner.load_policy(name, text)?.to_string())
    }

    /// Draws the policy's steps on its diagram.
    pub fn draw_policy(&self, canvas: web_sys::HtmlCanvasElement) -> Result<()> {
        match self.inner.policy_figure() {
            Some(fig) => draw(canvas, &fig, (900, 560)),
            None => Err("no policy loaded".into()),
        }
    }
}

impl Default for Page {
    fn default() -> Self {
        Page::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_figures::to_svg;

    fn special(info: &Value, kind: &str, period: u64) -> f64 {
        info["special_points"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["kind"] == kind && s["period"] == period)
            .unwrap()["gamma"]
            .as_f64()
            .unwrap()
    }

    #[test]
    fn the_diagram_has_fig3s_special_points_and_the_fixed_points_at_gamma() {
        let mut e = Explorer::default();
        e.set_query("alpha0=2.25&gamma=0.1").unwrap();
        let (fig, info) = e.diagram().unwrap();
        // docs/bifurcation.md: the same numbers as `benthic bifurcation --alpha0 2.25`.
        assert!((special(&info, "fold", 1) - 0.216029181063).abs() < 1e-9);
        assert!((special(&info, "period_doubling", 1) - 0.694863771282).abs() < 1e-9);
        // Slow (0.0430) and fast (1.6483) gaits below v = 3, and the unstable one between.
        assert_eq!(info["stable"], 2);
        assert_eq!(fig.overlay.as_ref().unwrap().1.len(), 3);
        assert!(to_svg(&fig).unwrap().starts_with("<svg"));
        // Past the fold only the fast gait is left.
        e.set_query("alpha0=2.25&gamma=0.3").unwrap();
        assert_eq!(e.diagram().unwrap().1["stable"], 1);
    }

    #[test]
    fn a_bad_state_is_refused_and_the_old_one_kept() {
        let mut e = Explorer::default();
        e.set_query("gamma=0.2").unwrap();
        assert!(e.set_query("gamma=-3").unwrap_err().contains("gamma"));
        assert_eq!(e.state().gamma, 0.2);
    }

    #[test]
    fn cobweb_walks_and_basins_are_drawn_from_the_tasks() {
        let mut e = Explorer::default();
        let cob = e.cobweb().unwrap();
        assert_eq!(cob.fixed.iter().filter(|f| f.1).count(), 2);
        // The flying start's cobweb ends on the fast gait, the one from rest on the slow one.
        let end = |k: usize| cob.paths[k].1.last().unwrap().0;
        assert!((end(0) - 0.042991078905).abs() < 1e-3, "{}", end(0));
        assert!((end(1) - 1.648269625020).abs() < 1e-3, "{}", end(1));
        let t = e.start_walks().unwrap();
        assert_eq!(e.walk_count(), 2);
        assert!(t > 10.0);
        let f = e.walk_frame(1, 0.6 * t, (300, 300)).unwrap();
        assert!(f.scene.feet.len() > 10);
        let (b, info) = e.basins().unwrap();
        let th = info["threshold"]["unstable"].as_f64().unwrap();
        assert!((th - 0.843942294773).abs() < 1e-6, "{th}");
        assert!(to_svg(&b.figure()).is_ok());
    }

    #[test]
    fn the_regime_map_refines_to_the_finest_grid() {
        let mut e = Explorer::default();
        e.regime_start().unwrap();
        assert!(e.regime_figure().is_none());
        let mut last = 0.0;
        let mut units = 0;
        while last < 1.0 {
            let p = e.regime_work().unwrap();
            assert!(p >= last);
            last = p;
            units += 1;
            if units == 1 {
                assert_eq!(e.regime_figure().unwrap().1, REGIME_GRIDS[0]);
            }
        }
        assert_eq!(units, 1 + REGIME_GRIDS[1][1] + REGIME_GRIDS[2][1]);
        assert_eq!(e.regime_figure().unwrap().1, REGIME_GRIDS[2]);
        // The refined rows are the cells `two_param::run` computes at that grid.
        let t = two_param::run(&TwoParamSettings {
            grid: REGIME_GRIDS[1],
            ..e.regime.as_ref().unwrap().settings.clone()
        })
        .unwrap();
        let mut again = Explorer::default();
        again.regime_start().unwrap();
        for _ in 0..=REGIME_GRIDS[1][1] {
            again.regime_work().unwrap();
        }
        let mine = &again.regime.as_ref().unwrap().done.as_ref().unwrap().cells;
        assert_eq!(mine, &t.cells);
    }

    #[test]
    fn a_policy_replays_as_the_rollout_task_does() {
        let text = include_str!("../../../fuzz/seeds/policy_json/policy.json");
        let mut e = Explorer::default();
        let out = e.load_policy("policy.json", text).unwrap();
        let direct = rollout::run(&RolloutSettings::Policy(
            rollout::parse_policy("p", text).unwrap(),
        ))
        .unwrap();
        assert_eq!(out["steps"], serde_json::to_value(&direct.rows).unwrap());
        assert!(e.policy_figure().is_some());
        let bad = e.load_policy("bad.json", "{\"env\": 3}").unwrap_err();
        assert!(bad.starts_with("invalid policy bad.json"), "{bad}");
    }
}
