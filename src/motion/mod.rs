//! Motion clips in and out of the service (docs/ARCHITECTURE.md "Module map").
//!
//! - [`bvh`]: Biovision Hierarchy files — parse any rig ([`bvh::parse`], [`bvh::BvhImport`]
//!   for units and axes), write canonical clips ([`bvh::write_canonical`]).
//! - [`clip`]: format-neutral clips — [`clip::MotionClip`] (world transforms of any source rig)
//!   mapped onto the canonical skeleton with a rest-pose correction, and
//!   [`clip::CanonicalClip`] (canonical local poses).
//! - [`json`]: the JSON clip format of canonical poses.
//! - [`gltf_in`], [`fbx_in`]: skinned, animated skeletons in glTF/GLB and FBX files as
//!   [`clip::MotionClip`]s ([`anim_file`]: their shared error and sampling rules).
//! - [`gltf_out`]: a canonical clip as a skinned, animated GLB with the furniture.
//! - [`limits`], [`hierarchy`]: plausibility checks on client motion and skeletons.
//!
//! Pure and synchronous, like `skeleton`: no I/O beyond the `Write` the caller hands in.

pub mod anim_file;
pub mod bvh;
pub mod clip;
pub mod euler;
pub mod fbx_in;
pub mod gltf_in;
pub mod gltf_out;
pub mod gltf_rig;
pub mod hierarchy;
pub mod json;
pub mod limits;
pub mod rig;
pub mod rig_pose;

/// Cases for a property test: `PROPTEST_CASES` when set (long runs), else `default` (CI).
#[cfg(test)]
pub(crate) fn proptest_cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[cfg(test)]
mod anim_tests;
#[cfg(test)]
mod gltf_rig_tests;
#[cfg(test)]
mod mapping_tests;
#[cfg(test)]
mod tests;
