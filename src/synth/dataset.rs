//! The dataset writer (DESIGN §4): safetensors shards plus `manifest.json`, every tensor
//! computed by `sensing`. Deterministic: the same config gives the same bytes (clips are made in
//! parallel but collected in index order; each clip's RNG is seeded from the run seed and the
//! clip's index alone). Shards are written under a temporary name and renamed when complete;
//! the manifest is written last, so an interrupted run never looks complete.

use super::catalog::{sample_kind, sample_script};
use super::check::{ClipReport, check};
use super::features::{FrameFeatures, VELOCITY_HISTORY, clip_features};
use super::furniture::{Layout, LayoutKind, Split};
use super::motion::perform::{Clip, perform};
use super::pairs::{PAIR_RULES, PairRule};
use super::script::{Activity, Posture, Script, bind};
use crate::scene::{LABEL_COUNT, Label};
use crate::sensing::cylinder::CYLINDER_LEN;
use crate::sensing::keypose::KEY_JOINT_COUNT;
use crate::sensing::rays::{PATTERN, RAY_COUNT};
use crate::sensing::voxel::VOXEL_LEN;
use crate::skeleton::{CONTACT_SENSORS, EFFECTOR_COUNT, Effector, FRAME_DIM, Joint, KEY_JOINTS};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use safetensors::{Dtype, tensor::TensorView};
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
        bound: super::script::Bound,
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

/// A clip made and measured, with its features.
struct Made {
    meta: ClipMeta,
    features: Vec<FrameFeatures>,
    rejections: Vec<String>,
}

/// Seed for one attempt at one clip: the run seed mixed with the stream, index and attempt.
fn clip_seed(seed: u64, stream: u64, index: u64, attempt: u64) -> u64 {
    let mut h = Sha256::new();
    for v in [seed, stream, index, attempt] {
        h.update(v.to_le_bytes());
    }
    let d = h.finalize();
    u64::from_le_bytes(d[..8].try_into().expect("8 bytes"))
}

/// Bind, perform and check one script in one layout.
fn attempt(
    script: &Script,
    layout: &Layout,
) -> Result<(Clip, super::script::Bound, ClipReport, crate::scene::Scene), String> {
    let scene = layout.scene().map_err(|e| format!("scene: {e}"))?;
    let bound = bind(script, layout, &scene).map_err(|e| match e {
        super::script::BindError::NoRoomToStand => "bind_no_room".to_string(),
        super::script::BindError::Unreachable { .. } => "bind_unreachable".to_string(),
        other => format!("bind: {other}"),
    })?;
    let clip = perform(&bound.plan);
    let (report, _) = check(&clip, &scene);
    if let Some(r) = report.rejection() {
        return Err(r);
    }
    Ok((clip, bound, report, scene))
}

/// A clip as the dataset writer makes it, before its features are computed: what evaluation
/// regenerates (the shards hold features only, not poses or scenes).
pub struct Regenerated {
    /// Its manifest entry; `id` and `first_frame` are set by [`regenerate_test`] and
    /// [`regenerate_pairs`] to the position within the split, not the manifest's global id.
    pub meta: ClipMeta,
    pub layout: Layout,
    pub clip: Clip,
    pub scene: crate::scene::Scene,
    rejections: Vec<String>,
}

impl Regenerated {
    fn into_made(self) -> Made {
        let features = clip_features(&self.clip, &self.scene);
        Made {
            meta: self.meta,
            features,
            rejections: self.rejections,
        }
    }
}

fn make_single(seed: u64, split: Split, index: usize) -> Result<Regenerated, DatasetError> {
    let stream = if split == Split::Train { 1 } else { 2 };
    let mut rejections = Vec::new();
    // The layout kind is fixed per clip (not per attempt), so hard kinds keep their share of
    // the mix instead of being replaced by easy ones on retry.
    let kind = sample_kind(&mut ChaCha8Rng::seed_from_u64(clip_seed(
        seed,
        stream,
        index as u64,
        u64::MAX,
    )));
    for a in 0..MAX_ATTEMPTS {
        let mut rng = ChaCha8Rng::seed_from_u64(clip_seed(seed, stream, index as u64, a as u64));
        let layout = Layout::sample(kind, split, &mut rng);
        let script = sample_script(kind, split, &mut rng);
        match attempt(&script, &layout) {
            Ok((clip, bound, report, scene)) => {
                let meta = ClipMeta::new(
                    split_name(split),
                    &layout,
                    script,
                    bound,
                    &clip,
                    report,
                    a + 1,
                    None,
                );
                return Ok(Regenerated {
                    meta,
                    layout,
                    clip,
                    scene,
                    rejections,
                });
            }
            Err(r) => rejections.push(r),
        }
    }
    Err(DatasetError::GaveUp {
        split: split_name(split).into(),
        index,
        attempts: MAX_ATTEMPTS,
        reasons: rejections,
    })
}

