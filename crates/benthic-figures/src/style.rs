//! The one style of every figure: colours, fonts, sizes, number formats, legends, line runs and
//! axis ranges. Nothing else in the crate sets a colour, a font or a size.
//!
//! - Colours are the Okabe-Ito palette (safe for the common colour-vision deficiencies); no pair
//!   carrying meaning is red against green.
//! - Stable branches are solid black, unstable ones dashed blue: never colour alone.
//! - The left leg is [`LEFT`] and the right leg [`RIGHT`] in every figure.
//! - Text is at least [`SMALL`] (12 px at 1x); PNGs are rasterised from the SVG at [`PNG_SCALE`]
//!   with anti-aliasing (see [`crate::to_png`]).
//! - Numbers are written by [`num`] and ticks by [`tick`]: a true minus sign (U+2212), integers
//!   without ".0", round-off zeros as 0.
//! - Legends sit in a strip of their own above the plot ([`legend_strip`]), never over data.

use crate::{FigureError, Result};
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, PathElement};
use plotters::prelude::*;

/// Okabe-Ito black.
pub const OI_BLACK: RGBColor = RGBColor(0, 0, 0);
/// Okabe-Ito orange.
pub const OI_ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Okabe-Ito sky blue.
pub const OI_SKY: RGBColor = RGBColor(86, 180, 233);
/// Okabe-Ito bluish green.
pub const OI_GREEN: RGBColor = RGBColor(0, 158, 115);
/// Okabe-Ito yellow.
pub const OI_YELLOW: RGBColor = RGBColor(240, 228, 66);
/// Okabe-Ito blue.
pub const OI_BLUE: RGBColor = RGBColor(0, 114, 178);
/// Okabe-Ito vermillion.
pub const OI_VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Okabe-Ito reddish purple.
pub const OI_PURPLE: RGBColor = RGBColor(204, 121, 167);

/// Stable branches and the main data: black, solid.
pub const STABLE: RGBColor = OI_BLACK;
/// Unstable branches: the paper's blue, always drawn dashed ([`unstable_series`]).
pub const UNSTABLE: RGBColor = OI_BLUE;
/// Special points and highlights.
pub const ACCENT: RGBColor = OI_VERMILLION;
/// Secondary data (grey).
pub const MUTED: RGBColor = RGBColor(130, 130, 130);
/// Points laid over a diagram (a learned policy's steps): Okabe-Ito bluish green, open.
pub const OVERLAY: RGBColor = OI_GREEN;
/// Light grey for backgrounds and outlines.
pub const LIGHT: RGBColor = RGBColor(215, 215, 215);
/// The left leg, in every figure.
pub const LEFT: RGBColor = OI_BLUE;
/// The right leg, in every figure.
pub const RIGHT: RGBColor = OI_ORANGE;
/// A qualitative palette for several series (Okabe-Ito order, black first).
pub const PALETTE: [RGBColor; 7] = [
    OI_BLACK,
    OI_BLUE,
    OI_VERMILLION,
    OI_GREEN,
    OI_ORANGE,
    OI_PURPLE,
    OI_SKY,
];
/// The fill of a shaded band (the little skate's speeds): Okabe-Ito sky blue, pale.
pub const BAND: RGBColor = RGBColor(196, 229, 247);
/// White, for backgrounds.
pub const PAPER: RGBColor = WHITE;

/// A colour paled towards white, for data drawn behind a summary of it (the single trials
/// behind their means): `colour` a third of the way, the rest white. An opaque colour rather than
/// a transparent one, so that a legend mark shows the same shade as the plot.
pub fn faint(colour: RGBColor) -> RGBColor {
    let pale = |c: u8| (f64::from(c) + (255.0 - f64::from(c)) * 0.62).round() as u8;
    RGBColor(pale(colour.0), pale(colour.1), pale(colour.2))
}

/// Pale fills for categories (regimes, outcomes, gaits): Okabe-Ito hues lightened, plus a grey.
pub const PALE: [RGBColor; 6] = [
    RGBColor(179, 214, 236), // blue
    RGBColor(245, 216, 153), // orange
    RGBColor(153, 216, 199), // green
    RGBColor(235, 201, 220), // purple
    RGBColor(238, 191, 153), // vermillion
    RGBColor(230, 230, 230), // grey
];

