//! Fold (SN) and period-doubling (PD) curves in the (gamma, alpha0) or (gamma, kappa) plane with
//! their cusps, and a regime map (stable fixed points, attractor period) underneath.

use crate::{check_count, check_interval, check_range, input, Progress, Result};
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::diagram::{bifurcation_diagram, DiagramSettings};
use benthic_analysis::grid::linspace;
use benthic_analysis::orbit::Parameter;
use benthic_analysis::regime::{regime_map, RegimeCell, RegimeSettings};
use benthic_analysis::two_param::{trace_curve, Curve, CurveKind, CurveProblem, CurveSettings};
use benthic_model::map::{ImpactRule, StepMap};
use benthic_model::stance::SweepModel;
use serde::{Deserialize, Serialize};

benthic_model::named_enum! {
    /// The parameter plane.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum Plane: "plane" {
        /// Torque and placement angle.
        GammaAlpha0 = "gamma-alpha0",
        /// Torque and drag.
        GammaKappa = "gamma-kappa",
    }
}

impl Plane {
    /// The second parameter of the plane.
    pub fn second(self) -> Parameter {
        match self {
            Plane::GammaAlpha0 => Parameter::Alpha0,
            Plane::GammaKappa => Parameter::Kappa,
        }
    }
}

/// The plane, its ranges and the regime grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TwoParamSettings {
    /// Parameter plane: `gamma-alpha0` or `gamma-kappa`.
    pub plane: Plane,
    /// Placement angle alpha0 (rad): fixed in gamma-kappa, the seed line in gamma-alpha0.
    pub alpha0: f64,
    /// Drag kappa: fixed in gamma-alpha0, the seed line in gamma-kappa.
    pub kappa: f64,
    /// Swept angle under drag.
    pub sweep: SweepModel,
    /// Torque range.
    pub gamma_range: [f64; 2],
    /// Range of the second parameter (default `[1.8, 2.7]` for alpha0, `[0, 0.4]` for kappa).
    pub range: Option<[f64; 2]>,
    /// Regime-map grid: columns (gamma) and rows (second parameter).
    pub grid: [usize; 2],
    /// Initial speed of the attractor run in each cell (0: from rest).
    pub v0: f64,
    /// Highest speed searched for fixed points and followed on curves.
    pub v_max: f64,
    /// Highest period of the period-doubling curves (PD of period 1, 2, ... up to half of it).
    pub max_period: usize,
}

impl Default for TwoParamSettings {
    fn default() -> Self {
        TwoParamSettings {
            plane: Plane::GammaAlpha0,
            alpha0: 2.25,
            kappa: 0.0,
            sweep: SweepModel::Consistent,
            gamma_range: [0.0, 1.5],
            range: None,
            grid: [400, 300],
            v0: 0.0,
            v_max: 3.0,
            max_period: 4,
        }
    }
}

impl TwoParamSettings {
    /// The range of the second parameter.
    pub fn second_range(&self) -> [f64; 2] {
        self.range.unwrap_or(match self.plane {
            Plane::GammaAlpha0 => [1.8, 2.7],
            Plane::GammaKappa => [0.0, 0.4],
        })
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        let a = self;
        benthic_model::params::validate_alpha0(a.alpha0)?;
        check_range("kappa", a.kappa, 0.0, crate::map::KAPPA_MAX)?;
        check_interval(
            "gamma_range",
            a.gamma_range,
            0.0,
            crate::map::GAMMA_MAX,
            1e-6,
        )?;
        let r = a.second_range();
        match a.plane {
            Plane::GammaAlpha0 => {
                let pi = std::f64::consts::PI;
                check_interval("range", r, 1e-6, pi - 1e-6, 1e-6)?;
            }
            Plane::GammaKappa => {
                check_interval("range", r, 0.0, crate::map::KAPPA_MAX, 1e-6)?;
            }
        }
        check_count("grid NX", a.grid[0], 2, 4000)?;
        check_count("grid NY", a.grid[1], 2, 4000)?;
        if a.max_period == 0 || !a.max_period.is_power_of_two() || a.max_period > 16 {
            return Err(input(format!(
                "invalid max_period = {}: expected 1, 2, 4, 8 or 16",
                a.max_period
            )));
        }
        check_range("v0", a.v0, 0.0, 1e3)?;
        check_range("v_max", a.v_max, 0.1, 100.0)?;
        Ok(())
    }
}

