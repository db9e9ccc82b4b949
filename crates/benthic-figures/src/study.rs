//! Learning-study figures: small multiples of the learning curves, and the table of the 27
//! hyperparameter runs.

use crate::style::{self as plot, perr, MUTED, STABLE};
use crate::{Figure, Result};
use benthic_rl::gait::GaitKind;
use benthic_rl::study::{Group, RunResult, Study, DISCOUNT, LEARNING_RATE, NOISE};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Colour of a converged run's curve.
const CONVERGED: RGBColor = plot::OI_GREEN;

/// A run's label with the discount factor written as "discount" (γ is the paper's torque).
fn run_label(label: &str) -> String {
    label.replace(" γ ", ", disc. ").replace(" lr ", ", lr ")
}

fn gait_short(k: GaitKind) -> &'static str {
    match k {
        GaitKind::NoLocomotion => "none",
        GaitKind::OneLegged => "one leg",
        GaitKind::TwoLeggedIrregular => "irregular",
        GaitKind::AlternatingPeriodic => "alternating",
    }
}

/// One panel: label, (episode, running average) points, converged, greedy gait.
type CurvePanel = (String, Vec<(f64, f64)>, bool, GaitKind);

/// Small multiples of the learning curves (running average), one panel per run.
pub struct CurvesFigure {
    title: String,
    key: String,
    panels: Vec<CurvePanel>,
    cols: usize,
    episodes: usize,
    y: (f64, f64),
}

impl CurvesFigure {
    /// One panel per run of `study`, in groups of `cols` (a row, or rows of at most
    /// [`MAX_COLUMNS`] that keep panel `j` of each group in one column).
    pub fn new(study: Study, runs: &[&RunResult], cols: usize, episodes: usize) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let panels = runs
            .iter()
            .map(|r| {
                let n = r.averages.len();
                let stride = n.div_ceil(400).max(1);
                let pts: Vec<(f64, f64)> = r
                    .averages
                    .iter()
                    .enumerate()
                    .filter(|(i, a)| (i % stride == 0 || *i + 1 == n) && a.is_finite())
                    .map(|(i, &a)| ((i + 1) as f64, a))
                    .collect();
                for p in &pts {
                    lo = lo.min(p.1);
                    hi = hi.max(p.1);
                }
                (r.spec.label.clone(), pts, r.converged, r.greedy.gait)
            })
            .collect::<Vec<_>>();
        let conv = runs.iter().filter(|r| r.converged).count();
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        CurvesFigure {
            title: format!(
                "{}: running average of the episode reward, {} runs, {conv} converged",
                study.name(),
                runs.len()
            ),
            key: format!(
                "green: converged, grey: not; after the colon: the greedy gait at the end{}",
                if study == Study::Hyperparameters {
                    "; disc. = discount factor"
                } else {
                    ""
                }
            ),
            panels,
            cols: cols.max(1),
            episodes,
            y: (lo, hi),
        }
    }
    /// The grid: panels a row, rows, and each panel's (row, column).
    fn grid(&self) -> (usize, usize, Vec<(usize, usize)>) {
        grid(self.cols, self.panels.len())
    }
    /// Its size in pixels: at most [`MAX_COLUMNS`] panels of [`PANEL`] pixels a row.
    pub fn pixels(&self) -> (u32, u32) {
        let (cols, rows, _) = self.grid();
        ((cols as u32 * PANEL.0).max(900), rows as u32 * PANEL.1 + 60)
    }
}

/// A panel's size (px at 1x).
const PANEL: (u32, u32) = (300, 170);

/// The most panels a row: 1800 px at 1x, so that a page or the report's index (1100 px wide)
/// shows the panel text at more than half its size.
const MAX_COLUMNS: usize = 6;

