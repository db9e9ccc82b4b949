//! `benthic kinematics`: tracked pelvis, mouth and leg tips (Kinovea, DeepLabCut or plain CSV) to
//! Table 1 and Fig. 1C-D of the paper, and the synthetic test dataset.

use crate::output::{print_json, report};
use anyhow::Result;
use benthic_io::{write_text, Written};
use benthic_kinematics::synth;
use benthic_kinematics::track::{Format, LengthUnit, TimeUnit, View};
use benthic_report::kinematics::{individual_json, table_markdown};
use benthic_tasks::kinematics::{self as task, KinematicsSettings, YAxis};
use std::path::PathBuf;
use std::sync::OnceLock;

/// Reduces tracked points of walking animals to Table 1 (mean and sd per individual) and Fig. 1C-D.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic kinematics data/synthetic/skate1_plain.csv data/synthetic/skate2_plain.csv data/synthetic/skate3_plain.csv --out out/kinematics\n  benthic kinematics data/synthetic/skate1_dlc.csv --px-per-cm 40 --fps 27.5 --json\n  benthic kinematics my_skate.csv --format kinovea --units cm --parts hip,snout,lfin,rfin --view ventral\n  benthic kinematics maDLC.csv --individual skate2 --px-per-cm 40 --fps 30\n  benthic kinematics sleap_analysis.csv --track track_0 --px-per-cm 40 --fps 30\n  benthic kinematics --synth data/synthetic   (regenerate the synthetic dataset)"
)]
pub struct Args {
    /// Tracked files, one individual each.
    pub files: Vec<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/kinematics")]
    pub out: PathBuf,
    /// Print the per-individual results as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// File format (auto: detect from the header).
    #[arg(long, value_enum, default_value_t = FormatArg::of(KinematicsSettings::default().format))]
    pub format: FormatArg,
    /// Pixels per centimetre (files in pixels that do not carry it: DeepLabCut, Kinovea uncalibrated).
    #[arg(long)]
    pub px_per_cm: Option<f64>,
    /// Frames per second (files that number frames instead of giving times: DeepLabCut).
    #[arg(long)]
    pub fps: Option<f64>,
    /// Leg length L (cm) for nondimensional lengths [default: the file's, else 1.15].
    #[arg(long)]
    pub leg_length_cm: Option<f64>,
    /// Leg-switching frequency omega (Hz) for nondimensional time [default: the file's, else 1.1].
    #[arg(long)]
    pub frequency_hz: Option<f64>,
    /// Body-part names: pelvis, mouth, left leg tip, right leg tip.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = default_parts()
    )]
    pub parts: Vec<String>,
    /// LOESS span for the pelvis: a fraction of the points (< 1) or a number of points.
    #[arg(long, default_value_t = KinematicsSettings::default().span)]
    pub span: f64,
    /// Steady steps in the statistics.
    #[arg(long, default_value_t = KinematicsSettings::default().steps)]
    pub steps: usize,
    /// Longest run of missing frames that is interpolated.
    #[arg(long, default_value_t = KinematicsSettings::default().max_gap)]
    pub max_gap: usize,
    /// DeepLabCut likelihood below which a point is missing (a likelihood of 0 always is).
    #[arg(long, default_value_t = KinematicsSettings::default().pcutoff)]
    pub pcutoff: f64,
    /// The animal of a multi-animal file: DeepLabCut's individual or SLEAP's track (--track).
    #[arg(long, visible_alias = "track", value_name = "NAME")]
    pub individual: Option<String>,
    /// Unit of a time column whose header does not say (Kinovea's time format) [default: s or ms from the frame interval].
    #[arg(long, value_enum)]
    pub time_unit: Option<TimeUnitArg>,
    /// Coordinate units of files whose header does not say (Kinovea's exports).
    #[arg(long, value_enum)]
    pub units: Option<UnitsArg>,
    /// Direction of the y axis in the file (auto: DeepLabCut down, others up or as the file says).
    #[arg(long, value_enum, default_value_t = YAxisArg::of(KinematicsSettings::default().y_axis))]
    pub y_axis: YAxisArg,
    /// Camera view (a ventral view is mirrored).
    #[arg(long, value_enum, default_value_t = ViewArg::of(KinematicsSettings::default().view))]
    pub view: ViewArg,
    /// A leg tip is on the ground while its speed is below this fraction of the median pelvis speed.
    #[arg(long, default_value_t = KinematicsSettings::default().stance_threshold)]
    pub stance_threshold: f64,
    /// Per-step speeds within this fraction of the final speed count as steady.
    #[arg(long, default_value_t = KinematicsSettings::default().steady_tolerance)]
    pub steady_tolerance: f64,
    /// Write the synthetic dataset (plain, DeepLabCut and Kinovea CSV, and truth.json) to DIR and
    /// exit; it takes no other option (they would be ignored).
    #[arg(long, value_name = "DIR", exclusive = true)]
    pub synth: Option<PathBuf>,
}

/// `--format` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum FormatArg {
    /// Detect from the header.
    Auto,
    /// Kinovea's CSV trajectory export.
    Kinovea,
    /// Kinovea's text (gnuplot) trajectory export.
    KinoveaTxt,
    /// DeepLabCut's CSV (single- or multi-animal).
    Dlc,
    /// SLEAP's analysis CSV.
    Sleap,
    /// The plain CSV (see the crate docs).
    Plain,
}

