//! The dataset writer (docs/DATA.md "Files"): safetensors shards plus `manifest.json`, every tensor
//! computed by `sensing`. Deterministic: the same config gives the same bytes (clips are made in
//! parallel but collected in index order; each clip's RNG is seeded from the run seed and the
//! clip's index alone). Shards are written under a temporary name and renamed when complete;
//! the manifest is written last, so an interrupted run never looks complete.
//!
//! - `generate`: clips made in parallel, accepted in index order, and the regeneration of the
//!   test and paired splits that evaluation uses;
//! - `shard`: the safetensors shard writer and the output directory;
//! - `manifest`: `manifest.json`, the contract with the training package.

mod generate;
mod manifest;
mod shard;

pub use generate::{
    Progress, Regenerated, generate, regenerate_pairs, regenerate_test, varied_pairs,
};

use super::check::ClipReport;
use super::furniture::{Layout, LayoutKind};
use super::motion::perform::Clip;
use crate::synth::script::{Activity, Posture, Script};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Dataset format name and version written into the manifest.
pub const FORMAT: &str = "interfacerays-dataset";
pub const FORMAT_VERSION: u32 = 1;
/// Frames per second of every clip.
pub const FPS: f32 = 30.0;
/// Attempts per clip before it is dropped.
pub const MAX_ATTEMPTS: u32 = 12;

#[derive(Clone, Debug)]
pub struct DatasetConfig {
    pub out: PathBuf,
    /// Training split length, hours (> 0).
    pub hours: f32,
    /// Test split length, minutes (≥ 0).
    pub test_minutes: f32,
    /// Paired source/target clips for evaluation.
    pub paired: usize,
    pub seed: u64,
    pub shard_frames: usize,
    /// Overwrite an existing, non-empty output directory.
    pub force: bool,
    /// Perform every script in a drawn style (docs/DATA.md "Variety"); off, the clips are the
    /// script average, as the shipped models were trained on.
    pub variety: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    #[error("--hours must be > 0 (got {0})")]
    Hours(f32),
    #[error("--test-minutes must be ≥ 0 (got {0})")]
    TestMinutes(f32),
    #[error("--shard-frames must be ≥ 1")]
    ShardFrames,
    #[error("{0} exists and is not empty: pass --force to overwrite")]
    NotEmpty(PathBuf),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("writing {path}: {message}")]
    Write { path: PathBuf, message: String },
    #[error("could not make clip {index} of split {split} in {attempts} attempts ({reasons:?})")]
    GaveUp {
        split: String,
        index: usize,
        attempts: u32,
        reasons: Vec<String>,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> DatasetError + '_ {
    move |source| DatasetError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// One clip's entry in the manifest.
#[derive(Clone, Debug, Serialize)]
pub struct ClipMeta {
    pub id: u32,
    pub split: &'static str,
    pub layout: LayoutKind,
    pub layout_params: super::furniture::LayoutParams,
    pub script: Script,
    pub posture: Posture,
    pub activities: Vec<Activity>,
    pub adaptations: Vec<String>,
    pub height: f32,
    pub frames: usize,
    /// Index of the clip's first frame within its split.
    pub first_frame: usize,
    pub attempts: u32,
    pub report: ClipReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pair: Option<PairMeta>,
}

impl ClipMeta {
    /// The manifest entry of a clip made from `script` in `layout` (id and first frame are set
    /// when it is recorded).
    #[allow(clippy::too_many_arguments)]
    fn new(
        split: &'static str,
        layout: &Layout,
        script: Script,
        bound: crate::synth::script::Bound,
        clip: &Clip,
        report: ClipReport,
        attempts: u32,
        pair: Option<PairMeta>,
    ) -> ClipMeta {
        ClipMeta {
            id: 0,
            split,
            layout: layout.kind,
            layout_params: layout.params.clone(),
            height: script.height,
            script,
            posture: bound.posture,
            activities: bound.activities,
            adaptations: bound.adaptations,
            frames: clip.len(),
            first_frame: 0,
            attempts,
            report,
            pair,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct PairMeta {
    pub pair_id: u32,
    pub role: &'static str,
    pub rule: String,
}

/// The script kind a clip counts under: layout + main activity.
pub fn script_kind(layout: LayoutKind, activities: &[Activity]) -> String {
    let main = activities.first().map_or("rest".to_string(), |a| {
        serde_json::to_value(a)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    });
    format!("{}/{}", layout.name(), main)
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct SplitSummary {
    pub clips: usize,
    pub frames: usize,
    pub seconds: f32,
    pub shards: Vec<ShardMeta>,
    /// Clips per script kind.
    pub per_kind: BTreeMap<String, usize>,
    /// Failed attempts by the first failing check (or bind error).
    pub rejected: BTreeMap<String, usize>,
    pub dropped: usize,
    pub plausibility: Plausibility,
}

/// Plausibility figures over the accepted clips of a split.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Plausibility {
    pub max_penetration: f32,
    pub mean_penetration: f32,
    pub max_foot_sliding: f32,
    pub mean_foot_sliding: f32,
    pub max_seat_gap: f32,
    pub min_contact_agreement: f32,
    pub mean_contact_agreement: f32,
}

#[derive(Clone, Debug, Serialize)]
pub struct ShardMeta {
    pub file: String,
    pub frames: usize,
    pub sha256: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub seed: u64,
    pub seconds_taken: f32,
    pub threads: usize,
    pub splits: BTreeMap<&'static str, SplitSummary>,
}

#[cfg(test)]
mod tests;