/// A sequential ramp (light to dark blue) for counts and continuous values, `t` in `[0, 1]`.
pub fn ramp(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let lerp = |a: u8, b: u8| (f64::from(a) + t * (f64::from(b) - f64::from(a))).round() as u8;
    RGBColor(lerp(247, 8), lerp(251, 48), lerp(255, 107))
}

/// The font family every figure uses (DejaVu Sans, embedded; browsers use their sans-serif).
pub const FONT: &str = "sans-serif";

/// Plotters' font sizes are 1.24 times the pixel size of the text it writes.
const PX: f64 = 1.24;
/// Titles (px at 1x).
pub const TITLE: f64 = 18.0;
/// Axis labels.
pub const AXIS: f64 = 16.0;
/// Tick labels, legends, annotations.
pub const TEXT: f64 = 14.0;
/// The smallest text (small panels, insets).
pub const SMALL: f64 = 12.0;

/// Default figure size in pixels at 1x.
pub const SIZE: (u32, u32) = (900, 640);
/// PNGs are rasterised at this multiple of the 1x size.
pub const PNG_SCALE: f32 = 2.0;
/// Line width of data (px at 1x).
pub const LINE: u32 = 2;
/// Thin secondary lines: guides, reference lines, frames.
pub const THIN: u32 = 1;
/// Heavy lines: the legs and arrows of the walker sketches, key marks.
pub const HEAVY: u32 = 3;
/// Marker radius.
pub const MARKER: i32 = 5;
/// Small marker radius.
pub const MARKER_SMALL: i32 = 3;
/// Large marker radius: the walker's body mass, the chosen point of a map.
pub const MARKER_LARGE: i32 = 9;
/// Half-width of the caps of an error bar ([`error_bar`], px at 1x).
pub const CAP: i32 = 5;
/// Dash and gap of unstable branches (px).
pub const DASH: (u32, u32) = (7, 5);
/// Margin around a chart.
pub const MARGIN: u32 = 14;
/// Right margin of a chart whose last x tick label sits at the right end of the axis: room for
/// half of a five-character label ("5000", "−1.25") beyond the plot.
pub const MARGIN_RIGHT: u32 = MARGIN + 22;
/// Margin around an inset or a small multiple.
pub const MARGIN_INSET: u32 = 6;
/// Height of a legend strip with one row.
pub const LEGEND_ROW: u32 = 26;
/// Room for tick labels and axis label below a chart.
pub const X_AREA: u32 = 50;
/// Room for tick labels and axis label left of a chart.
pub const Y_AREA: u32 = 66;
/// The same two, for small panels.
pub const X_AREA_SMALL: u32 = 40;
/// Left room of small panels.
pub const Y_AREA_SMALL: u32 = 52;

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

/// The fonts the PNG rasteriser lays text out with (the same DejaVu Sans as the SVG's metrics).
pub fn font_data() -> [&'static [u8]; 3] {
    [
        dejavu::sans::regular(),
        dejavu::sans::bold(),
        dejavu::sans::oblique(),
    ]
}

/// The family name of [`font_data`].
pub const FONT_NAME: &str = "DejaVu Sans";

/// Converts a plotters error.
pub fn perr<E: std::fmt::Debug>(e: E) -> FigureError {
    FigureError::Draw(format!("{e:?}"))
}

/// A font of `px` pixels at 1x (at least [`SMALL`]).
pub fn font(px: f64) -> TextStyle<'static> {
    (FONT, px.max(SMALL) * PX).into_font().color(&BLACK)
}

/// Text of legends, ticks and annotations.
pub fn text_font() -> TextStyle<'static> {
    font(TEXT)
}

/// Titles.
pub fn title_font() -> TextStyle<'static> {
    font(TITLE)
}

/// Axis labels.
pub fn axis_font() -> TextStyle<'static> {
    font(AXIS)
}

/// The smallest text.
pub fn small_font() -> TextStyle<'static> {
    font(SMALL)
}

/// A number for text: `digits` decimals, a true minus sign, round-off zeros (|x| below half the
/// last digit) as 0, and no trailing ".0" on integers.
pub fn num(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return "–".into();
    }
    let s = format!("{x:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    let s = if s == "-0" { "0".to_string() } else { s };
    s.replace('-', "\u{2212}")
}