/// `--time-unit` values (Kinovea's time-code preferences).
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum TimeUnitArg {
    /// Seconds.
    S,
    /// Milliseconds.
    Ms,
    /// Microseconds.
    Us,
    /// Hundredths of a minute.
    HundredthMin,
    /// Ten-thousandths of an hour.
    TenThousandthH,
    /// Frame numbers (give --fps).
    Frames,
}

/// `--units` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum UnitsArg {
    /// Pixels (give --px-per-cm).
    Px,
    /// Millimetres.
    Mm,
    /// Centimetres.
    Cm,
    /// Metres.
    M,
}

/// `--y-axis` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum YAxisArg {
    /// The format's convention.
    Auto,
    /// y grows upward.
    Up,
    /// y grows downward (image rows).
    Down,
}

/// `--view` values.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq)]
pub enum ViewArg {
    /// From above.
    Dorsal,
    /// From below.
    Ventral,
}

/// The library's body-part names, as `--parts` takes them.
fn default_parts() -> &'static str {
    static PARTS: OnceLock<String> = OnceLock::new();
    super::comma_list(&PARTS, || KinematicsSettings::default().parts)
}

impl FormatArg {
    /// The library's format (none: detect from the header).
    pub fn format(self) -> Option<Format> {
        match self {
            FormatArg::Auto => None,
            FormatArg::Kinovea => Some(Format::Kinovea),
            FormatArg::KinoveaTxt => Some(Format::KinoveaTxt),
            FormatArg::Dlc => Some(Format::Dlc),
            FormatArg::Sleap => Some(Format::Sleap),
            FormatArg::Plain => Some(Format::Plain),
        }
    }

    /// The value standing for the library's `format` (the default's, for `--format`). Arrays in
    /// memory are no file format: they have no value and read as `auto` (the test of the defaults
    /// would then fail, as `auto` stands for none).
    pub fn of(format: Option<Format>) -> Self {
        match format {
            None | Some(Format::Arrays) => FormatArg::Auto,
            Some(Format::Kinovea) => FormatArg::Kinovea,
            Some(Format::KinoveaTxt) => FormatArg::KinoveaTxt,
            Some(Format::Dlc) => FormatArg::Dlc,
            Some(Format::Sleap) => FormatArg::Sleap,
            Some(Format::Plain) => FormatArg::Plain,
        }
    }
}

impl YAxisArg {
    /// The library's y axis (none: the format's convention).
    pub fn y_axis(self) -> Option<YAxis> {
        match self {
            YAxisArg::Auto => None,
            YAxisArg::Up => Some(YAxis::Up),
            YAxisArg::Down => Some(YAxis::Down),
        }
    }

    /// The value standing for the library's `y_axis` (the default's, for `--y-axis`).
    pub fn of(y_axis: Option<YAxis>) -> Self {
        match y_axis {
            None => YAxisArg::Auto,
            Some(YAxis::Up) => YAxisArg::Up,
            Some(YAxis::Down) => YAxisArg::Down,
        }
    }
}

impl ViewArg {
    /// The library's view.
    pub fn view(self) -> View {
        match self {
            ViewArg::Dorsal => View::Dorsal,
            ViewArg::Ventral => View::Ventral,
        }
    }

    /// The value standing for the library's `view` (the default's, for `--view`).
    pub fn of(view: View) -> Self {
        match view {
            View::Dorsal => ViewArg::Dorsal,
            View::Ventral => ViewArg::Ventral,
        }
    }
}

impl TryFrom<&Args> for KinematicsSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = KinematicsSettings {
            files: a.files.clone(),
            format: a.format.format(),
            px_per_cm: a.px_per_cm,
            fps: a.fps,
            leg_length_cm: a.leg_length_cm,
            frequency_hz: a.frequency_hz,
            parts: a.parts.clone(),
            span: a.span,
            steps: a.steps,
            max_gap: a.max_gap,
            pcutoff: a.pcutoff,
            individual: a.individual.clone(),
            time_unit: a.time_unit.map(|t| match t {
                TimeUnitArg::S => TimeUnit::S,
                TimeUnitArg::Ms => TimeUnit::Ms,
                TimeUnitArg::Us => TimeUnit::Us,
                TimeUnitArg::HundredthMin => TimeUnit::HundredthMin,
                TimeUnitArg::TenThousandthH => TimeUnit::TenThousandthH,
                TimeUnitArg::Frames => TimeUnit::Frames,
            }),
            units: a.units.map(|u| match u {
                UnitsArg::Px => LengthUnit::Px,
                UnitsArg::Mm => LengthUnit::Mm,
                UnitsArg::Cm => LengthUnit::Cm,
                UnitsArg::M => LengthUnit::M,
            }),
            y_axis: a.y_axis.y_axis(),
            view: a.view.view(),
            stance_threshold: a.stance_threshold,
            steady_tolerance: a.steady_tolerance,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    if let Some(dir) = &a.synth {
        super::output_folder(dir)?;
        let mut w = Written::default();
        for (name, text) in synth::dataset() {
            let p = dir.join(name);
            write_text(&p, &text)?;
            w.push(p);
        }
        report(&w);
        return Ok(());
    }
    let r = task::run(&KinematicsSettings::try_from(a)?)?;
    for line in &r.warnings {
        crate::errln!("{line}");
    }
    super::output_folder(&a.out)?;
    let w = benthic_report::kinematics::write_outputs(&r.individuals, &a.out)?;
    if a.json {
        print_json(
            &r.individuals
                .iter()
                .map(individual_json)
                .collect::<Vec<_>>(),
        )?;
    } else {
        crate::out!("{}", table_markdown(&r.individuals));
    }
    report(&w);
    Ok(())
}