/// Everything the subcommand computes.
pub struct TwoParam {
    /// The base map.
    pub map: StepMap,
    /// The second parameter.
    pub second: Parameter,
    /// Curves.
    pub curves: Vec<Curve>,
    /// Regime grid axes.
    pub xs: Vec<f64>,
    /// Rows.
    pub ys: Vec<f64>,
    /// Cells, row-major.
    pub cells: Vec<RegimeCell>,
}

/// Traces every fold and period-doubling curve met on a few seed lines of the second parameter.
pub fn curves(
    map: &StepMap,
    second: Parameter,
    gamma_range: (f64, f64),
    b_range: (f64, f64),
    v_max: f64,
    max_period: usize,
) -> Result<Vec<Curve>> {
    let mut out: Vec<Curve> = Vec::new();
    let base_b = second.get(map);
    let mut seeds = vec![base_b];
    seeds.extend(linspace(b_range.0, b_range.1, 6));
    seeds.sort_by(f64::total_cmp);
    seeds.dedup();
    let settings = CurveSettings {
        a_range: gamma_range,
        b_range,
        v_range: (0.0, v_max),
        ..Default::default()
    };
    for b in seeds {
        if b < b_range.0 || b > b_range.1 {
            continue;
        }
        let m = second.set(map, b);
        let mut ds = DiagramSettings::gamma(gamma_range.1, v_max);
        ds.continuation.p_min = gamma_range.0;
        ds.max_period = max_period;
        let d = match bifurcation_diagram(&m.with_gamma(gamma_range.0), &ds) {
            Ok(d) => d,
            Err(_) => continue,
        };
        for sp in d.special_points() {
            let p = &sp.point;
            let kind = match p.kind {
                SpecialKind::Fold | SpecialKind::ZeroCostFold => CurveKind::Fold,
                SpecialKind::PeriodDoubling => CurveKind::PeriodDoubling,
                _ => continue,
            };
            if kind == CurveKind::PeriodDoubling && 2 * p.period > max_period {
                continue;
            }
            let problem = CurveProblem {
                map: m,
                params: [Parameter::Gamma, second],
                period: p.period,
                kind,
            };
            // Already traced: a curve of the same kind crosses this seed line at this point.
            let seen = out.iter().any(|c| {
                c.kind == kind
                    && c.period == p.period
                    && c.crossings(&problem, b).iter().any(|q| {
                        (q.a - p.param).abs() < 1e-7
                            && q.orbit.iter().any(|&v| (v - p.v).abs() < 1e-5)
                    })
            });
            if seen {
                continue;
            }
            let mut z0 = p.orbit.clone();
            z0.push(p.param);
            z0.push(b);
            if let Some(c) = trace_curve(&problem, &z0, &settings) {
                if c.points.len() > 1 {
                    out.push(c);
                }
            }
        }
    }
    Ok(out)
}

/// Curves and the regime map, with no progress reports.
pub fn run(a: &TwoParamSettings) -> Result<TwoParam> {
    run_with(a, &crate::Silent)
}

/// Curves and the regime map, reporting progress (2 stages).
pub fn run_with(a: &TwoParamSettings, progress: &dyn Progress) -> Result<TwoParam> {
    a.validate()?;
    let second = a.plane.second();
    let r = a.second_range();
    let map = StepMap::new(
        a.alpha0,
        a.gamma_range[0],
        a.kappa,
        a.sweep,
        ImpactRule::Magnitude,
    )?;
    let base = match a.plane {
        // The seed line must lie in the range.
        Plane::GammaAlpha0 => map.with_alpha0(a.alpha0.clamp(r[0], r[1])),
        Plane::GammaKappa => map.with_kappa(a.kappa.clamp(r[0], r[1])),
    };
    progress.update(0, 2, "continuing fold and period-doubling curves");
    let curves = curves(
        &base,
        second,
        (a.gamma_range[0], a.gamma_range[1]),
        (r[0], r[1]),
        a.v_max,
        a.max_period,
    )?;
    progress.update(1, 2, "regime map");
    let (xs, ys) = grid_axes(a, a.grid);
    let cells = regime_map(
        &base,
        Parameter::Gamma,
        &xs,
        second,
        &ys,
        &regime_settings(a),
    );
    crate::stop_point("regime map")?;
    progress.update(2, 2, "done");
    Ok(TwoParam {
        map: base,
        second,
        curves,
        xs,
        ys,
        cells,
    })
}

