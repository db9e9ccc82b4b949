//! `benthic.figures.Figure`: a figure of `benthic-figures` drawn from a result, rendered on demand
//! to an SVG string, PNG bytes, an RGB array or a file. No drawing code here: every figure is a
//! recipe of `benthic-figures` over a task's result type.

use crate::convert::{number, value_err};
use benthic_figures::{Figure, FigureError, Sized};
use numpy::{IntoPyArray, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::PathBuf;
use std::sync::Arc;

/// What a figure is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// An SVG document.
    Svg,
    /// PNG bytes.
    Png,
    /// A packed RGB buffer.
    Rgb,
}

/// A rendered figure.
pub enum Rendered {
    /// SVG text.
    Svg(String),
    /// PNG bytes.
    Png(Vec<u8>),
    /// RGB bytes and their size.
    Rgb(Vec<u8>, (u32, u32)),
}

/// Draws a figure at `size` in `format`.
pub fn render<F: Figure>(
    fig: &F,
    format: Format,
    size: (u32, u32),
) -> Result<Rendered, FigureError> {
    let fig = Sized(fig, size);
    Ok(match format {
        Format::Svg => Rendered::Svg(benthic_figures::to_svg(&fig)?),
        Format::Png => Rendered::Png(benthic_figures::to_png(&fig)?),
        Format::Rgb => {
            let (buf, size) = benthic_figures::to_rgb(&fig)?;
            Rendered::Rgb(buf, size)
        }
    })
}

/// Draws the figure in a format at a size (a closure over the result it is drawn from).
pub type DrawFn = Arc<dyn Fn(Format, (u32, u32)) -> Result<Rendered, FigureError> + Send + Sync>;

/// A figure drawn from a result (`result.figure()`, `benthic.figures.bifurcation(d)`): render it
/// with `svg()`, `png()` or `rgb()`, or write it with `save(path)` (SVG or PNG by the extension).
/// Jupyter shows it inline.
#[pyclass(name = "Figure", module = "benthic._benthic", frozen)]
#[derive(Clone)]
pub struct PyFigure {
    /// The recipe's name (`"bifurcation"`, `"trajectory"`, ...).
    pub name: String,
    /// Size in pixels.
    pub size: (u32, u32),
    /// The drawing.
    pub draw: DrawFn,
}

impl PyFigure {
    /// A figure named `name` of `size` pixels.
    pub fn new(name: &str, size: (u32, u32), draw: DrawFn) -> Self {
        PyFigure {
            name: name.to_string(),
            size,
            draw,
        }
    }

    fn run(&self, py: Python<'_>, format: Format) -> PyResult<Rendered> {
        let (draw, size) = (self.draw.clone(), self.size);
        py.detach(move || draw(format, size)).map_err(value_err)
    }

    fn svg_text(&self, py: Python<'_>) -> PyResult<String> {
        match self.run(py, Format::Svg)? {
            Rendered::Svg(s) => Ok(s),
            _ => unreachable!("an SVG was asked for"),
        }
    }

    fn png_bytes(&self, py: Python<'_>) -> PyResult<Vec<u8>> {
        match self.run(py, Format::Png)? {
            Rendered::Png(b) => Ok(b),
            _ => unreachable!("a PNG was asked for"),
        }
    }
}

/// Checks a figure size.
pub fn check_size(width: u32, height: u32) -> PyResult<(u32, u32)> {
    if !(16..=8192).contains(&width) || !(16..=8192).contains(&height) {
        return Err(value_err(format!(
            "invalid figure size {width} x {height}: expected 16 to 8192 pixels each"
        )));
    }
    Ok((width, height))
}

#[pymethods]
impl PyFigure {
    /// The recipe's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// `(width, height)` in pixels.
    #[getter]
    fn size(&self) -> (u32, u32) {
        self.size
    }

    /// The same figure at another size (pixels).
    fn resized(
        &self,
        #[pyo3(from_py_with = number)] width: u32,
        #[pyo3(from_py_with = number)] height: u32,
    ) -> PyResult<Self> {
        Ok(PyFigure {
            size: check_size(width, height)?,
            ..self.clone()
        })
    }

    /// The figure as an SVG document (text stays text).
    fn svg(&self, py: Python<'_>) -> PyResult<String> {
        self.svg_text(py)
    }

    /// The figure as PNG bytes (fonts embedded, no system fonts needed).
    fn png<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let b = self.png_bytes(py)?;
        Ok(PyBytes::new(py, &b))
    }

    /// The figure as an `(height, width, 3)` uint8 array.
    fn rgb<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<u8>>> {
        match self.run(py, Format::Rgb)? {
            Rendered::Rgb(buf, (w, h)) => {
                let a = numpy::ndarray::Array3::from_shape_vec((h as usize, w as usize, 3), buf)
                    .map_err(value_err)?;
                Ok(a.into_pyarray(py))
            }
            _ => unreachable!("RGB was asked for"),
        }
    }

    /// Writes the figure to `path`: SVG for `.svg`, PNG for `.png` (written atomically, folders
    /// created). Returns the path.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<PathBuf> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let bytes = match ext.as_deref() {
            Some("svg") => self.svg_text(py)?.into_bytes(),
            Some("png") => self.png_bytes(py)?,
            _ => {
                return Err(value_err(format!(
                    "invalid figure path {}: expected a name ending in .svg or .png",
                    path.display()
                )))
            }
        };
        benthic_io::write_atomic(&path, &bytes).map_err(value_err)?;
        Ok(path)
    }

    fn _repr_svg_(&self, py: Python<'_>) -> PyResult<String> {
        self.svg_text(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "Figure({:?}, size=({}, {}))",
            self.name, self.size.0, self.size.1
        )
    }
}
