//! Bifurcation diagrams under fluid drag for several drag coefficients (paper Fig. S2), and the
//! critical drag where bistability vanishes: the cusp where the two folds meet (docs/model.md
//! section 4). The cusp's `kappa_c` is the model's result; its `Cd` depends on the assumed body.

use crate::map::KAPPA_MAX;
use crate::{check_range, input, show, Progress, Result};
use benthic_analysis::critical::{critical_drag, Cusp};
use benthic_analysis::diagram::{bifurcation_diagram, Diagram, DiagramSettings};
use benthic_model::drag::{
    DragBody, SEAWATER_DENSITY, SKATE_FRONTAL_AREA, SKATE_LEG_LENGTH, SKATE_MASS,
};
use benthic_model::map::{ImpactRule, StepMap};
use benthic_model::stance::SweepModel;
use serde::{Deserialize, Serialize};

/// The drag values, the body that converts Cd to kappa, and the diagrams' ranges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DragSettings {
    /// Drag coefficients (converted to kappa with the body below).
    pub cd: Vec<f64>,
    /// Nondimensional drags kappa = rho Cd A L / (2 m), instead of `cd`.
    pub kappa: Option<Vec<f64>>,
    /// Fluid density rho (kg/m^3); default seawater.
    pub rho: f64,
    /// Frontal (reference) area A (m^2); default: a juvenile little skate, estimated.
    pub area: f64,
    /// Body mass m (kg); default: a juvenile little skate, estimated.
    pub mass: f64,
    /// Leg length L (m); default the skate's 1.15 cm (paper Methods).
    pub leg_length: f64,
    /// Foot placement angle alpha0 (rad).
    pub alpha0: f64,
    /// Swept angle under drag: `consistent` (default) or `velocity-only` (the paper's).
    pub sweep: SweepModel,
    /// Upper end of the gamma range of the diagrams.
    pub gamma_max: f64,
    /// Highest speed of the diagrams.
    pub v_max: f64,
}

impl Default for DragSettings {
    fn default() -> Self {
        DragSettings {
            cd: vec![0.0, 0.1, 0.5, 1.0],
            kappa: None,
            rho: SEAWATER_DENSITY,
            area: SKATE_FRONTAL_AREA,
            mass: SKATE_MASS,
            leg_length: SKATE_LEG_LENGTH,
            alpha0: 2.25,
            sweep: SweepModel::Consistent,
            gamma_max: 1.5,
            v_max: 3.0,
        }
    }
}

/// Fluid densities allowed (kg/m^3): a rarefied gas to far denser than mercury (seawater 1025).
pub const RHO_RANGE: (f64, f64) = (1e-3, 1e5);
/// Frontal areas allowed (m^2): a micrometre-sized body to a 100 m^2 one (the skate 4e-4).
pub const AREA_RANGE: (f64, f64) = (1e-12, 1e2);
/// Body masses allowed (kg): a microgram to 100 t (the skate 0.012).
pub const MASS_RANGE: (f64, f64) = (1e-9, 1e5);
/// Leg lengths allowed (m): a micrometre to 100 m (the skate 0.0115).
pub const LEG_LENGTH_RANGE: (f64, f64) = (1e-6, 1e2);
/// Drag coefficients allowed, given or derived from a kappa.
pub const CD_RANGE: (f64, f64) = (0.0, 1e4);
/// The body's `kappa / Cd = rho A L / (2 m)` allowed (the skate's about 0.2): outside it, any
/// kappa of the model corresponds to an absurd Cd, or any Cd to an absurd kappa.
pub const KAPPA_PER_CD_RANGE: (f64, f64) = (1e-6, 1e4);

/// Checks one physical value; the message names it, its range and its unit, in short numbers.
fn check_physical(name: &str, value: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(input(format!(
            "invalid {name} = {}: expected a finite number in [{}, {}] ({unit})",
            show(value),
            show(lo),
            show(hi)
        )))
    }
}

/// A body from its five physical values, each held to its range as [`DragSettings::body`]
/// holds them (Python's `DragBody(...)`): a density of 1e300 gave an infinite kappa.
pub fn checked_body(rho: f64, cd: f64, area: f64, mass: f64, leg_length: f64) -> Result<DragBody> {
    let s = DragSettings {
        rho,
        area,
        mass,
        leg_length,
        ..DragSettings::default()
    };
    let body = s.body()?;
    check_physical("cd", cd, CD_RANGE, "dimensionless")?;
    Ok(body.with_cd(cd))
}

