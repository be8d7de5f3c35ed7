//! InterFaceRays: interaction-preserving retargeting of human–furniture motion
//! (Jin, Lee, Lee — InterFaceRays + Interaction Intensity Weights).
//!
//! The core (`skeleton`, `scene`, `sensing`) is pure and synchronous; pictures live in `render`.

pub mod cli;
pub mod eval;
pub mod infer;
pub mod motion;
pub mod render;
pub mod retarget;
pub mod scene;
pub mod sensing;
pub mod server;
pub mod skeleton;
pub mod solve;
pub mod synth;