fn make_pair(seed: u64, index: usize) -> Result<[Regenerated; 2], DatasetError> {
    let rule: PairRule = PAIR_RULES[index % PAIR_RULES.len()];
    let mut rejections = Vec::new();
    for a in 0..MAX_ATTEMPTS {
        let mut rng = ChaCha8Rng::seed_from_u64(clip_seed(seed, 3, index as u64, a as u64));
        let (src, dst) = rule.sample(&mut rng);
        let script = sample_script(src.kind, Split::Test, &mut rng);
        let s = attempt(&script, &src);
        let t = s.as_ref().ok().map(|_| attempt(&script, &dst));
        match (s, t) {
            (Ok(s), Some(Ok(t))) => {
                let out = [("source", src, s), ("target", dst, t)].map(
                    |(role, layout, (clip, bound, report, scene))| Regenerated {
                        meta: ClipMeta::new(
                            "paired",
                            &layout,
                            script.clone(),
                            bound,
                            &clip,
                            report,
                            a + 1,
                            Some(PairMeta {
                                pair_id: index as u32,
                                role,
                                rule: rule.name(),
                            }),
                        ),
                        layout,
                        clip,
                        scene,
                        rejections: Vec::new(),
                    },
                );
                let [mut first, second] = out;
                first.rejections = rejections;
                return Ok([first, second]);
            }
            (Err(r), _) | (_, Some(Err(r))) => rejections.push(r),
            (Ok(_), None) => unreachable!("target is attempted whenever the source succeeded"),
        }
    }
    Err(DatasetError::GaveUp {
        split: "paired".into(),
        index,
        attempts: MAX_ATTEMPTS,
        reasons: rejections,
    })
}

/// The test split that [`generate`] writes for `seed` and `test_minutes`, clip for clip in
/// manifest order (the same clips, layouts and poses; features are not computed), stopping
/// early after `max_clips` clips when given.
pub fn regenerate_test(
    seed: u64,
    test_minutes: f32,
    max_clips: Option<usize>,
) -> Result<Vec<Regenerated>, DatasetError> {
    if !test_minutes.is_finite() || test_minutes < 0.0 {
        return Err(DatasetError::TestMinutes(test_minutes));
    }
    let target = (test_minutes * 60.0 * FPS) as usize;
    let max_clips = max_clips.unwrap_or(usize::MAX);
    let batch = rayon::current_num_threads().max(1) * 2;
    let (mut out, mut frames, mut index) = (Vec::new(), 0usize, 0usize);
    // The same acceptance loop as `generate`: clips in index order while the split is short,
    // dropped clips skipped.
    while frames < target && out.len() < max_clips {
        let made: Vec<Result<Regenerated, DatasetError>> = (index..index + batch)
            .into_par_iter()
            .map(|i| make_single(seed, Split::Test, i))
            .collect();
        index += batch;
        for m in made {
            if frames >= target || out.len() >= max_clips {
                break;
            }
            match m {
                Ok(mut m) => {
                    m.meta.id = out.len() as u32;
                    m.meta.first_frame = frames;
                    frames += m.meta.frames;
                    out.push(m);
                }
                Err(DatasetError::GaveUp { .. }) => {}
                Err(e) => return Err(e),
            }
        }
    }
    Ok(out)
}