/// A tick label: up to four decimals, as [`num`] writes numbers.
pub fn tick(x: &f64) -> String {
    num(*x, 4)
}

/// How many tick labels an axis `px` pixels long has room for: about one per 100 px, 3 to 10
/// (plotters' default of 10 crowds narrow panels, such as the explorer's, with long labels).
pub fn ticks_for(px: u32) -> usize {
    (px / 100).clamp(3, 10) as usize
}

/// An integer tick label (for integer axes such as episodes and steps).
pub fn tick_int(x: &f64) -> String {
    num(x.round(), 0)
}

/// Configures a chart's axes in the project's style: no grid, ticks by [`tick`], labels with
/// their units. Returns the mesh so that callers can set more before `draw()`.
pub fn axes<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x_desc: &str,
    y_desc: &str,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    axes_with(chart, x_desc, y_desc, &tick, &tick, false)
}

/// [`axes`] with own tick formatters, and smaller text for small panels.
pub fn axes_with<'a, 'b, DB, X, Y>(
    chart: &'b mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x_desc: &str,
    y_desc: &str,
    x_fmt: &dyn Fn(&f64) -> String,
    y_fmt: &dyn Fn(&f64) -> String,
    small: bool,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>
        + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let (labels, desc, n) = if small {
        (small_font(), small_font(), 5)
    } else {
        (text_font(), axis_font(), 8)
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_labels(n)
        .y_labels(n)
        .x_label_formatter(x_fmt)
        .y_label_formatter(y_fmt)
        .axis_desc_style(desc)
        .label_style(labels)
        .draw()
        .map_err(perr)
}

/// What a legend entry shows.
#[derive(Debug, Clone, Copy)]
pub enum Mark {
    /// A solid line.
    Line(RGBColor),
    /// A dashed line.
    Dashed(RGBColor),
    /// A filled circle.
    Dot(RGBColor),
    /// An open circle.
    Ring(RGBColor),
    /// A filled triangle.
    Triangle(RGBColor),
    /// A filled cross.
    Cross(RGBColor),
    /// A filled square (a colour of a map or band).
    Patch(RGBColor),
    /// A filled square outlined thin in black: the colour of a table's cells, whose pale fills
    /// need the outline on white.
    Swatch(RGBColor),
    /// A small filled circle ([`MARKER_SMALL`]): single samples behind their summary.
    SmallDot(RGBColor),
    /// A vertical error bar with its caps, as [`error_bar`] draws it.
    Bar(RGBColor),
}

/// A legend: entries in one or more rows, drawn in a strip of its own.
#[derive(Debug, Clone, Default)]
pub struct Legend(pub Vec<(Mark, String)>);

impl Legend {
    /// An empty legend.
    pub fn new() -> Self {
        Legend(Vec::new())
    }
    /// Adds an entry.
    pub fn add(mut self, mark: Mark, label: impl Into<String>) -> Self {
        self.0.push((mark, label.into()));
        self
    }
    /// Adds an entry in place.
    pub fn push(&mut self, mark: Mark, label: impl Into<String>) {
        self.0.push((mark, label.into()));
    }
    /// The width of one entry in pixels.
    fn entry_width(label: &str) -> i32 {
        // DejaVu Sans averages about 0.6 em a character.
        32 + (label.chars().count() as f64 * TEXT * 0.6) as i32 + 18
    }
    /// How many rows the legend needs in `width` pixels.
    pub fn rows(&self, width: u32) -> u32 {
        let mut rows = 1;
        let mut x = 0;
        for (_, l) in &self.0 {
            let w = Self::entry_width(l);
            if x > 0 && x + w > width as i32 {
                rows += 1;
                x = 0;
            }
            x += w;
        }
        if self.0.is_empty() {
            0
        } else {
            rows
        }
    }
    /// Draws the legend into `area`, entries left to right, wrapping into rows.
    pub fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (w, _) = area.dim_in_pixel();
        let mut x = 8i32;
        let mut y = LEGEND_ROW as i32 / 2;
        for (mark, label) in &self.0 {
            let ew = Self::entry_width(label);
            if x > 8 && x + ew > w as i32 {
                x = 8;
                y += LEGEND_ROW as i32;
            }
            draw_mark(area, *mark, (x + 12, y))?;
            area.draw(&Text::new(
                label.clone(),
                (x + 30, y),
                text_font().pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Center,
                )),
            ))
            .map_err(perr)?;
            x += ew;
        }
        Ok(())
    }
}

