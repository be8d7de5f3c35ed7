//! Making clips: each clip's attempts seeded from the run seed, its split and index alone, made
//! in parallel and accepted in index order, so the same config gives the same clips.

use super::manifest::write_manifest;
use super::shard::{ShardWriter, prepare_dir, writer};
use super::*;
use crate::synth::catalog::{sample_kind, sample_script, styled};
use crate::synth::check::check;
use crate::synth::features::{FrameFeatures, clip_features};
use crate::synth::furniture::Split;
use crate::synth::motion::perform::perform;
use crate::synth::pairs::{PAIR_RULES, PairRule};
use crate::synth::script::bind;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use sha2::{Digest, Sha256};
use std::time::Instant;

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
) -> Result<
    (
        Clip,
        crate::synth::script::Bound,
        ClipReport,
        crate::scene::Scene,
    ),
    String,
> {
    let scene = layout.scene().map_err(|e| format!("scene: {e}"))?;
    let bound = bind(script, layout, &scene).map_err(|e| match e {
        crate::synth::script::BindError::NoRoomToStand => "bind_no_room".to_string(),
        crate::synth::script::BindError::Unreachable { .. } => "bind_unreachable".to_string(),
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

/// Style draws use their own streams (this plus the clip's stream), so a script's own draws
/// are the same with and without variety.
const STYLE_STREAM: u64 = 100;

/// The script of one attempt, in a style drawn from its own stream when `variety` is on.
fn script_of(
    kind: LayoutKind,
    split: Split,
    rng: &mut ChaCha8Rng,
    variety: Option<(u64, u64, usize, u32)>,
) -> Script {
    let script = sample_script(kind, split, rng);
    match variety {
        Some((seed, stream, index, a)) => {
            let mut style_rng = ChaCha8Rng::seed_from_u64(clip_seed(
                seed,
                STYLE_STREAM + stream,
                index as u64,
                a as u64,
            ));
            styled(script, kind, &mut style_rng)
        }
        None => script,
    }
}

fn make_single(
    seed: u64,
    split: Split,
    index: usize,
    variety: bool,
) -> Result<Regenerated, DatasetError> {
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
        let style = variety.then_some((seed, stream, index, a));
        let script = script_of(kind, split, &mut rng, style);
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

fn make_pair(seed: u64, index: usize, variety: bool) -> Result<[Regenerated; 2], DatasetError> {
    let rule: PairRule = PAIR_RULES[index % PAIR_RULES.len()];
    let mut rejections = Vec::new();
    for a in 0..MAX_ATTEMPTS {
        let mut rng = ChaCha8Rng::seed_from_u64(clip_seed(seed, 3, index as u64, a as u64));
        let (src, dst) = rule.sample(&mut rng);
        let style = variety.then_some((seed, 3, index, a));
        let script = script_of(src.kind, Split::Test, &mut rng, style);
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
            .map(|i| make_single(seed, Split::Test, i, false))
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
    pairs(seed, paired.min(max_pairs.unwrap_or(usize::MAX)), false)
}

/// The paired split that `synth --variety` writes for `seed` and `paired` (the same layouts
/// and scripts as [`regenerate_pairs`], performed in drawn styles).
pub fn varied_pairs(seed: u64, paired: usize) -> Result<Vec<[Regenerated; 2]>, DatasetError> {
    pairs(seed, paired, true)
}

fn pairs(seed: u64, n: usize, variety: bool) -> Result<Vec<[Regenerated; 2]>, DatasetError> {
    let made: Vec<Result<[Regenerated; 2], DatasetError>> = (0..n)
        .into_par_iter()
        .map(|i| make_pair(seed, i, variety))
        .collect();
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
                .map(|i| make_single(cfg.seed, split, i, cfg.variety).map(Regenerated::into_made))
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
            .map(|i| make_pair(cfg.seed, i, cfg.variety).map(|p| p.map(Regenerated::into_made)))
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
    sum.shards = w.finish()?;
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
