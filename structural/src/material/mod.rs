//! Constitutive models of the shell integration points: hardening laws, the plane-stress J2
//! return map, and erosion. Parameters are per part (one material per element batch), state is
//! per lane.

pub mod erosion;
pub mod hardening;
pub mod j2_plane_stress;
pub mod lane_hardening;

pub use hardening::Hardening;