/// Lays `n` panels out in groups of `group` (the caller's row: one seed a column, or one setting
/// a row). A group wider than [`MAX_COLUMNS`] wraps into rows of its own of equal width (a
/// divisor of the group, at least 3, where there is one), so that panel `j` of every group stands
/// in the same column. Returns the panels a row, the rows and each panel's (row, column).
fn grid(group: usize, n: usize) -> (usize, usize, Vec<(usize, usize)>) {
    let group = group.clamp(1, n.max(1));
    let least = group.div_ceil(MAX_COLUMNS);
    let wraps = (least..=group)
        .find(|&k| group.is_multiple_of(k) && group / k >= 3.min(group))
        .unwrap_or(least);
    let cols = group.div_ceil(wraps);
    let cells: Vec<(usize, usize)> = (0..n)
        .map(|i| {
            let (g, j) = (i / group, i % group);
            (g * wraps + j / cols, j % cols)
        })
        .collect();
    let rows = cells.last().map_or(1, |c| c.0 + 1);
    (cols, rows, cells)
}

impl Figure for CurvesFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (top, rest) = root.split_vertically(60);
        top.draw(&Text::new(self.title.clone(), (15, 10), plot::text_font()))
            .map_err(perr)?;
        top.draw(&Text::new(self.key.clone(), (15, 32), plot::small_font()))
            .map_err(perr)?;
        let (cols, rows, cells) = self.grid();
        let areas = rest.split_evenly((rows, cols));
        let yr = plot::padded(self.y.0, self.y.1, 0.05);
        for (&(row, col), (label, pts, conv, gait)) in cells.iter().zip(&self.panels) {
            let area = &areas[row * cols + col];
            let colour = if *conv { CONVERGED } else { MUTED };
            let mut chart = ChartBuilder::on(area)
                .margin(plot::MARGIN_INSET)
                .margin_right(plot::MARGIN_RIGHT)
                .caption(
                    format!("{}: {}", run_label(label), gait_short(*gait)),
                    plot::small_font().color(if *conv { &CONVERGED } else { &STABLE }),
                )
                .x_label_area_size(plot::X_AREA_SMALL)
                .y_label_area_size(plot::Y_AREA_SMALL)
                .build_cartesian_2d(
                    plot::axis(0.0..self.episodes.max(2) as f64)?,
                    plot::axis(yr.clone())?,
                )
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(3)
                .y_labels(4)
                .x_label_formatter(&plot::tick_int)
                .y_label_formatter(&plot::tick_int)
                .x_desc("episode")
                .y_desc("avg reward")
                .axis_desc_style(plot::small_font())
                .label_style(plot::small_font())
                .draw()
                .map_err(perr)?;
            plot::polyline(
                &mut chart,
                pts.iter().copied(),
                plot::line(colour, if *conv { plot::LINE } else { plot::THIN }),
            )?;
        }
        Ok(())
    }
}

/// The hyperparameter grid as a table: one 3 x 3 block (noise x discount) per learning rate,
/// each cell the run's greedy gait and final running average, coloured by its outcome; the
/// colours' legend in a strip under the title, above the blocks.
pub struct TableFigure<'a> {
    pub runs: Vec<&'a RunResult>,
    pub by_lr: Vec<Group>,
    pub episodes: usize,
}

/// The table's width (px at 1x): three blocks of three columns.
const TABLE_WIDTH: u32 = 1350;

/// A row of cells (px): three lines of text.
const TABLE_CELL_HEIGHT: i32 = 105;

/// Room under the last row of cells (px).
const TABLE_BOTTOM: u32 = 20;

impl TableFigure<'_> {
    /// Its size in pixels: the title and legend strips, the blocks' headers, three rows of cells
    /// and a margin, so no band is left empty under the blocks.
    pub fn pixels(&self) -> (u32, u32) {
        let legend_rows = table_legend().rows(TABLE_WIDTH - 16);
        let strips = plot::TITLE_ROW + legend_rows * plot::LEGEND_ROW + 6;
        let cells = TABLE_TOP as u32 + NOISE.len() as u32 * TABLE_CELL_HEIGHT as u32;
        (TABLE_WIDTH, strips + cells + TABLE_BOTTOM)
    }
}

/// The colours' legend of the table.
fn table_legend() -> plot::Legend {
    let mut legend = plot::Legend::new();
    for (name, converged, gait) in TABLE_LEGEND {
        legend.push(plot::Mark::Swatch(gait_colour(converged, gait)), name);
    }
    legend
}

fn gait_colour(converged: bool, gait: GaitKind) -> RGBColor {
    // Converged: green; the rest pale and distinct from it (no second green).
    if converged {
        return plot::PALE[2];
    }
    match gait {
        GaitKind::AlternatingPeriodic => plot::PALE[3],
        GaitKind::TwoLeggedIrregular => plot::PALE[0],
        GaitKind::OneLegged => plot::PALE[1],
        GaitKind::NoLocomotion => plot::PALE[5],
    }
}

