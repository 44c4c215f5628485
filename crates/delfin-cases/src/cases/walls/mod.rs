//! Cases with walls and bodies (`cavity`, `poiseuille`, `couette`, `hydrostatic`,
//! `cylinder`): one file each, with its parameters, set-up (fluid, ghosts, box, scheme),
//! monitor and validation study (the lattices and wall layers they share with the swimmer are
//! [`crate::numerics::geometry`]).

pub mod cavity;
pub mod channel;
pub mod channel_flow;
pub mod cylinder;
pub mod ghia;
pub mod hydrostatic;