/// The speeds a drag force is asked at (m/s), either way: beyond any swimmer's, and the force
/// stays finite at every body [`checked_body`] allows.
pub const FORCE_SPEED_MAX: f64 = 1e4;

/// The drag force (N) of `body` at `speed` (m/s), `speed` held to [`FORCE_SPEED_MAX`].
pub fn drag_force(body: &DragBody, speed: f64) -> Result<f64> {
    check_physical("speed", speed, (-FORCE_SPEED_MAX, FORCE_SPEED_MAX), "m/s")?;
    Ok(body.force(speed))
}

impl DragSettings {
    /// The validated body: each of rho, area, mass and leg length in its range, and the
    /// `kappa / Cd` they imply in [`KAPPA_PER_CD_RANGE`].
    pub fn body(&self) -> Result<DragBody> {
        check_physical("rho", self.rho, RHO_RANGE, "kg/m^3")?;
        check_physical("area", self.area, AREA_RANGE, "m^2")?;
        check_physical("mass", self.mass, MASS_RANGE, "kg")?;
        check_physical("leg_length", self.leg_length, LEG_LENGTH_RANGE, "m")?;
        let body = DragBody::new(self.rho, 0.0, self.area, self.mass, self.leg_length)?;
        let per_cd = body.kappa_per_cd();
        let (lo, hi) = KAPPA_PER_CD_RANGE;
        if !(per_cd.is_finite() && (lo..=hi).contains(&per_cd)) {
            return Err(input(format!(
                "invalid body rho = {}, area = {}, mass = {}, leg-length = {}: its kappa/Cd = rho A L / (2 m) = {}: expected a finite number in [{}, {}]",
                show(self.rho),
                show(self.area),
                show(self.mass),
                show(self.leg_length),
                show(per_cd),
                show(lo),
                show(hi)
            )));
        }
        Ok(body)
    }

    /// Checks every field and returns the `(Cd, kappa)` pairs, each checked as the user gave it.
    pub fn validate(&self) -> Result<Vec<(f64, f64)>> {
        let body = self.body()?;
        check_range("alpha0", self.alpha0, 1e-6, std::f64::consts::PI - 1e-6)?;
        check_range("gamma_max", self.gamma_max, 1e-3, crate::map::GAMMA_MAX)?;
        check_range("v_max", self.v_max, 0.1, 100.0)?;
        let pairs: Vec<(f64, f64)> = match &self.kappa {
            Some(ks) => ks
                .iter()
                .map(|&k| {
                    check_range("kappa", k, 0.0, KAPPA_MAX)?;
                    let cd = body.cd_for_kappa(k);
                    check_derived_cd(&format!("kappa = {}", show(k)), cd)?;
                    Ok((cd, k))
                })
                .collect::<Result<_>>()?,
            None => self
                .cd
                .iter()
                .map(|&cd| {
                    check_physical("cd", cd, CD_RANGE, "dimensionless")?;
                    let k = body.with_cd(cd).kappa();
                    check_range("kappa (from cd)", k, 0.0, KAPPA_MAX)?;
                    Ok((cd, k))
                })
                .collect::<Result<_>>()?,
        };
        if pairs.is_empty() || pairs.len() > 12 {
            return Err(input(format!(
                "invalid drag list of {} values: expected 1 to 12 values",
                pairs.len()
            )));
        }
        // A value listed twice drew the same diagram twice over itself (the robot's gammas are
        // refused the same way).
        let name = if self.kappa.is_some() { "kappa" } else { "cd" };
        if let Some(i) = (1..pairs.len()).find(|&i| pairs[..i].iter().any(|p| p == &pairs[i])) {
            let v = if self.kappa.is_some() {
                pairs[i].1
            } else {
                pairs[i].0
            };
            return Err(input(format!(
                "invalid {name} = {}: expected each value once (it is listed twice)",
                show(v)
            )));
        }
        Ok(pairs)
    }
}

/// Checks a Cd derived from `what` (a kappa, the cusp's kappa_c) for the body.
fn check_derived_cd(what: &str, cd: f64) -> Result<f64> {
    let (lo, hi) = CD_RANGE;
    if cd.is_finite() && cd >= lo && cd <= hi {
        Ok(cd)
    } else {
        Err(input(format!(
            "invalid {what} for this body: it gives Cd = {}: expected a Cd in [{}, {}] (change the kappa or the body's rho, area, mass, leg-length)",
            show(cd),
            show(lo),
            show(hi)
        )))
    }
}

