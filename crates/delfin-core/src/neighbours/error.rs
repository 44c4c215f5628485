//! Why particles cannot be binned into a cell grid.

/// Error raised when the box is too small for the search radius under periodicity.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxTooSmall {
    /// Axis at fault.
    pub axis: usize,
    /// Box length along it.
    pub length: f64,
    /// Search radius.
    pub radius: f64,
}

impl std::fmt::Display for BoxTooSmall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "periodic axis {} has length {} but must be at least twice the neighbour radius {}",
            self.axis, self.length, self.radius
        )
    }
}

impl std::error::Error for BoxTooSmall {}

/// The most cells a grid may have for `n` particles: far more than a run whose particles stay
/// in its box ever needs, and few enough to allocate.
pub(super) fn max_cells(n: usize) -> f64 {
    64.0 * n as f64 + (1u64 << 22) as f64
}

/// Why the particles cannot be binned into a cell grid.
#[derive(Debug, Clone, PartialEq)]
pub enum GridError {
    /// A periodic box is too small for the search radius.
    BoxTooSmall(BoxTooSmall),
    /// The particles spread over more cells than a grid may have (64 per particle plus
    /// 2²²): a particle far outside the box, or at a non-finite position.
    TooManyCells {
        /// The cells their bounding box would need (may be infinite or NaN).
        cells: f64,
        /// The particles.
        particles: usize,
    },
}

impl std::fmt::Display for GridError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GridError::BoxTooSmall(b) => b.fmt(f),
            GridError::TooManyCells { cells, particles } => write!(
                f,
                "{particles} particles spread over {cells:.3e} cells of the neighbour grid: a particle has left the box or is not finite"
            ),
        }
    }
}

impl std::error::Error for GridError {}

impl From<BoxTooSmall> for GridError {
    fn from(b: BoxTooSmall) -> Self {
        GridError::BoxTooSmall(b)
    }
}
