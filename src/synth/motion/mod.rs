//! Scripted kinematic motion on the canonical skeleton (30 FPS): walking with planted feet,
//! sitting down and standing up, reaching for surfaces.

pub mod body;
pub mod curve;
pub mod gait;
pub mod ik;
pub mod perform;
pub mod plan;

#[cfg(test)]
mod tests;
