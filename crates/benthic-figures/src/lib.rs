//! Every figure of benthic, drawn from result types ("recipes over results") in one style.
//!
//! A figure is a value built from a result (`BifurcationFigure::new(&diagram, 3.0)`) that can draw
//! itself on any plotters backend. It is rendered to an SVG string ([`to_svg`], text as text), to
//! PNG bytes ([`to_png`]: that SVG rasterised by resvg at twice the size, anti-aliased, with the
//! DejaVu fonts embedded in the crate, so no system fonts are needed), to an RGB buffer ([`to_rgb`], for Python's `render()`), or saved as both SVG
//! and PNG with [`save`]. Colours, fonts and sizes come from [`style`] alone. Nothing here touches
//! the file system except [`save`] (feature `files`), so the crate builds for the browser.
//!
//! ```
//! use benthic_figures::{bifurcation::DiagramFigure, to_svg};
//! let d = benthic_tasks::bifurcation::run(&Default::default()).unwrap();
//! let svg = to_svg(&DiagramFigure::new(&d, 3.0)).unwrap();
//! assert!(svg.starts_with("<svg"));
//! ```

#![forbid(unsafe_code)]

pub mod basins;
pub mod bifurcation;
pub mod cobweb;
pub mod drag;
#[cfg(feature = "kinematics")]
pub mod kinematics;
#[cfg(feature = "learning")]
pub mod learning;
pub mod orbit_diagram;
#[cfg(feature = "robot")]
pub mod robot;
pub mod simulate;
#[cfg(feature = "learning")]
pub mod study;
pub mod style;
pub mod two_param;
pub mod walker;

use plotters::coord::Shift;
use plotters::prelude::*;

/// A figure could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The result has nothing to draw, or a non-finite range.
    #[error("cannot draw {what}: {why}")]
    Data {
        /// The figure.
        what: &'static str,
        /// What is wrong with its data.
        why: String,
    },
    /// The figure could not be encoded or written.
    #[error("{0}")]
    Output(String),
}

/// The result type of the crate.
pub type Result<T, E = FigureError> = std::result::Result<T, E>;

/// A figure that can draw itself on any backend.
pub trait Figure {
    /// Draws the figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;

    /// Its size in pixels at 1x.
    fn size(&self) -> (u32, u32) {
        style::SIZE
    }
}

/// The figure as an SVG document.
pub fn to_svg<F: Figure>(fig: &F) -> Result<String> {
    // Text is laid out with the embedded font's metrics in SVG too.
    style::register_fonts();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(style::perr)?;
        fig.draw(&root)?;
        root.present().map_err(style::perr)?;
    }
    Ok(svg)
}

/// The figure as a packed RGB buffer of exactly its size (`size.0 * size.1 * 3` bytes): what
/// Python's `render()` and Gymnasium's `rgb_array` frames promise.
pub fn to_rgb<F: Figure>(fig: &F) -> Result<(Vec<u8>, (u32, u32))> {
    to_rgb_scaled(fig, 1.0)
}

/// The figure as a packed RGB buffer at `scale` times its size: the SVG rasterised by resvg,
/// anti-aliased, with text laid out from the embedded DejaVu fonts. (Plotters' own bitmap text
/// truncates each glyph's offset toward zero, which lifts a '.' by a pixel off the baseline at
/// small sizes: "6·47". resvg places glyphs on the baseline.)
pub fn to_rgb_scaled<F: Figure>(fig: &F, scale: f32) -> Result<(Vec<u8>, (u32, u32))> {
    use resvg::{tiny_skia, usvg};
    let svg = to_svg(fig)?;
    let opt = raster_options();
    let tree = usvg::Tree::from_str(&svg, opt).map_err(|e| FigureError::Draw(e.to_string()))?;
    let (w, h) = fig.size();
    let size = (
        (w as f32 * scale).round() as u32,
        (h as f32 * scale).round() as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(size.0, size.1).ok_or(FigureError::Data {
        what: "figure",
        why: format!("cannot make a {} x {} image", size.0, size.1),
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    // Opaque on white: dropping alpha leaves the colours.
    let rgb = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok((rgb, size))
}

/// The rasteriser's options with the embedded fonts, built once.
fn raster_options() -> &'static resvg::usvg::Options<'static> {
    static OPT: std::sync::OnceLock<resvg::usvg::Options<'static>> = std::sync::OnceLock::new();
    OPT.get_or_init(|| {
        let mut opt = resvg::usvg::Options {
            font_family: style::FONT_NAME.to_string(),
            ..Default::default()
        };
        let db = opt.fontdb_mut();
        for f in style::font_data() {
            db.load_font_data(f.to_vec());
        }
        db.set_sans_serif_family(style::FONT_NAME);
        opt
    })
}

/// The figure as PNG bytes at [`style::PNG_SCALE`] times its size.
pub fn to_png<F: Figure>(fig: &F) -> Result<Vec<u8>> {
    let (buf, size) = to_rgb_scaled(fig, style::PNG_SCALE)?;
    encode_png(&buf, size)
}

/// Encodes an RGB buffer as PNG.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc
            .write_header()
            .map_err(|e| FigureError::Output(e.to_string()))?;
        w.write_image_data(rgb)
            .map_err(|e| FigureError::Output(e.to_string()))?;
    }
    Ok(out)
}

/// Saves `fig` as `<stem>.svg` and `<stem>.png` (each written atomically); returns both paths.
#[cfg(feature = "files")]
pub fn save<F: Figure>(fig: &F, stem: &std::path::Path) -> Result<Vec<std::path::PathBuf>> {
    let svg_path = stem.with_extension("svg");
    let png_path = stem.with_extension("png");
    let out = |e: benthic_io::IoError| FigureError::Output(e.to_string());
    benthic_io::write_atomic(&svg_path, to_svg(fig)?.as_bytes()).map_err(out)?;
    benthic_io::write_atomic(&png_path, &to_png(fig)?).map_err(out)?;
    Ok(vec![svg_path, png_path])
}

/// A figure at another size than its own.
pub struct Sized<'a, F>(pub &'a F, pub (u32, u32));

impl<F: Figure> Figure for Sized<'_, F> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        self.0.draw(root)
    }
    fn size(&self) -> (u32, u32) {
        self.1
    }
}