/// Draws one legend mark centred at `c` (pixels).
fn draw_mark<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    mark: Mark,
    c: (i32, i32),
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (x, y) = c;
    let seg = vec![(x - 12, y), (x + 12, y)];
    match mark {
        Mark::Line(col) => area.draw(&PathElement::new(seg, col.stroke_width(LINE))),
        Mark::Dashed(col) => area.draw(&DashedPathElement::new(seg, 5, 4, col.stroke_width(LINE))),
        Mark::Dot(col) => area.draw(&Circle::new(c, MARKER, col.filled())),
        Mark::Ring(col) => area.draw(&Circle::new(c, MARKER, col.stroke_width(LINE))),
        Mark::Triangle(col) => area.draw(&TriangleMarker::new(c, MARKER + 2, col.filled())),
        Mark::Cross(col) => area.draw(&Cross::new(c, MARKER, col.stroke_width(LINE))),
        Mark::Patch(col) => area.draw(&Rectangle::new(
            [(x - 9, y - 7), (x + 9, y + 7)],
            ShapeStyle::from(&col).filled(),
        )),
        Mark::Swatch(col) => {
            let square = [(x - 9, y - 7), (x + 9, y + 7)];
            area.draw(&Rectangle::new(square, col.filled()))
                .and_then(|_| area.draw(&Rectangle::new(square, STABLE.stroke_width(THIN))))
        }
        Mark::SmallDot(col) => area.draw(&Circle::new(c, MARKER_SMALL, col.filled())),
        Mark::Bar(col) => {
            let style = col.stroke_width(LINE);
            area.draw(&PathElement::new(vec![(x, y - 9), (x, y + 9)], style))
                .and_then(|_| {
                    area.draw(&PathElement::new(
                        vec![(x - CAP, y - 9), (x + CAP, y - 9)],
                        style,
                    ))
                })
                .and_then(|_| {
                    area.draw(&PathElement::new(
                        vec![(x - CAP, y + 9), (x + CAP, y + 9)],
                        style,
                    ))
                })
        }
    }
    .map_err(perr)
}

/// Height of a title strip.
pub const TITLE_ROW: u32 = 30;

/// Splits `area` into a title strip on top, with `title` drawn left-aligned over the plot, and the
/// rest; an empty title takes no room.
pub fn title_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>>
where
    DB::ErrorType: 'static,
{
    if title.is_empty() {
        return Ok(area.clone());
    }
    let (top, rest) = area.split_vertically(TITLE_ROW);
    top.draw(&Text::new(
        title.to_string(),
        (Y_AREA as i32, 6),
        title_font(),
    ))
    .map_err(perr)?;
    Ok(rest)
}

/// Splits `area` into a legend strip on top (as many rows as `legend` needs) and the rest, and
/// draws the legend there.
pub fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    legend: &Legend,
) -> Result<DrawingArea<DB, Shift>>
where
    DB::ErrorType: 'static,
{
    let (w, _) = area.dim_in_pixel();
    let rows = legend.rows(w.saturating_sub(16));
    if rows == 0 {
        return Ok(area.clone());
    }
    let (top, rest) = area.split_vertically(rows * LEGEND_ROW + 6);
    legend.draw(&top.margin(4, 0, Y_AREA as i32 / 2, 0))?;
    Ok(rest)
}

/// A solid line style.
pub fn line(color: RGBColor, width: u32) -> ShapeStyle {
    color.stroke_width(width)
}

/// Draws a polyline solid (stable) or dashed (unstable) in the branch colours.
pub fn branch<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    pts: &[(f64, f64)],
    stable: bool,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    if stable {
        polyline(chart, pts.iter().copied(), STABLE.stroke_width(LINE))
    } else {
        dashed(chart, pts, UNSTABLE, LINE)
    }
}

