//! ParaView snapshots of the fluid, shared by every run driver: velocity, pressure, density,
//! vorticity (SPH curl over the fluid, `analysis::vorticity_2d`) and the stable identifiers.

use crate::case::error::CaseError;
use delfin_core::Simulation;
use delfin_io::vtk::PointData;
use std::path::Path;

/// The fluid's vorticity ω = ∂v/∂x − ∂u/∂y at every particle.
pub fn fluid_vorticity(sim: &Simulation<2>) -> Vec<f64> {
    let f = &sim.fluid;
    let prm = sim.scheme().parameters();
    let volume: Vec<f64> = f.mass.iter().zip(&f.density).map(|(m, r)| m / r).collect();
    crate::numerics::analysis::vorticity_2d(
        &sim.domain,
        &f.position,
        &f.velocity,
        &volume,
        prm.kernel,
        prm.h(),
    )
}

/// Writes the fluid of `sim` to the `.vtu` file `path` (atomically).
pub fn write_fluid(path: &Path, sim: &Simulation<2>) -> Result<(), CaseError> {
    let f = &sim.fluid;
    let vorticity = fluid_vorticity(sim);
    let mut data = PointData::new()
        .vector("velocity", &f.velocity)
        .scalar("pressure", &f.pressure)
        .scalar("density", &f.density)
        .scalar("vorticity", &vorticity);
    data.ids = Some(("id", &f.id));
    data.time = Some(sim.time());
    delfin_io::vtk::write_points(path, &f.position, &data).map_err(CaseError::io(path))
}