/// One drag value's diagram.
pub struct DragCase {
    /// Drag coefficient (for the body given).
    pub cd: f64,
    /// Nondimensional drag.
    pub kappa: f64,
    /// The diagram.
    pub diagram: Diagram,
}

/// The critical drag of both swept-angle models, the chosen one first.
#[derive(Debug, Clone)]
pub struct CriticalDrag {
    /// Placement angle.
    pub alpha0: f64,
    /// The body used for `Cd`.
    pub body: DragBody,
    /// The chosen swept-angle model and its cusp.
    pub chosen: (SweepModel, Cusp),
    /// Every swept-angle model and its cusp.
    pub by_sweep: Vec<(SweepModel, Cusp)>,
}

/// The diagrams of every drag value and the critical drag.
pub struct DragResult {
    /// The settings' sweep model.
    pub sweep: SweepModel,
    /// Upper end of the gamma range drawn.
    pub gamma_max: f64,
    /// Highest speed drawn.
    pub v_max: f64,
    /// One diagram per drag value.
    pub cases: Vec<DragCase>,
    /// The cusp.
    pub critical: CriticalDrag,
}

/// Locates the cusp (Newton on F = F_v = F_vv = 0) for both swept-angle models.
pub fn critical(s: &DragSettings) -> Result<CriticalDrag> {
    // The cusp is found, not swept: the diagrams' drags and ranges do not apply, and a value
    // given for one would be silently ignored.
    let d = DragSettings::default();
    for (name, given) in [
        ("cd", s.cd != d.cd),
        ("kappa", s.kappa.is_some()),
        ("gamma_max", s.gamma_max != d.gamma_max),
        ("v_max", s.v_max != d.v_max),
    ] {
        if given {
            return Err(input(format!(
                "{name} is not a setting of the critical drag: it applies to the diagrams only (the cusp is located, not swept); leave it out"
            )));
        }
    }
    cusps(s)
}

/// [`critical`] beside the diagrams of [`run`], which take every setting.
fn cusps(s: &DragSettings) -> Result<CriticalDrag> {
    let body = s.body()?;
    check_range("alpha0", s.alpha0, 1e-6, std::f64::consts::PI - 1e-6)?;
    let mut by_sweep = Vec::new();
    for &m in SweepModel::ALL {
        let map = StepMap::new(s.alpha0, 0.0, 0.0, m, ImpactRule::Magnitude)?;
        by_sweep.push((m, critical_drag(&map)?));
    }
    let chosen = by_sweep
        .iter()
        .find(|(m, _)| *m == s.sweep)
        .cloned()
        .ok_or_else(|| input(format!("invalid sweep = {}", s.sweep)))?;
    for (m, cusp) in &by_sweep {
        check_derived_cd(
            &format!("critical kappa_c = {} ({m} sweep)", show(cusp.kappa)),
            body.cd_for_kappa(cusp.kappa),
        )?;
    }
    Ok(CriticalDrag {
        alpha0: s.alpha0,
        body,
        chosen,
        by_sweep,
    })
}

/// Fig. S2: the diagrams and the critical drag, with no progress reports.
pub fn run(s: &DragSettings) -> Result<DragResult> {
    run_with(s, &crate::Silent)
}

/// Fig. S2, reporting one unit of progress per diagram.
pub fn run_with(s: &DragSettings, progress: &dyn Progress) -> Result<DragResult> {
    let pairs = s.validate()?;
    let critical = cusps(s)?;
    let mut cases = Vec::new();
    let n = pairs.len() as u64;
    for (i, (cd, kappa)) in pairs.into_iter().enumerate() {
        progress.update(i as u64, n, &format!("diagram at kappa = {kappa:.4}"));
        crate::stop_point("drag diagrams")?;
        let map = StepMap::new(s.alpha0, 0.0, kappa, s.sweep, ImpactRule::Magnitude)?;
        let diagram = bifurcation_diagram(&map, &DiagramSettings::gamma(s.gamma_max, s.v_max))?;
        cases.push(DragCase { cd, kappa, diagram });
    }
    progress.update(n, n, "done");
    Ok(DragResult {
        sweep: s.sweep,
        gamma_max: s.gamma_max,
        v_max: s.v_max,
        cases,
        critical,
    })
}