/// Draws a vertical error bar at `x` from `lo` to `hi` in `colour`: a line of [`LINE`] width
/// with a cap [`CAP`] pixels either side at each end (a mean ± one standard deviation passes
/// `mean - sd` and `mean + sd`; the mean's own marker is the caller's). A bar with an end that is
/// not finite, or of no length (a single sample), is not drawn.
pub fn error_bar<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x: f64,
    lo: f64,
    hi: f64,
    colour: RGBColor,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    if !(x.is_finite() && lo.is_finite() && hi.is_finite()) || lo == hi {
        return Ok(());
    }
    let style = colour.stroke_width(LINE);
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(x, lo), (x, hi)],
            style,
        )))
        .map_err(perr)?;
    chart
        .draw_series(
            [lo, hi].into_iter().map(|y| {
                EmptyElement::at((x, y)) + PathElement::new(vec![(-CAP, 0), (CAP, 0)], style)
            }),
        )
        .map_err(perr)?;
    Ok(())
}

/// Draws a solid polyline through `pts`, as [`LineSeries`] does, with each run of consecutive
/// points in one pixel column reduced to its first, lowest, highest and last point, in their order
/// (M4 decimation, Jugel et al. 2014). The path passes through every height between its lowest
/// and highest in a column, so the same pixels are drawn, and the figure file no longer grows
/// with the samples: a 100 000-stance simulation's energy plot was 48 MB of SVG. Lines of at most
/// four points a pixel column are drawn as they are.
pub fn polyline<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    pts: impl IntoIterator<Item = (f64, f64)>,
    style: ShapeStyle,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    let pts: Vec<(f64, f64)> = pts.into_iter().collect();
    let columns = chart.plotting_area().dim_in_pixel().0.max(1) as usize;
    let pts = if pts.len() <= 4 * columns {
        pts
    } else {
        let pixels: Vec<(i32, i32)> = pts.iter().map(|p| chart.backend_coord(p)).collect();
        thin_to_columns(&pixels)
            .into_iter()
            .map(|i| pts[i])
            .collect()
    };
    chart
        .draw_series(LineSeries::new(pts, style))
        .map_err(perr)?;
    Ok(())
}

/// The indices [`polyline`] keeps of a polyline at the pixel positions `pixels`: of each run of
/// consecutive points with one horizontal pixel, the first, the lowest, the highest and the last,
/// each once, in order.
fn thin_to_columns(pixels: &[(i32, i32)]) -> Vec<usize> {
    let mut kept = Vec::new();
    let mut start = 0;
    while start < pixels.len() {
        let column = pixels[start].0;
        let mut end = start;
        let (mut low, mut high) = (start, start);
        while end + 1 < pixels.len() && pixels[end + 1].0 == column {
            end += 1;
            if pixels[end].1 < pixels[low].1 {
                low = end;
            }
            if pixels[end].1 > pixels[high].1 {
                high = end;
            }
        }
        let mut run = [start, low, high, end];
        run.sort_unstable();
        for (k, &i) in run.iter().enumerate() {
            if k == 0 || i != run[k - 1] {
                kept.push(i);
            }
        }
        start = end + 1;
    }
    kept
}

/// Draws a dashed polyline.
pub fn dashed<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    pts: &[(f64, f64)],
    color: RGBColor,
    width: u32,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    chart
        .draw_series(DashedLineSeries::new(
            pts.iter().copied(),
            DASH.0,
            DASH.1,
            color.stroke_width(width),
        ))
        .map_err(perr)?;
    Ok(())
}