/// The paired split that [`generate`] writes for `seed` and `paired`: `[source, target]` per
/// pair that was not dropped, in manifest order; only pairs `0..max_pairs` when given.
pub fn regenerate_pairs(
    seed: u64,
    paired: usize,
    max_pairs: Option<usize>,
) -> Result<Vec<[Regenerated; 2]>, DatasetError> {
    let n = paired.min(max_pairs.unwrap_or(usize::MAX));
    let made: Vec<Result<[Regenerated; 2], DatasetError>> =
        (0..n).into_par_iter().map(|i| make_pair(seed, i)).collect();
    let (mut out, mut frames) = (Vec::new(), 0usize);
    for m in made {
        match m {
            Ok(mut pair) => {
                for c in &mut pair {
                    c.meta.id = (2 * out.len()) as u32
                        + u32::from(c.meta.pair.as_ref().is_some_and(|p| p.role == "target"));
                    c.meta.first_frame = frames;
                    frames += c.meta.frames;
                }
                out.push(pair);
            }
            Err(DatasetError::GaveUp { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(out)
}

fn split_name(s: Split) -> &'static str {
    match s {
        Split::Train => "train",
        Split::Test => "test",
    }
}

/// Accumulates frames and writes a shard every `shard_frames`.
struct ShardWriter {
    dir: PathBuf,
    split: &'static str,
    shard_frames: usize,
    frames: usize,
    cols: Columns,
    shards: Vec<ShardMeta>,
}

#[derive(Default)]
struct Columns {
    ray_pos: Vec<u8>,
    ray_label: Vec<u8>,
    iiw: Vec<u8>,
    contact_body: Vec<u8>,
    contact_furniture: Vec<u8>,
    key_pose: Vec<u8>,
    prev_key_pose: Vec<u8>,
    root_vel_hist: Vec<u8>,
    voxel: Vec<u8>,
    cylinder: Vec<u8>,
    clip_id: Vec<u8>,
    frame: Vec<u8>,
}

fn put_f32(buf: &mut Vec<u8>, xs: &[f32]) {
    for x in xs {
        buf.extend_from_slice(&x.to_le_bytes());
    }
}

fn put_f16(buf: &mut Vec<u8>, xs: &[f32]) {
    for x in xs {
        buf.extend_from_slice(&half::f16::from_f32(*x).to_le_bytes());
    }
}

impl ShardWriter {
    fn push(&mut self, clip_id: u32, frame: u32, f: &FrameFeatures) -> Result<(), DatasetError> {
        let c = &mut self.cols;
        put_f32(&mut c.ray_pos, &f.ray_pos);
        c.ray_label.extend_from_slice(&f.ray_label);
        put_f32(&mut c.iiw, &f.iiw);
        c.contact_body.extend_from_slice(&f.contact_body);
        c.contact_furniture.extend_from_slice(&f.contact_furniture);
        put_f32(&mut c.key_pose, &f.key_pose);
        put_f32(&mut c.prev_key_pose, &f.prev_key_pose);
        put_f32(&mut c.root_vel_hist, &f.root_vel_hist);
        put_f16(&mut c.voxel, &f.voxel);
        put_f16(&mut c.cylinder, &f.cylinder);
        c.clip_id.extend_from_slice(&clip_id.to_le_bytes());
        c.frame.extend_from_slice(&frame.to_le_bytes());
        self.frames += 1;
        if self.frames == self.shard_frames {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), DatasetError> {
        if self.frames == 0 {
            return Ok(());
        }
        let n = self.frames;
        let name = format!("{}-{:05}.safetensors", self.split, self.shards.len());
        let path = self.dir.join(&name);
        let tmp = self.dir.join(format!("{name}.tmp"));
        let c = std::mem::take(&mut self.cols);
        let werr = |e: safetensors::SafeTensorError| DatasetError::Write {
            path: path.clone(),
            message: e.to_string(),
        };
        let tensors = vec![
            (
                "ray_pos",
                TensorView::new(Dtype::F32, vec![n, RAY_COUNT, 3], &c.ray_pos).map_err(werr)?,
            ),
            (
                "ray_label",
                TensorView::new(Dtype::U8, vec![n, RAY_COUNT], &c.ray_label).map_err(werr)?,
            ),
            (
                "iiw",
                TensorView::new(Dtype::F32, vec![n, RAY_COUNT, EFFECTOR_COUNT], &c.iiw)
                    .map_err(werr)?,
            ),
            (
                "contact_body",
                TensorView::new(Dtype::U8, vec![n, EFFECTOR_COUNT], &c.contact_body)
                    .map_err(werr)?,
            ),
            (
                "contact_furniture",
                TensorView::new(Dtype::U8, vec![n, EFFECTOR_COUNT], &c.contact_furniture)
                    .map_err(werr)?,
            ),
            (
                "key_pose",
                TensorView::new(Dtype::F32, vec![n, KEY_JOINT_COUNT, FRAME_DIM], &c.key_pose)
                    .map_err(werr)?,
            ),
            (
                "prev_key_pose",
                TensorView::new(
                    Dtype::F32,
                    vec![n, KEY_JOINT_COUNT, FRAME_DIM],
                    &c.prev_key_pose,
                )
                .map_err(werr)?,
            ),
            (
                "root_vel_hist",
                TensorView::new(Dtype::F32, vec![n, VELOCITY_HISTORY, 3], &c.root_vel_hist)
                    .map_err(werr)?,
            ),
            (
                "voxel",
                TensorView::new(Dtype::F16, vec![n, VOXEL_LEN], &c.voxel).map_err(werr)?,
            ),
            (
                "cylinder",
                TensorView::new(Dtype::F16, vec![n, CYLINDER_LEN], &c.cylinder).map_err(werr)?,
            ),
            (
                "clip_id",
                TensorView::new(Dtype::U32, vec![n], &c.clip_id).map_err(werr)?,
            ),
            (
                "frame",
                TensorView::new(Dtype::U32, vec![n], &c.frame).map_err(werr)?,
            ),
        ];
        // No free-form metadata: safetensors writes it from a HashMap, whose order would make
        // the bytes differ between runs. The manifest carries it instead.
        let bytes = safetensors::serialize(tensors, None).map_err(werr)?;
        std::fs::write(&tmp, &bytes).map_err(io(&tmp))?;
        std::fs::rename(&tmp, &path).map_err(io(&path))?;
        self.shards.push(ShardMeta {
            file: name,
            frames: n,
            sha256: hex::encode(Sha256::digest(&bytes)),
        });
        self.frames = 0;
        Ok(())
    }
}

/// Files this writer owns in an output directory (what `--force` may remove).
fn ours(name: &str) -> bool {
    name == "manifest.json"
        || name == "summary.json"
        || name.ends_with(".safetensors")
        || name.ends_with(".safetensors.tmp")
        || name == "manifest.json.tmp"
}

fn prepare_dir(cfg: &DatasetConfig) -> Result<(), DatasetError> {
    let dir = &cfg.out;
    if dir.exists() {
        let entries: Vec<_> = std::fs::read_dir(dir)
            .map_err(io(dir))?
            .collect::<Result<_, _>>()
            .map_err(io(dir))?;
        if !entries.is_empty() {
            if !cfg.force {
                return Err(DatasetError::NotEmpty(dir.clone()));
            }
            for e in entries {
                let name = e.file_name().to_string_lossy().into_owned();
                if ours(&name) {
                    std::fs::remove_file(e.path()).map_err(io(&e.path()))?;
                }
            }
        }
    } else {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    Ok(())
}

/// Progress reports for a caller's progress bar.
pub enum Progress<'a> {
    Clip {
        split: &'a str,
        frames: usize,
        target: usize,
    },
}

/// Generate the dataset described by `cfg`.
pub fn generate(
    cfg: &DatasetConfig,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Summary, DatasetError> {
    if !cfg.hours.is_finite() || cfg.hours <= 0.0 {
        return Err(DatasetError::Hours(cfg.hours));
    }
    if !cfg.test_minutes.is_finite() || cfg.test_minutes < 0.0 {
        return Err(DatasetError::TestMinutes(cfg.test_minutes));
    }
    if cfg.shard_frames == 0 {
        return Err(DatasetError::ShardFrames);
    }
    prepare_dir(cfg)?;
    let started = Instant::now();
    let mut clips: Vec<ClipMeta> = Vec::new();
    let mut splits = BTreeMap::new();
    let batch = rayon::current_num_threads().max(1) * 2;

    for (split, target) in [
        (Split::Train, (cfg.hours * 3600.0 * FPS) as usize),
        (Split::Test, (cfg.test_minutes * 60.0 * FPS) as usize),
    ] {
        let name = split_name(split);
        let mut w = writer(cfg, name);
        let mut sum = SplitSummary::default();
        let mut index = 0usize;
        while sum.frames < target {
            let made: Vec<Result<Made, DatasetError>> = (index..index + batch)
                .into_par_iter()
                .map(|i| make_single(cfg.seed, split, i).map(Regenerated::into_made))
                .collect();
            index += batch;
            for m in made {
                if sum.frames >= target {
                    break;
                }
                match m {
                    Ok(m) => {
                        record(&mut clips, &mut w, &mut sum, m)?;
                        progress(Progress::Clip {
                            split: name,
                            frames: sum.frames,
                            target,
                        });
                    }
                    Err(DatasetError::GaveUp { reasons, .. }) => {
                        sum.dropped += 1;
                        for r in reasons {
                            *sum.rejected.entry(r).or_default() += 1;
                        }
                    }
                    Err(e) => return Err(e),
                }
            }
        }
        finish(&mut w, &mut sum, &clips, name)?;
        splits.insert(name, sum);
    }

    if cfg.paired > 0 {
        let mut w = writer(cfg, "paired");
        let mut sum = SplitSummary::default();
        let made: Vec<Result<[Made; 2], DatasetError>> = (0..cfg.paired)
            .into_par_iter()
            .map(|i| make_pair(cfg.seed, i).map(|p| p.map(Regenerated::into_made)))
            .collect();
        for m in made {
            match m {
                Ok(pair) => {
                    for m in pair {
                        record(&mut clips, &mut w, &mut sum, m)?;
                    }
                    progress(Progress::Clip {
                        split: "paired",
                        frames: sum.frames,
                        target: 0,
                    });
                }
                Err(DatasetError::GaveUp { reasons, .. }) => {
                    sum.dropped += 1;
                    for r in reasons {
                        *sum.rejected.entry(r).or_default() += 1;
                    }
                }
                Err(e) => return Err(e),
            }
        }
        finish(&mut w, &mut sum, &clips, "paired")?;
        splits.insert("paired", sum);
    }

    let summary = Summary {
        seed: cfg.seed,
        seconds_taken: started.elapsed().as_secs_f32(),
        threads: rayon::current_num_threads(),
        splits,
    };
    write_manifest(cfg, &clips, &summary)?;
    Ok(summary)
}

fn writer(cfg: &DatasetConfig, split: &'static str) -> ShardWriter {
    ShardWriter {
        dir: cfg.out.clone(),
        split,
        shard_frames: cfg.shard_frames,
        frames: 0,
        cols: Columns::default(),
        shards: Vec::new(),
    }
}

fn record(
    clips: &mut Vec<ClipMeta>,
    w: &mut ShardWriter,
    sum: &mut SplitSummary,
    m: Made,
) -> Result<(), DatasetError> {
    let id = clips.len() as u32;
    for r in &m.rejections {
        *sum.rejected.entry(r.clone()).or_default() += 1;
    }
    for (i, f) in m.features.iter().enumerate() {
        w.push(id, i as u32, f)?;
    }
    let mut meta = m.meta;
    meta.id = id;
    meta.first_frame = sum.frames;
    sum.frames += meta.frames;
    sum.clips += 1;
    *sum.per_kind
        .entry(script_kind(meta.layout, &meta.activities))
        .or_default() += 1;
    clips.push(meta);
    Ok(())
}

fn finish(
    w: &mut ShardWriter,
    sum: &mut SplitSummary,
    clips: &[ClipMeta],
    split: &str,
) -> Result<(), DatasetError> {
    w.flush()?;
    sum.shards = std::mem::take(&mut w.shards);
    sum.seconds = sum.frames as f32 / FPS;
    let reports: Vec<&ClipReport> = clips
        .iter()
        .filter(|c| c.split == split)
        .map(|c| &c.report)
        .collect();
    let n = reports.len().max(1) as f32;
    let p = &mut sum.plausibility;
    p.min_contact_agreement = if reports.is_empty() { 0.0 } else { 1.0 };
    for r in &reports {
        p.max_penetration = p.max_penetration.max(r.max_penetration);
        p.mean_penetration += r.max_penetration / n;
        p.max_foot_sliding = p.max_foot_sliding.max(r.foot_sliding);
        p.mean_foot_sliding += r.foot_sliding / n;
        p.max_seat_gap = p.max_seat_gap.max(r.max_seat_gap);
        p.min_contact_agreement = p.min_contact_agreement.min(r.contact_agreement);
        p.mean_contact_agreement += r.contact_agreement / n;
    }
    Ok(())
}

#[derive(Serialize)]
struct Manifest<'a> {
    format: &'static str,
    format_version: u32,
    layout_version: u32,
    fps: f32,
    seed: u64,
    ray_pattern: crate::sensing::rays::RayPatternParams,
    labels: Vec<&'static str>,
    effectors: Vec<&'static str>,
    key_joints: Vec<&'static str>,
    skeleton: SkeletonMeta,
    tensors: BTreeMap<&'static str, TensorMeta>,
    splits: &'a BTreeMap<&'static str, SplitSummary>,
    clips: &'a [ClipMeta],
}

#[derive(Serialize)]
struct SkeletonMeta {
    joints: Vec<&'static str>,
    parents: Vec<Option<&'static str>>,
    contact_sensors: Vec<(&'static str, &'static str, f32)>,
    sensor_reference_height: f32,
}

#[derive(Serialize)]
struct TensorMeta {
    dtype: &'static str,
    shape: Vec<&'static str>,
    doc: &'static str,
}

fn tensor_table() -> BTreeMap<&'static str, TensorMeta> {
    let t = |dtype, shape: &[&'static str], doc| TensorMeta {
        dtype,
        shape: shape.to_vec(),
        doc,
    };
    BTreeMap::from([
        (
            "ray_pos",
            t(
                "F32",
                &["N", "540", "3"],
                "E^pos: InterFaceRays hit points in the root frame; misses (10,10,10)",
            ),
        ),
        (
            "ray_label",
            t("U8", &["N", "540"], "E^label as label index (labels[])"),
        ),
        (
            "iiw",
            t(
                "F32",
                &["N", "540", "6"],
                "E^IIW, effector columns in effectors[] order",
            ),
        ),
        (
            "contact_body",
            t(
                "U8",
                &["N", "6"],
                "c^b: 1 when the effector touches something",
            ),
        ),
        (
            "contact_furniture",
            t(
                "U8",
                &["N", "6"],
                "c^f as label index; null when not in contact",
            ),
        ),
        (
            "key_pose",
            t(
                "F32",
                &["N", "15", "9"],
                "p^key: key joints (key_joints[]) position, up, forward in the root frame",
            ),
        ),
        (
            "prev_key_pose",
            t(
                "F32",
                &["N", "15", "9"],
                "p^key of the previous frame in this frame's root frame (first frame: itself)",
            ),
        ),
        (
            "root_vel_hist",
            t(
                "F32",
                &["N", "10", "3"],
                "(dx, dz, dyaw) of the last 10 root steps, oldest first, each in the previous root's frame; zeros before the clip",
            ),
        ),
        (
            "voxel",
            t(
                "F16",
                &["N", "2048"],
                "SAMP voxel baseline: 512 × (x, y, z, occupancy), root frame",
            ),
        ),
        (
            "cylinder",
            t(
                "F16",
                &["N", "2034"],
                "NSM cylinder baseline: 9 layers × 226 sphere occupancies",
            ),
        ),
        ("clip_id", t("U32", &["N"], "index into clips[]")),
        ("frame", t("U32", &["N"], "frame index within the clip")),
    ])
}

fn write_manifest(
    cfg: &DatasetConfig,
    clips: &[ClipMeta],
    summary: &Summary,
) -> Result<(), DatasetError> {
    let m = Manifest {
        format: FORMAT,
        format_version: FORMAT_VERSION,
        layout_version: PATTERN.layout_version,
        fps: FPS,
        seed: cfg.seed,
        ray_pattern: PATTERN,
        labels: Label::ALL.iter().map(|l| l.name()).collect(),
        effectors: Effector::ALL.iter().map(|e| e.name()).collect(),
        key_joints: KEY_JOINTS.iter().map(|j| j.name()).collect(),
        skeleton: SkeletonMeta {
            joints: Joint::NAMES.to_vec(),
            parents: Joint::ALL
                .iter()
                .map(|j| j.parent().map(Joint::name))
                .collect(),
            contact_sensors: CONTACT_SENSORS
                .iter()
                .map(|s| (s.joint.name(), s.effector.name(), s.radius_1p83))
                .collect(),
            sensor_reference_height: crate::skeleton::SENSOR_REFERENCE_HEIGHT,
        },
        tensors: tensor_table(),
        splits: &summary.splits,
        clips,
    };
    debug_assert_eq!(m.labels.len(), LABEL_COUNT);
    let path = cfg.out.join("manifest.json");
    let tmp = cfg.out.join("manifest.json.tmp");
    let text = serde_json::to_string_pretty(&m).map_err(|e| DatasetError::Write {
        path: path.clone(),
        message: e.to_string(),
    })?;
    std::fs::write(&tmp, text).map_err(io(&tmp))?;
    std::fs::rename(&tmp, &path).map_err(io(&path))?;
    Ok(())
}

#[cfg(test)]
mod tests;
