//! The one style of every figure: colours, fonts, sizes, legends, line runs and axis ranges.
//! Nothing else in the crate sets a colour, a font or a size.

use crate::{FigureError, Result};
use plotters::prelude::*;

/// Stable branches and data: black.
pub const STABLE: RGBColor = BLACK;
/// Unstable branches: the paper's blue.
pub const UNSTABLE: RGBColor = RGBColor(30, 90, 200);
/// Special points and highlights.
pub const ACCENT: RGBColor = RGBColor(200, 40, 40);
/// Secondary data (grey).
pub const MUTED: RGBColor = RGBColor(130, 130, 130);
/// A qualitative palette for several series.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(30, 90, 200),
    RGBColor(200, 40, 40),
    RGBColor(20, 150, 70),
    RGBColor(230, 140, 0),
    RGBColor(140, 60, 170),
];

/// The font family every figure uses.
pub const FONT: &str = "sans-serif";

/// Default figure size in pixels.
pub const SIZE: (u32, u32) = (900, 640);

/// Registers the embedded fonts (idempotent); needed before any drawing. In the browser plotters
/// measures text with the page's own fonts instead.
#[cfg(target_arch = "wasm32")]
pub fn register_fonts() {}

/// Registers the embedded fonts (idempotent); needed before any drawing.
#[cfg(not(target_arch = "wasm32"))]
pub fn register_fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The embedded font is valid; failure here would be a build defect.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
        let _ = plotters::style::register_font(FONT, FontStyle::Italic, dejavu::sans::oblique());
    });
}

/// Converts a plotters error.
pub fn perr<E: std::fmt::Debug>(e: E) -> FigureError {
    FigureError::Draw(format!("{e:?}"))
}

/// Caption font.
pub fn label_font(size: u32) -> TextStyle<'static> {
    (FONT, size).into_font().color(&BLACK)
}

/// Draws the series labels of `chart` in the project's legend style.
pub fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
    font_size: u32,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: plotters::coord::CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(label_font(font_size))
        .draw()
        .map_err(perr)
}

/// A line style.
pub fn line(color: RGBColor, width: u32) -> ShapeStyle {
    color.stroke_width(width)
}

/// Axis ranges with a margin.
pub fn padded(lo: f64, hi: f64, frac: f64) -> std::ops::Range<f64> {
    let span = (hi - lo).abs().max(1e-9);
    (lo - frac * span)..(hi + frac * span)
}

/// Splits a polyline into runs of equal `flag`, each run sharing its end point with the next so
/// the line has no gaps.
pub fn runs<T: Copy + PartialEq>(points: &[(f64, f64, T)]) -> Vec<(T, Vec<(f64, f64)>)> {
    let mut out: Vec<(T, Vec<(f64, f64)>)> = Vec::new();
    for &(x, y, f) in points {
        match out.last_mut() {
            Some((g, pts)) if *g == f => pts.push((x, y)),
            Some((_, pts)) => {
                let last = *pts.last().unwrap();
                out.push((f, vec![last, (x, y)]));
            }
            None => out.push((f, vec![(x, y)])),
        }
    }
    out
}

/// The colour of a leg, the same in every figure: left the unstable-branch blue, right the accent.
pub fn leg_colour(leg: benthic_model::engine::Leg) -> RGBColor {
    match leg {
        benthic_model::engine::Leg::Left => UNSTABLE,
        benthic_model::engine::Leg::Right => ACCENT,
    }
}