fn cell_colour(r: Option<&RunResult>) -> RGBColor {
    r.map_or(plot::PAPER, |r| gait_colour(r.converged, r.greedy.gait))
}

/// The colours of the table's cells, as its legend names them: (name, converged, gait).
const TABLE_LEGEND: [(&str, bool, GaitKind); 5] = [
    ("converged", true, GaitKind::AlternatingPeriodic),
    (
        "alternating, not settled",
        false,
        GaitKind::AlternatingPeriodic,
    ),
    ("two-legged irregular", false, GaitKind::TwoLeggedIrregular),
    ("one-legged", false, GaitKind::OneLegged),
    ("no locomotion", false, GaitKind::NoLocomotion),
];

/// The top of the table's cells below the title and legend strips: room for each block's title
/// and its column headers.
const TABLE_TOP: i32 = 62;

/// The centre of column `j` of a block of the table starting at `x0`.
fn column_centre(x0: i32, cell_w: i32, j: usize) -> i32 {
    x0 + j as i32 * cell_w + cell_w / 2
}

impl Figure for TableFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        use plotters::style::text_anchor::{HPos, Pos, VPos};
        let (w, _) = root.dim_in_pixel();
        let w = w as i32;
        // The title, then the colours' legend in a strip under it, then the blocks.
        let rest = plot::title_strip(
            root,
            &format!(
                "Hyperparameter study, {} episodes per run: greedy gait and final running average of each run",
                self.episodes
            ),
        )?;
        let root = plot::legend_strip(&rest, &table_legend())?;
        let block_w = (w - 60) / 3;
        let (cell_w, cell_h) = ((block_w - 90) / 3, TABLE_CELL_HEIGHT);
        // The top of the cells, under each block's title and column headers.
        let y0 = TABLE_TOP;
        for (b, &lr) in LEARNING_RATE.iter().enumerate() {
            let x0 = 30 + b as i32 * block_w + 80;
            let g = self.by_lr.get(b);
            let paper = if b == 0 { " (paper: 0 of 9)" } else { "" };
            root.draw(&Text::new(
                format!(
                    "learning rate {lr:e}: {} of {} converged{paper}",
                    g.map_or(0, |g| g.converged),
                    g.map_or(0, |g| g.runs)
                ),
                (x0 - 40, y0 - 50),
                plot::text_font(),
            ))
            .map_err(perr)?;
            // The column headers: "discount" where the row labels are, each value centred on its
            // column ("discount = 0.99" a column ran past the grid's right edge).
            let header_y = y0 - 22 + 7;
            let centred = |h: HPos| plot::text_font().pos(Pos::new(h, VPos::Center));
            root.draw(&Text::new(
                "discount",
                (x0 - 70, header_y),
                centred(HPos::Left),
            ))
            .map_err(perr)?;
            for (j, d) in DISCOUNT.iter().enumerate() {
                root.draw(&Text::new(
                    plot::tick(d),
                    (column_centre(x0, cell_w, j), header_y),
                    centred(HPos::Center),
                ))
                .map_err(perr)?;
            }
            for (i, n) in NOISE.iter().enumerate() {
                let yc = y0 + i as i32 * cell_h;
                root.draw(&Text::new(
                    format!("σ = {n}"),
                    (x0 - 70, yc + cell_h / 2 - 7),
                    plot::text_font(),
                ))
                .map_err(perr)?;
                for (j, d) in DISCOUNT.iter().enumerate() {
                    let run = self.runs.iter().copied().find(|r| {
                        let s = &r.spec.settings;
                        s.noise_sigma == *n && s.discount == *d && s.actor_lr == lr
                    });
                    let xc = x0 + j as i32 * cell_w;
                    let rect = [(xc, yc), (xc + cell_w, yc + cell_h)];
                    root.draw(&Rectangle::new(rect, cell_colour(run).filled()))
                        .map_err(perr)?;
                    root.draw(&Rectangle::new(rect, STABLE.stroke_width(plot::THIN)))
                        .map_err(perr)?;
                    let lines = match run {
                        Some(r) => vec![
                            gait_short(r.greedy.gait).to_string(),
                            format!("avg {}", num(r.final_average)),
                            if r.converged {
                                "converged".into()
                            } else {
                                String::new()
                            },
                        ],
                        None => vec!["not run".into()],
                    };
                    for (k, l) in lines.iter().enumerate() {
                        root.draw(&Text::new(
                            l.clone(),
                            (xc + 8, yc + 14 + 26 * k as i32),
                            plot::text_font(),
                        ))
                        .map_err(perr)?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// Two decimals, or "-" when not finite.
fn num(x: f64) -> String {
    plot::num(x, 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wide_groups_wrap_into_rows_that_keep_their_columns() {
        // The hyperparameter study: 27 runs, 9 a setting of the noise; 3 a row.
        let (cols, rows, cells) = grid(9, 27);
        assert_eq!((cols, rows), (3, 9));
        assert_eq!(cells[9], (3, 0));
        // Ten seeds a weighting: two rows of five, seed r in column r mod 5.
        let (cols, rows, cells) = grid(10, 30);
        assert_eq!((cols, rows), (5, 6));
        assert!(cells.iter().enumerate().all(|(i, c)| c.1 == (i % 10) % 5));
        assert_eq!(cells[10], (2, 0));
        // Seven seeds: rows of four and three; each group starts a row.
        let (cols, rows, cells) = grid(7, 21);
        assert_eq!((cols, rows), (4, 6));
        assert_eq!(cells[6], (1, 2));
        assert_eq!(cells[7], (2, 0));
        // A short study keeps its one row; a narrow group is left as it is.
        assert_eq!(grid(10, 3).0, 3);
        assert_eq!(grid(5, 12).0, 5);
        assert_eq!(grid(1, 1), (1, 1, vec![(0, 0)]));
    }

    #[test]
    fn a_curve_grid_is_at_most_1800_pixels_wide() {
        for (group, n) in [(9, 27), (10, 30), (7, 21), (20, 60), (13, 13), (6, 6)] {
            let fig = CurvesFigure {
                title: "t".into(),
                key: "k".into(),
                panels: (0..n)
                    .map(|i| {
                        let pts = (1..=50).map(|e| (e as f64, (e + i) as f64)).collect();
                        (format!("run {i}"), pts, i % 2 == 0, GaitKind::OneLegged)
                    })
                    .collect(),
                cols: group,
                episodes: 50,
                y: (0.0, 100.0),
            };
            let (w, h) = fig.pixels();
            assert!(w <= 1800, "{group} a group: {w} px wide");
            // Panels keep their size (text at style::SMALL stays in them).
            let (cols, rows, _) = fig.grid();
            assert!(w / cols as u32 >= PANEL.0 && (h - 60) / rows as u32 >= PANEL.1);
            let svg = crate::to_svg(&crate::Sized(&fig, (w, h))).unwrap();
            assert!(svg.contains(&format!("run {}", n - 1)));
        }
    }

    /// The integer attribute `name` of an SVG tag.
    fn attr(tag: &str, name: &str) -> i32 {
        let at = tag.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        tag[at..].split('"').next().unwrap().parse().unwrap()
    }

    /// The table with no runs, as the layout tests draw it.
    fn empty_table() -> TableFigure<'static> {
        TableFigure {
            runs: Vec::new(),
            by_lr: Vec::new(),
            episodes: 5000,
        }
    }

    /// Each text of an SVG: the x and y of its tag and its content.
    fn texts(svg: &str) -> Vec<(i32, i32, String)> {
        let lines: Vec<&str> = svg.lines().collect();
        (1..lines.len())
            .filter(|&i| lines[i - 1].trim_start().starts_with("<text"))
            .map(|i| {
                let tag = lines[i - 1];
                (attr(tag, "x"), attr(tag, "y"), lines[i].trim().to_string())
            })
            .collect()
    }

    #[test]
    fn the_table_legend_is_one_row_between_the_title_and_the_blocks() {
        let fig = empty_table();
        let (w, h) = fig.pixels();
        let t = texts(&crate::to_svg(&crate::Sized(&fig, (w, h))).unwrap());
        let box_of = |font: TextStyle, s: &str| {
            let (bw, bh) = font.font.box_size(s).unwrap();
            (bw as i32, bh as i32)
        };
        // The title's top is its y; the blocks' titles too.
        let title = t
            .iter()
            .find(|x| x.2.starts_with("Hyperparameter study"))
            .unwrap();
        let title_bottom = title.1 + box_of(plot::title_font(), &title.2).1;
        let blocks: Vec<i32> = t
            .iter()
            .filter(|x| x.2.starts_with("learning rate"))
            .map(|x| x.1)
            .collect();
        assert_eq!(blocks.len(), 3);
        let blocks_top = *blocks.iter().min().unwrap();
        // The legend's entries are centred on their y.
        let mut entries: Vec<(i32, i32, i32)> = TABLE_LEGEND
            .iter()
            .map(|&(name, _, _)| {
                let at: Vec<&(i32, i32, String)> = t.iter().filter(|x| x.2 == name).collect();
                assert_eq!(at.len(), 1, "{name}");
                let (tw, th) = box_of(plot::text_font(), name);
                let (x, y) = (at[0].0, at[0].1);
                assert!(
                    y - th / 2 > title_bottom && y + th / 2 < blocks_top,
                    "{name} at y = {y}: title ends at {title_bottom}, blocks start at {blocks_top}"
                );
                (x, x + tw, y)
            })
            .collect();
        assert!(entries.iter().all(|e| e.2 == entries[0].2), "one row");
        entries.sort();
        for pair in entries.windows(2) {
            // The next entry's mark sits 30 px before its text.
            assert!(pair[0].1 < pair[1].0 - 30, "{pair:?}");
        }
        assert!(entries.last().unwrap().1 < w as i32);
    }

    #[test]
    fn the_table_ends_a_margin_under_its_last_row_of_cells() {
        // At a fixed 1350 x 500 the blocks left a 60 px band empty under them.
        let fig = empty_table();
        let (w, h) = fig.pixels();
        assert_eq!(w, TABLE_WIDTH);
        let svg = crate::to_svg(&crate::Sized(&fig, (w, h))).unwrap();
        // The cells' outlines: black rectangles as tall as a row (the legend's swatches are
        // smaller, the background larger).
        let bottoms: Vec<i32> = svg
            .lines()
            .filter(|l| l.trim_start().starts_with("<rect") && l.contains("stroke=\"#000000\""))
            .filter(|l| (attr(l, "height") - TABLE_CELL_HEIGHT).abs() <= 1)
            .map(|l| attr(l, "y") + attr(l, "height"))
            .collect();
        assert_eq!(bottoms.len(), 27, "3 blocks of 3 x 3 cells");
        let last = *bottoms.iter().max().unwrap();
        assert!(
            (h as i32 - TABLE_BOTTOM as i32 - last).abs() <= 1,
            "the cells end at {last} of {h} px"
        );
    }

    #[test]
    fn the_table_headers_fit_their_columns() {
        let fig = empty_table();
        let (w, h) = fig.pixels();
        let svg = crate::to_svg(&crate::Sized(&fig, (w, h))).unwrap();
        assert!(!svg.contains("discount = "));
        // As draw lays the blocks out.
        let block_w = (w as i32 - 60) / 3;
        let cell_w = (block_w - 90) / 3;
        let font = plot::text_font();
        let lines: Vec<&str> = svg.lines().collect();
        for (j, d) in DISCOUNT.iter().enumerate() {
            let label = plot::tick(d);
            let (tw, _) = font.font.box_size(&label).unwrap();
            assert!(
                tw as i32 <= cell_w - 8,
                "{label}: {tw} px in a {cell_w} px column"
            );
            // Centred on its column in each of the three blocks.
            let xs: Vec<i32> = (1..lines.len())
                .filter(|&i| lines[i].trim() == label)
                .map(|i| {
                    let tag = lines[i - 1];
                    assert!(tag.contains("text-anchor=\"middle\""), "{tag}");
                    attr(tag, "x")
                })
                .collect();
            let want: Vec<i32> = (0..3)
                .map(|b| column_centre(30 + b * block_w + 80, cell_w, j))
                .collect();
            assert_eq!(xs, want, "{label}");
        }
        assert_eq!(svg.matches(">\ndiscount\n<").count(), 3);
    }
}