/// Vertical markers at `x`, each dashed in its colour over `y`. Markers within a few pixels of
/// one another would hide all but the last drawn: those share the dash pattern, each drawing
/// every k-th dash of the k markers of its cluster, so that all their colours show along the line
/// and none is moved off its place. A lone marker is dashed as [`dashed`] draws.
pub fn vertical_markers<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    markers: &[(f64, RGBColor)],
    y: std::ops::Range<f64>,
    width: u32,
) -> Result<()>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: plotters::coord::ranged1d::Ranged<ValueType = f64>,
    Y: plotters::coord::ranged1d::Ranged<ValueType = f64>,
{
    let mut order: Vec<usize> = (0..markers.len())
        .filter(|&i| markers[i].0.is_finite())
        .collect();
    let px = |i: usize| chart.backend_coord(&(markers[i].0, y.start)).0;
    order.sort_by_key(|&i| px(i));
    // Clusters: markers closer than two line widths and a pixel to the previous one.
    let near = 2 * width as i32 + 1;
    let mut clusters: Vec<Vec<usize>> = Vec::new();
    for &i in &order {
        match clusters.last_mut() {
            Some(c) if px(i) - px(*c.last().unwrap()) <= near => c.push(i),
            _ => clusters.push(vec![i]),
        }
    }
    let top = chart.backend_coord(&(0.0, y.end)).1;
    let bottom = chart.backend_coord(&(0.0, y.start)).1;
    let height = f64::from((bottom - top).abs().max(1));
    for cluster in clusters {
        if let [i] = cluster[..] {
            let (x, colour) = markers[i];
            dashed(chart, &[(x, y.start), (x, y.end)], colour, width)?;
            continue;
        }
        // Dashes of DASH.0 pixels, one marker after the other, no gaps between them.
        let k = cluster.len();
        let dash = (y.end - y.start) * f64::from(DASH.0) / height;
        let segments = ((y.end - y.start) / dash).ceil() as usize;
        for (slot, &i) in cluster.iter().enumerate() {
            let (x, colour) = markers[i];
            let dashes = (slot..segments).step_by(k).map(|s| {
                let y0 = y.start + s as f64 * dash;
                PathElement::new(
                    vec![(x, y0), (x, (y0 + dash).min(y.end))],
                    colour.stroke_width(width),
                )
            });
            chart.draw_series(dashes).map_err(perr)?;
        }
    }
    Ok(())
}

/// The legend entries of the two branch kinds.
pub fn branch_legend(legend: &mut Legend) {
    legend.push(Mark::Line(STABLE), "stable");
    legend.push(Mark::Dashed(UNSTABLE), "unstable");
}

/// Draws the series labels of `chart` in the project's legend style (inside the plot: only for
/// figures whose data leave that corner empty).
pub fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
    _font_size: u32,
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
        .border_style(LIGHT)
        .label_font(text_font())
        .draw()
        .map_err(perr)
}

/// The largest coordinate an axis may reach. Plotters' tick search does not end on ranges near
/// `f64::MAX`, so a figure of absurd data is refused here rather than hanging; no quantity of the
/// model (nondimensional speeds, angles, positions in leg lengths, episodes) comes near it.
pub const AXIS_LIMIT: f64 = 1e12;

/// Every axis range passes here before a chart is built: a non-finite or absurd range is an error
/// naming it, and an empty one (all data equal) is widened so that ticks can be placed.
///
/// ```
/// use benthic_figures::style::axis;
/// assert_eq!(axis(0.0..2.0).unwrap(), 0.0..2.0);
/// assert!(axis(0.0..f64::INFINITY).is_err());
/// assert!(axis(-1e300..1e300).is_err());
/// let r = axis(3.0..3.0).unwrap();
/// assert!(r.start < 3.0 && r.end > 3.0);
/// ```
pub fn axis(r: std::ops::Range<f64>) -> Result<std::ops::Range<f64>> {
    let (a, b) = (r.start, r.end);
    let refuse = |why: &str| FigureError::Data {
        what: "a figure",
        why: format!(
            "axis range {}..{} {why}",
            benthic_model::show(a),
            benthic_model::show(b)
        ),
    };
    if !a.is_finite() || !b.is_finite() {
        return Err(refuse("is not finite"));
    }
    let size = a.abs().max(b.abs());
    if size > AXIS_LIMIT {
        return Err(refuse(&format!("exceeds ±{AXIS_LIMIT:e}")));
    }
    // Ticks need a span that is not lost in the ends' rounding.
    if (b - a).abs() <= 1e-9 * size || a == b {
        let half = if size > 0.0 { 1e-6 * size } else { 1.0 };
        return Ok((a.min(b) - half)..(a.max(b) + half));
    }
    Ok(r)
}

/// Axis ranges with a margin.
pub fn padded(lo: f64, hi: f64, frac: f64) -> std::ops::Range<f64> {
    let span = (hi - lo).abs().max(1e-9);
    (lo - frac * span)..(hi + frac * span)
}

/// The range of some values, with a margin (`0..1` if there are none).
pub fn range_of(values: impl IntoIterator<Item = f64>, frac: f64) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() {
        padded(lo, hi, frac)
    } else {
        0.0..1.0
    }
}