/// The regime grid's axes: gamma across, the second parameter down.
fn grid_axes(a: &TwoParamSettings, [nx, ny]: [usize; 2]) -> (Vec<f64>, Vec<f64>) {
    let r = a.second_range();
    (
        linspace(a.gamma_range[0], a.gamma_range[1], nx),
        linspace(r[0], r[1], ny),
    )
}

/// How each regime cell is computed.
fn regime_settings(a: &TwoParamSettings) -> RegimeSettings {
    RegimeSettings {
        v_range: (0.0, a.v_max),
        v0: a.v0,
        ..Default::default()
    }
}

/// A result's regime map recomputed on another grid one row at a time, its curves kept: what an
/// interactive front end shows while it refines (the browser explorer). Its cells are those
/// [`run`] computes for that grid, bit for bit.
pub struct Refinement {
    settings: TwoParamSettings,
    next: TwoParam,
}

impl Refinement {
    /// Starts recomputing `done`'s regime map (made by [`run`] with `settings`) on `grid`.
    pub fn new(settings: &TwoParamSettings, done: &TwoParam, grid: [usize; 2]) -> Result<Self> {
        let settings = TwoParamSettings {
            grid,
            ..settings.clone()
        };
        settings.validate()?;
        let (xs, ys) = grid_axes(&settings, grid);
        Ok(Refinement {
            next: TwoParam {
                map: done.map,
                second: done.second,
                curves: done.curves.clone(),
                cells: Vec::with_capacity(xs.len() * ys.len()),
                xs,
                ys,
            },
            settings,
        })
    }

    /// Computes the next row of cells; returns the fraction of the rows done (1 when finished).
    pub fn next_row(&mut self) -> f64 {
        let n = self.next.xs.len();
        let row = self.next.cells.len() / n;
        if let Some(&y) = self.next.ys.get(row) {
            let t = &mut self.next;
            t.cells.extend(regime_map(
                &t.map,
                Parameter::Gamma,
                &t.xs,
                t.second,
                &[y],
                &regime_settings(&self.settings),
            ));
        }
        self.fraction()
    }

    /// The fraction of the rows done.
    pub fn fraction(&self) -> f64 {
        self.next.cells.len() as f64 / (self.next.xs.len() * self.next.ys.len()) as f64
    }

    /// Whether every row is done.
    pub fn is_finished(&self) -> bool {
        self.next.cells.len() == self.next.xs.len() * self.next.ys.len()
    }

    /// The refined result; an error if a row is not done yet.
    pub fn into_result(self) -> Result<TwoParam> {
        if self.is_finished() {
            Ok(self.next)
        } else {
            Err(crate::TaskError::Failed(format!(
                "the refinement has {} of {} rows",
                self.next.cells.len() / self.next.xs.len(),
                self.next.ys.len()
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A coarse result refined row by row has the cells `run` computes on the finer grid.
    #[test]
    fn a_refinement_gives_the_cells_of_a_direct_run() {
        let coarse = TwoParamSettings {
            grid: [4, 3],
            ..TwoParamSettings::default()
        };
        let done = run(&coarse).unwrap();
        let mut r = Refinement::new(&coarse, &done, [7, 5]).unwrap();
        r.next_row();
        let e = Refinement::new(&coarse, &done, [7, 5])
            .unwrap()
            .into_result();
        assert!(e.err().unwrap().to_string().contains("0 of 5 rows"));
        let mut fractions = vec![r.fraction()];
        while !r.is_finished() {
            fractions.push(r.next_row());
        }
        let refined = r.into_result().unwrap();
        assert_eq!(fractions, vec![0.2, 0.4, 0.6, 0.8, 1.0]);
        let direct = run(&TwoParamSettings {
            grid: [7, 5],
            ..coarse.clone()
        })
        .unwrap();
        assert_eq!(refined.xs, direct.xs);
        assert_eq!(refined.ys, direct.ys);
        assert_eq!(refined.cells, direct.cells);
        assert_eq!(refined.curves.len(), direct.curves.len());
        // A grid out of range is refused by name.
        let e = Refinement::new(&coarse, &done, [1, 5]).err().unwrap();
        assert!(e.to_string().contains("grid NX"), "{e}");
    }

    #[test]
    fn plane_names_round_trip() {
        benthic_model::assert_names_round_trip!(super::Plane, "plane");
    }
}
