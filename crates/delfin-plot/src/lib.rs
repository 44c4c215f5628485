//! PNG figures for the delfin SPH solver: line charts (solution curves,
//! convergence plots), bar charts (timings, error summaries) and field pictures
//! of particle data (vorticity, pressure).
//!
//! Figures are 1200 × 800 px, drawn with plotters at twice that resolution and
//! averaged down (smooth, anti-aliased lines), with an embedded DejaVu Sans
//! font (`assets/`, with its licence) so that no system fonts are needed.
//! Files are written atomically ([`delfin_io::atomic_write`]).
//!
//! ```no_run
//! use delfin_plot::{line_chart, Chart, LineStyle, Series};
//! use std::path::Path;
//!
//! let chart = Chart {
//!     title: "Dam break: surge front".into(),
//!     x_label: "t √(g/H)".into(),
//!     y_label: "x / H".into(),
//!     log_y: false,
//! };
//! let sim = Series::new("δ⁺-SPH", vec![(0.0, 2.0), (1.0, 2.6), (2.0, 3.7)], LineStyle::Solid);
//! let exp = Series::new("experiment", vec![(0.5, 2.2), (1.5, 3.1)], LineStyle::Markers);
//! line_chart(Path::new("front.png"), &chart, &[sim, exp])?;
//! # Ok::<(), delfin_plot::PlotError>(())
//! ```
#![warn(missing_docs)]

mod animation;
mod axis;
mod bar;
mod colour;
mod field;
mod format;
mod frame;
mod layout;
mod line;
mod render;
mod stroke;

pub use animation::animate;
pub use bar::bar_chart;
pub use field::{field_image, ColourMap, FieldImage};
pub use line::line_chart;

/// Width of every figure in pixels.
pub const WIDTH: u32 = 1200;
/// Height of every figure in pixels.
pub const HEIGHT: u32 = 800;

/// How a [`Series`] is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LineStyle {
    /// A solid line: computed results.
    #[default]
    Solid,
    /// A dashed line: exact solutions and reference curves.
    Dashed,
    /// Markers without a connecting line: reference data points
    /// (experiments, published values).
    Markers,
    /// A solid line through a marker at each point: computed results at a few
    /// chosen parameter values (a sweep's runs).
    SolidMarkers,
}

/// One curve of a line chart.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend entry; series with an empty name get no legend entry.
    pub name: String,
    /// The `(x, y)` samples, drawn in the given order. Non-finite points (and,
    /// on a log axis, points with `y <= 0`) are skipped and break the line.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: LineStyle,
    /// Error bars: empty for none, else one half-length per point (a bar from `y − e` to
    /// `y + e`; a non-finite or non-positive `e` draws none).
    pub errors: Vec<f64>,
}

impl Series {
    /// Convenience constructor (no error bars).
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, style: LineStyle) -> Self {
        Self {
            name: name.into(),
            points,
            style,
            errors: Vec::new(),
        }
    }

    /// The series with error bars of half-lengths `errors`, one per point.
    pub fn with_errors(mut self, errors: Vec<f64>) -> Self {
        self.errors = errors;
        self
    }

    /// The error bar of point `k`, where it has one.
    fn error(&self, k: usize) -> Option<f64> {
        self.errors
            .get(k)
            .copied()
            .filter(|e| e.is_finite() && *e > 0.0)
    }
}

/// Titles and axis settings shared by both chart kinds.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    /// Title above the plot (may be empty).
    pub title: String,
    /// Label of the horizontal axis.
    pub x_label: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// Logarithmic vertical axis (decades labelled as powers of ten);
    /// non-positive values are left out.
    pub log_y: bool,
}

/// Why a figure could not be produced.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Writing the PNG file failed.
    #[error("cannot write figure: {0}")]
    Io(#[from] std::io::Error),
    /// plotters reported a drawing error.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The embedded font could not be loaded.
    #[error("embedded font could not be loaded")]
    Font,
    /// PNG encoding failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
    /// The data cannot be drawn (no particles, an empty window, …).
    #[error("invalid figure input: {0}")]
    Input(String),
}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for PlotError
{
    fn from(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        PlotError::Draw(e.to_string())
    }
}

impl From<png::EncodingError> for PlotError {
    fn from(e: png::EncodingError) -> Self {
        PlotError::Encode(e.to_string())
    }
}
