//! The cases, one folder a family: [`walls`] (cavity, channel flows, hydrostatic tank, towed
//! cylinder), [`taylor_green`] (the periodic vortex) and [`swimmer`] (the undulating foil,
//! towed and free). Each case is its parameters, set-up, monitor and, where it has one, its
//! study; it imports the layers below ([`crate::case`], [`crate::numerics`],
//! [`crate::driver`]) and no other family.

pub mod swimmer;
pub mod taylor_green;
pub mod walls;