/// Ranges of x and y with equal scales in a plot of `px` pixels (width, height), each covering
/// its data with a margin.
pub fn equal_ranges(
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    px: (u32, u32),
) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let (w, h) = (f64::from(px.0.max(1)), f64::from(px.1.max(1)));
    let (sx, sy) = ((x.end - x.start).max(1e-9), (y.end - y.start).max(1e-9));
    // Units per pixel: the larger of the two needs.
    let u = (sx / w).max(sy / h);
    let (cx, cy) = (0.5 * (x.start + x.end), 0.5 * (y.start + y.end));
    (
        (cx - 0.5 * u * w)..(cx + 0.5 * u * w),
        (cy - 0.5 * u * h)..(cy + 0.5 * u * h),
    )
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

/// The colour of a leg, the same in every figure.
pub fn leg_colour(leg: benthic_model::engine::Leg) -> RGBColor {
    match leg {
        benthic_model::engine::Leg::Left => LEFT,
        benthic_model::engine::Leg::Right => RIGHT,
    }
}

/// The legend entries of the two legs.
pub fn leg_legend(legend: &mut Legend) {
    legend.push(Mark::Line(LEFT), "left leg");
    legend.push(Mark::Line(RIGHT), "right leg");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_a_true_minus_and_no_round_off_noise() {
        assert_eq!(num(-5.1e-17, 3), "0");
        assert_eq!(num(-0.25, 3), "\u{2212}0.25");
        assert_eq!(num(200.0, 1), "200");
        assert_eq!(num(1.0, 2), "1");
        assert_eq!(num(6.47, 2), "6.47");
        assert_eq!(tick(&0.30000000000000004), "0.3");
        assert_eq!(tick(&-2.0), "\u{2212}2");
        assert_eq!(tick_int(&49.99999), "50");
        assert_eq!(num(f64::NAN, 2), "–");
    }

    #[test]
    fn equal_ranges_have_equal_scales_and_cover_the_data() {
        let (x, y) = equal_ranges(0.0..10.0, -1.0..1.0, (500, 250));
        let ux = (x.end - x.start) / 500.0;
        let uy = (y.end - y.start) / 250.0;
        assert!((ux - uy).abs() < 1e-12);
        assert!(x.start <= 0.0 && x.end >= 10.0 && y.start <= -1.0 && y.end >= 1.0);
    }

    /// A chart with one error bar in purple (no other purple), recording the pixels of its ends.
    struct Bar {
        lo: f64,
        hi: f64,
        ends: std::cell::Cell<((i32, i32), (i32, i32))>,
    }

    impl crate::Figure for Bar {
        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
        where
            DB::ErrorType: 'static,
        {
            let mut chart = ChartBuilder::on(root)
                .margin(MARGIN)
                .x_label_area_size(X_AREA)
                .y_label_area_size(Y_AREA)
                .build_cartesian_2d(axis(0.0..1.0)?, axis(0.0..10.0)?)
                .map_err(perr)?;
            axes(&mut chart, "x", "y")?;
            self.ends.set((
                chart.backend_coord(&(0.5, self.lo)),
                chart.backend_coord(&(0.5, self.hi)),
            ));
            error_bar(&mut chart, 0.5, self.lo, self.hi, OI_PURPLE)
        }
    }

    /// The point lists of the SVG's polylines stroked in `colour`.
    fn polylines(svg: &str, colour: &str) -> Vec<Vec<(i32, i32)>> {
        svg.split("<polyline")
            .skip(1)
            .filter(|t| t.contains(&format!("stroke=\"{colour}\"")))
            .map(|t| {
                let points = t.split("points=\"").nth(1).unwrap();
                points[..points.find('"').unwrap()]
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn an_error_bar_spans_its_ends_with_a_cap_at_each() {
        // Mean 4, s.d. 2.
        let fig = Bar {
            lo: 2.0,
            hi: 6.0,
            ends: Default::default(),
        };
        let svg = crate::to_svg(&fig).unwrap();
        let (lo, hi) = fig.ends.get();
        let mut lines = polylines(&svg, "#CC79A7");
        lines.sort();
        let mut want = vec![
            vec![lo, hi],
            vec![(lo.0 - CAP, lo.1), (lo.0 + CAP, lo.1)],
            vec![(hi.0 - CAP, hi.1), (hi.0 + CAP, hi.1)],
        ];
        want.sort();
        assert_eq!(lines, want);
        assert!(
            lo.1 > hi.1 + 100,
            "the bar is drawn upwards from lo: {lo:?} {hi:?}"
        );
        // No spread (a single sample), or no finite end: nothing drawn.
        for (lo, hi) in [(3.0, 3.0), (f64::NAN, 1.0)] {
            let fig = Bar {
                lo,
                hi,
                ends: Default::default(),
            };
            assert!(polylines(&crate::to_svg(&fig).unwrap(), "#CC79A7").is_empty());
        }
    }

    #[test]
    fn ramp_runs_light_to_dark() {
        let a = ramp(0.0);
        let b = ramp(1.0);
        assert!(a.0 > b.0 && a.1 > b.1 && a.2 > b.2);
    }

    #[test]
    fn thinning_keeps_each_columns_ends_and_extremes_in_order() {
        // A zigzag in column 3 between two columns: its first, lowest, highest and last stay.
        let px = [(2, 5), (3, 4), (3, 9), (3, 1), (3, 7), (3, 6), (4, 0)];
        assert_eq!(thin_to_columns(&px), vec![0, 1, 2, 3, 5, 6]);
        // A run of one point, and a column revisited later, are runs of their own.
        let px = [(1, 1), (2, 2), (1, 3), (1, 0)];
        assert_eq!(thin_to_columns(&px), vec![0, 1, 2, 3]);
        assert!(thin_to_columns(&[]).is_empty());
    }

    /// A figure of one long, noisy line drawn by [`polyline`] or straight through [`LineSeries`].
    struct Noisy {
        pts: Vec<(f64, f64)>,
        thin: bool,
    }

    impl crate::Figure for Noisy {
        fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
        where
            DB::ErrorType: 'static,
        {
            let mut chart = ChartBuilder::on(root)
                .margin(MARGIN)
                .x_label_area_size(X_AREA)
                .y_label_area_size(Y_AREA)
                .build_cartesian_2d(axis(0.0..1.0)?, axis(-1.5..1.5)?)
                .map_err(perr)?;
            let style = STABLE.stroke_width(LINE);
            if self.thin {
                polyline(&mut chart, self.pts.iter().copied(), style)
            } else {
                chart
                    .draw_series(LineSeries::new(self.pts.iter().copied(), style))
                    .map_err(perr)
                    .map(|_| ())
            }
        }
    }

    #[test]
    fn a_thinned_line_draws_the_same_pixels_in_a_fraction_of_the_file() {
        // 200 000 samples: an oscillation of about 13 pixels a period with a growing amplitude,
        // and a jitter of a few pixels within each column, as a long simulation's.
        let n = 200_000;
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let t = i as f64 / n as f64;
                (
                    t,
                    (t * 377.0).sin() * (0.3 + t) + 0.05 * (t * 97_000.0).sin(),
                )
            })
            .collect();
        let whole = Noisy {
            pts: pts.clone(),
            thin: false,
        };
        let thinned = Noisy { pts, thin: true };
        let (svg_whole, svg_thin) = (
            crate::to_svg(&whole).unwrap(),
            crate::to_svg(&thinned).unwrap(),
        );
        assert!(
            svg_thin.len() * 20 < svg_whole.len(),
            "{} bytes thinned, {} whole",
            svg_thin.len(),
            svg_whole.len()
        );
        let (a, size) = crate::to_rgb_scaled(&whole, PNG_SCALE).unwrap();
        let (b, _) = crate::to_rgb_scaled(&thinned, PNG_SCALE).unwrap();
        // Anti-aliased joins may differ by a shade; no pixel goes from ink to paper.
        let far = a
            .iter()
            .zip(&b)
            .filter(|(x, y)| (**x as i32 - **y as i32).abs() > 96)
            .count();
        let ink = a.iter().filter(|&&x| x < 128).count();
        assert!(ink > 10_000, "the line is drawn: {ink} dark channels");
        assert!(
            far * 1000 < ink,
            "{far} of {} channels differ by more than 96 ({ink} dark)",
            size.0 * size.1 * 3
        );
    }
}
