//! `benthic drag`: bifurcation diagrams with fluid drag for several drag coefficients (paper
//! supplementary Fig. S2), the Cd <-> kappa conversion, and the critical drag where bistability
//! vanishes (`--critical`).

use crate::output::{print_json, report, Bar};
use anyhow::Result;
use benthic_model::show;
use benthic_model::stance::SweepModel;
use benthic_report::drag::{case_row, critical_json, PAPER_CRITICAL_CD};
use benthic_tasks::drag::{self as task, DragSettings};
use serde_json::json;
use std::path::PathBuf;
use std::sync::OnceLock;

/// Bifurcation diagrams with fluid drag (Fig. S2) and the critical drag of the cusp.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic drag --cd 0,0.1,0.5,1.0 --out out/drag\n  benthic drag --kappa 0,0.05,0.2 --sweep velocity-only\n  benthic drag --critical --json\n  benthic drag --critical --mass 0.02 --area 5e-4 --json"
)]
pub struct Args {
    /// Drag coefficients, comma separated (converted to kappa with the body below).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = default_cd(),
        conflicts_with = "kappa"
    )]
    pub cd: Vec<f64>,
    /// Nondimensional drags kappa = rho Cd A L / (2 m), comma separated (instead of --cd).
    #[arg(long, value_delimiter = ',')]
    pub kappa: Option<Vec<f64>>,
    /// Fluid density rho (kg/m^3); default seawater.
    #[arg(long, default_value_t = DragSettings::default().rho)]
    pub rho: f64,
    /// Frontal (reference) area A (m^2); default: a juvenile little skate, estimated.
    #[arg(long, default_value_t = DragSettings::default().area)]
    pub area: f64,
    /// Body mass m (kg); default: a juvenile little skate, estimated.
    #[arg(long, default_value_t = DragSettings::default().mass)]
    pub mass: f64,
    /// Leg length L (m); default the skate's 1.15 cm (paper Methods).
    #[arg(long, default_value_t = DragSettings::default().leg_length)]
    pub leg_length: f64,
    /// Foot placement angle alpha0 (rad).
    #[arg(long, default_value_t = DragSettings::default().alpha0)]
    pub alpha0: f64,
    /// Swept angle under drag: consistent (default) or velocity-only (the paper's).
    #[arg(long, default_value_t = DragSettings::default().sweep)]
    pub sweep: SweepModel,
    /// Upper end of the gamma range of the diagrams.
    #[arg(long, default_value_t = DragSettings::default().gamma_max)]
    pub gamma_max: f64,
    /// Highest speed of the diagrams.
    #[arg(long, default_value_t = DragSettings::default().v_max)]
    pub v_max: f64,
    /// Only locate the critical drag (the cusp) and print it (the diagrams' drags and ranges do
    /// not apply, and giving them is refused).
    #[arg(long, conflicts_with_all = ["cd", "kappa", "gamma_max", "v_max"])]
    pub critical: bool,
    /// Output folder.
    #[arg(long, default_value = "out/drag")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The library's drag coefficients, as `--cd` takes them.
fn default_cd() -> &'static str {
    static CD: OnceLock<String> = OnceLock::new();
    super::comma_list(&CD, || DragSettings::default().cd)
}

impl TryFrom<&Args> for DragSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = DragSettings {
            cd: a.cd.clone(),
            kappa: a.kappa.clone(),
            rho: a.rho,
            area: a.area,
            mass: a.mass,
            leg_length: a.leg_length,
            alpha0: a.alpha0,
            sweep: a.sweep,
            gamma_max: a.gamma_max,
            v_max: a.v_max,
        };
        s.validate()?;
        Ok(s)
    }
}

/// A derived number to 6 decimals where that shows it (as before), else in the short form: a tiny
/// or huge `kappa/Cd` is not printed as `0.000000` or 300 digits.
fn show6(x: f64) -> String {
    if x.is_finite() && (1e-4..1e6).contains(&x.abs()) {
        format!("{x:.6}")
    } else {
        show(x)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let s = DragSettings::try_from(a)?;
    if a.critical {
        let c = task::critical(&s)?;
        super::output_folder(&a.out)?;
        let w = benthic_report::drag::write_critical(&c, &a.out)?;
        if a.json {
            return print_json(&critical_json(&c));
        }
        let (sweep, k) = &c.chosen;
        let body = &c.body;
        crate::outln!(
            "critical drag ({sweep} sweep, alpha0 = {}): kappa_c = {:.12}  (cusp at gamma = {:.10}, v = {:.10})",
            show(a.alpha0), k.kappa, k.gamma, k.v
        );
        crate::outln!(
            "for the body rho = {} kg/m^3, A = {} m^2, m = {} kg, L = {} m (kappa/Cd = {}): Cd_c = {} (paper: ~{PAPER_CRITICAL_CD})",
            show(body.fluid_density), show(body.frontal_area), show(body.mass), show(body.leg_length),
            show6(body.kappa_per_cd()), show6(body.cd_for_kappa(k.kappa))
        );
        report(&w);
        return Ok(());
    }
    let r = task::run_with(&s, &Bar::new("drag"))?;
    super::output_folder(&a.out)?;
    let w = benthic_report::drag::write_outputs(&r, &a.out)?;
    if a.json {
        let mut v = benthic_report::drag::summary_json(&r);
        v["files"] = json!(w);
        return print_json(&v);
    }
    let body = &r.critical.body;
    crate::outln!("body: kappa = {} x Cd", show6(body.kappa_per_cd()));
    crate::outln!(
        "{:>8} {:>10} {:>14} {:>14} {:>14}",
        "Cd",
        "kappa",
        "upper fold",
        "lower fold",
        "PD"
    );
    let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.8}"));
    for c in &r.cases {
        let row = case_row(c);
        crate::outln!(
            "{:>8.4} {:>10.6} {:>14} {:>14} {:>14}",
            row.cd,
            row.kappa,
            f(row.upper_fold_gamma),
            f(row.lower_fold_gamma),
            f(row.period_doubling_gamma)
        );
    }
    let (sweep, k) = &r.critical.chosen;
    crate::outln!(
        "critical drag ({sweep}): kappa_c = {:.12}, Cd_c = {:.6} for this body (paper ~{PAPER_CRITICAL_CD})",
        k.kappa,
        body.cd_for_kappa(k.kappa)
    );
    report(&w);
    Ok(())
}
