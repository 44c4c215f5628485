//! ParaView XML output of particle (point-cloud) data.
//!
//! * [`write_points`] writes one snapshot as a `.vtu` UnstructuredGrid with one
//!   `VTK_VERTEX` cell per particle and all arrays in raw appended binary.
//! * [`Collection`] maintains a `.pvd` file that lists the snapshots with their
//!   times, so ParaView opens the whole run as one time series.
//!
//! ```no_run
//! use delfin_io::vtk::{write_points, Collection, PointData};
//! use std::path::Path;
//!
//! let pos = vec![[0.0, 0.0], [0.1, 0.0]];
//! let rho = vec![1000.0, 1001.0];
//! let vel = vec![[1.0, 0.0], [0.5, 0.5]];
//! let ids = vec![0u64, 1];
//! let data = PointData::new()
//!     .scalar("density", &rho)
//!     .vector("velocity", &vel)
//!     .ids("id", &ids)
//!     .time(0.25);
//! write_points(Path::new("out/snap_000001.vtu"), &pos, &data)?;
//! let mut series = Collection::resume("out/run.pvd")?;
//! series.add(0.25, "snap_000001.vtu")?;
//! # Ok::<(), std::io::Error>(())
//! ```

mod pvd;
mod vtu;
mod xml;

pub use pvd::Collection;
pub use vtu::write_points;

/// The per-point arrays of one snapshot, borrowed from the caller.
///
/// Every array must have exactly one entry per point. Build it either with the
/// builder methods ([`PointData::scalar`], [`PointData::vector`], …) or as a
/// struct literal with `..Default::default()`.
///
/// In the file, scalars and vectors become `Float64` arrays, `ints` become
/// `Int64` arrays and `ids` becomes a `UInt64` array, all in the given order.
/// The first scalar and the first vector are marked as the active
/// `Scalars`/`Vectors` for ParaView.
#[derive(Debug, Clone, Default)]
pub struct PointData<'a> {
    /// Named scalar fields (e.g. density, pressure), one value per point.
    pub scalars: Vec<(&'a str, &'a [f64])>,
    /// Named 3-component vector fields (e.g. velocity). Use
    /// [`PointData::vector`] to pad 1-D/2-D vectors with zeros.
    pub vectors: Vec<(&'a str, Vec<[f64; 3]>)>,
    /// Named integer fields (e.g. particle kind), one value per point.
    pub ints: Vec<(&'a str, &'a [i64])>,
    /// Optional particle identifiers, written as a `UInt64` array.
    pub ids: Option<(&'a str, &'a [u64])>,
    /// Optional simulation time, written as the `TimeValue` field-data array
    /// (ParaView shows it when a single `.vtu` is opened without a `.pvd`).
    pub time: Option<f64>,
}

impl<'a> PointData<'a> {
    /// An empty set of arrays (only the positions are written).
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a scalar (`Float64`) array.
    pub fn scalar(mut self, name: &'a str, values: &'a [f64]) -> Self {
        self.scalars.push((name, values));
        self
    }

    /// Adds a vector array from `D`-component vectors (`D` ≤ 3), padding the
    /// missing components with zeros.
    ///
    /// # Panics
    /// If `D > 3`.
    pub fn vector<const D: usize>(mut self, name: &'a str, values: &[[f64; D]]) -> Self {
        self.vectors.push((name, pad3(values)));
        self
    }

    /// Adds an integer (`Int64`) array.
    pub fn int(mut self, name: &'a str, values: &'a [i64]) -> Self {
        self.ints.push((name, values));
        self
    }

    /// Sets the particle identifiers (`UInt64`).
    pub fn ids(mut self, name: &'a str, values: &'a [u64]) -> Self {
        self.ids = Some((name, values));
        self
    }

    /// Sets the simulation time stored in the file.
    pub fn time(mut self, time: f64) -> Self {
        self.time = Some(time);
        self
    }
}

/// Pads `D`-component vectors (`D` ≤ 3) to 3 components with zeros.
///
/// # Panics
/// If `D > 3`.
pub fn pad3<const D: usize>(values: &[[f64; D]]) -> Vec<[f64; 3]> {
    assert!(D <= 3, "VTK vectors have at most 3 components, got {D}");
    values
        .iter()
        .map(|v| {
            let mut out = [0.0; 3];
            out[..D].copy_from_slice(v);
            out
        })
        .collect()
}
