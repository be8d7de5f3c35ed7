//! Inference: the shipped ONNX decoders behind one batch API (paper §4, docs/ARCHITECTURE.md
//! "Inference").
//!
//! `retarget::Session` fills a [`Condition`] per frame from `sensing`; a [`Generator`] turns a
//! batch of them (rows from many sessions) into Ê^IIW and p̂^key. The only implementation that
//! ships is [`Models`] (ONNX on tract or native ONNX Runtime); the trait exists so the
//! server can batch across sessions and tests can count calls. Blocking: run it on a dedicated
//! thread pool, never on an async runtime thread.

pub mod batcher;
mod condition;
pub mod fold;
pub mod metadata;
pub mod onnx;
mod tract;

pub use condition::Condition;
pub use metadata::DecoderMeta;
pub use onnx::{Backend, Decoder, Input};

use crate::sensing::keypose::KEY_POSE_LEN;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Root velocities in the history h (paper §3.2), × (dx, dz, dyaw).
pub const ROOT_VEL_LEN: usize = crate::sensing::root::VELOCITY_HISTORY * 3;

#[derive(Debug, thiserror::Error)]
pub enum InferError {
    #[error("model directory {dir}: {msg}")]
    Models { dir: String, msg: String },
    #[error("model {file}: {msg}")]
    Model { file: String, msg: String },
    #[error("model {file}: {msg}")]
    Run { file: String, msg: String },
    #[error("inference backend: {0}")]
    Backend(String),
}

/// What the generators produce for one row.
#[derive(Clone, Debug)]
pub struct Generated {
    /// Ê^IIW, 540 × 6 in [0, 1]; empty for variants without an IIW generator.
    pub iiw: Vec<f32>,
    /// p̂^key, 15 × 9 in the root frame.
    pub key_pose: [f32; KEY_POSE_LEN],
}

impl Default for Generated {
    fn default() -> Self {
        Generated {
            iiw: Vec::new(),
            key_pose: [0.0; KEY_POSE_LEN],
        }
    }
}

/// One frame through a batched generator: its condition in, what the generators made of it
/// out. Rows travel boxed to the batch and back, so both buffers are reused frame after frame
/// (a streamed session owns one: `retarget::Session::take_row`).
#[derive(Debug, Default)]
pub struct Row {
    pub condition: Condition,
    pub generated: Generated,
}

/// What a loaded model set is (for `/v1/info`, logs, and what Session must compute).
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub dir: PathBuf,
    pub variant: String,
    pub backend: &'static str,
    pub iiw: Option<DecoderMeta>,
    pub key_pose: DecoderMeta,
    /// Inputs the key-pose decoder (and IIW decoder, if any) read: Session skips the rest.
    pub needs_rays: bool,
    pub needs_voxel: bool,
    pub needs_cylinder: bool,
    pub iiw_latent: usize,
    pub key_latent: usize,
}

/// Batch API over rows from any number of sessions. Blocking.
pub trait Generator: Send + Sync {
    fn info(&self) -> &ModelInfo;
    /// `out` is resized to `rows.len()`; row i answers `rows[i]`.
    fn generate(&self, rows: &[&Condition], out: &mut Vec<Generated>) -> Result<(), InferError>;
}

/// The shipped decoders of one variant: `iiw.onnx` (absent for Ours-IL and the sensor baselines)
/// and `keypose.onnx` in one directory.
pub struct Models {
    info: ModelInfo,
    iiw: Option<Decoder>,
    key_pose: Decoder,
    /// Both decoders' outputs for the batch being run, reused across batches.
    outputs: Mutex<Outputs>,
}

#[derive(Default)]
struct Outputs {
    iiw: Vec<f32>,
    key_pose: Vec<f32>,
}

pub const IIW_FILE: &str = "iiw.onnx";
pub const KEY_POSE_FILE: &str = "keypose.onnx";

impl Models {
    pub fn load(dir: &Path, backend: &Backend) -> Result<Models, InferError> {
        let d = dir.display().to_string();
        if !dir.is_dir() {
            return Err(InferError::Models {
                dir: d,
                msg: "is not a directory".into(),
            });
        }
        let kp_path = dir.join(KEY_POSE_FILE);
        if !kp_path.is_file() {
            return Err(InferError::Models {
                dir: d,
                msg: format!("has no {KEY_POSE_FILE}"),
            });
        }
        let key_pose = Decoder::load(&kp_path, backend, "keypose")?;
        let wants_iiw = key_pose.needs(Input::Iiw);
        let iiw_path = dir.join(IIW_FILE);
        let iiw = match (wants_iiw, iiw_path.is_file()) {
            (true, true) => Some(Decoder::load(&iiw_path, backend, "iiw")?),
            (true, false) => {
                return Err(InferError::Models {
                    dir: d,
                    msg: format!("{KEY_POSE_FILE} takes Ê^IIW but there is no {IIW_FILE}"),
                });
            }
            (false, _) => None,
        };
        if let Some(i) = &iiw
            && i.meta.variant != key_pose.meta.variant
        {
            return Err(InferError::Models {
                dir: d,
                msg: format!(
                    "{IIW_FILE} is variant {} but {KEY_POSE_FILE} is variant {}",
                    i.meta.variant, key_pose.meta.variant
                ),
            });
        }
        let all = || iiw.iter().chain(std::iter::once(&key_pose));
        let info = ModelInfo {
            dir: dir.to_path_buf(),
            variant: key_pose.meta.variant.clone(),
            backend: backend.name(),
            iiw: iiw.as_ref().map(|i| i.meta.clone()),
            key_pose: key_pose.meta.clone(),
            needs_rays: all().any(|m| m.needs(Input::RayPos) || m.needs(Input::RayLabel)),
            needs_voxel: all().any(|m| m.needs(Input::Voxel)),
            needs_cylinder: all().any(|m| m.needs(Input::Cylinder)),
            iiw_latent: iiw.as_ref().map_or(0, |i| i.meta.latent_dim),
            key_latent: key_pose.meta.latent_dim,
        };
        Ok(Models {
            info,
            iiw,
            key_pose,
            outputs: Mutex::default(),
        })
    }

    pub fn iiw_decoder(&self) -> Option<&Decoder> {
        self.iiw.as_ref()
    }

    pub fn key_pose_decoder(&self) -> &Decoder {
        &self.key_pose
    }
}

impl Generator for Models {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn generate(&self, rows: &[&Condition], out: &mut Vec<Generated>) -> Result<(), InferError> {
        out.resize_with(rows.len(), Generated::default);
        let mut guard = self
            .outputs
            .lock()
            .map_err(|_| InferError::Backend("decoder outputs poisoned by a panic".into()))?;
        let Outputs { iiw, key_pose } = &mut *guard;
        iiw.clear();
        if let Some(d) = &self.iiw {
            d.run(rows, &[], |c| &c.z_iiw, iiw)?;
        }
        // Ê^IIW goes to the key-pose decoder as the IIW decoder wrote it, rows back to back.
        self.key_pose.run(rows, iiw, |c| &c.z_key, key_pose)?;
        let iiw_len = self.iiw.as_ref().map_or(0, |d| d.output_len);
        for (r, (g, kp)) in out
            .iter_mut()
            .zip(key_pose.chunks_exact(KEY_POSE_LEN))
            .enumerate()
        {
            g.iiw.clear();
            g.iiw
                .extend_from_slice(iiw.get(r * iiw_len..(r + 1) * iiw_len).unwrap_or(&[]));
            g.key_pose.copy_from_slice(kp);
        }
        Ok(())
    }
}
