//! Evaluation (paper §5.2, docs/EVAL.md "Metrics"): the metrics, and the driver behind the `eval`
//! command, which runs retargeters (the Table-1 models, plus two references that need no model)
//! on the regenerated test and paired sets and reports the numbers in docs/EVAL.md.
//!
//! - **Test set** (the paper's Table 1): each test clip is retargeted onto its own scene (source =
//!   target), so the clip itself is the reference motion: FMD against the test clips, BI against
//!   the clip's own (remapped) contacts, FS of the output.
//! - **Paired set** (what the paper could not measure): the source clip in the source layout is
//!   retargeted onto the target layout, and compared with the same script performed there (the
//!   ground truth): key-joint error, contact-label agreement, and BI and FS as above.

pub mod fidelity;
pub mod metrics;
pub mod real;
pub mod report;
pub mod varied;

use crate::scene::Scene;
use crate::sensing::contact::ContactLabels;
use crate::sensing::keypose::KeyPose;
use crate::sensing::root::Root;
use crate::skeleton::{GlobalPose, Pose, Skeleton};
use crate::synth::dataset::Regenerated;
use metrics::{FmdReference, Ratio};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One clip of an evaluation set: the regenerated synthetic clip and its scene.
pub struct EvalClip {
    pub meta: crate::synth::dataset::ClipMeta,
    pub skeleton: Skeleton,
    pub fps: f32,
    pub poses: Vec<Pose>,
    /// Forward kinematics of `poses`.
    pub global: Vec<GlobalPose>,
    /// Contacts sensed on `scene` for each frame.
    pub contacts: Vec<ContactLabels>,
    /// Segment name per frame ("walk", "sit", …), for picking frames to render.
    pub segments: Vec<&'static str>,
    pub scene: Arc<Scene>,
}

impl EvalClip {
    pub fn new(r: Regenerated) -> EvalClip {
        let clip = r.clip;
        let global: Vec<GlobalPose> = clip
            .poses
            .iter()
            .map(|p| clip.skeleton.forward(p))
            .collect();
        let contacts = global
            .iter()
            .map(|g| ContactLabels::sense(&r.scene, g, clip.skeleton.height))
            .collect();
        EvalClip {
            meta: r.meta,
            skeleton: clip.skeleton,
            fps: clip.fps,
            poses: clip.poses,
            global,
            contacts,
            segments: clip.segments,
            scene: Arc::new(r.scene),
        }
    }

    pub fn len(&self) -> usize {
        self.poses.len()
    }

    pub fn is_empty(&self) -> bool {
        self.poses.is_empty()
    }

    pub fn key_poses(&self) -> Vec<KeyPose> {
        key_poses(&self.global)
    }
}

/// Key poses of world poses, each in its own root frame (the FMD features).
pub fn key_poses(global: &[GlobalPose]) -> Vec<KeyPose> {
    global
        .iter()
        .map(|g| KeyPose::from_global(g, &Root::from_pose(g)))
        .collect()
}

/// A source/target pair: the source clip and the ground truth performed in the target layout.
pub struct EvalPair {
    pub source: EvalClip,
    pub target: EvalClip,
}

/// What a retargeter is asked to do: move `source_clip`'s motion from its scene to `target`.
pub struct Job<'a> {
    pub source_clip: &'a EvalClip,
    pub target: &'a Arc<Scene>,
}

/// What a retargeter returns per frame: the world pose on the target, and the contacts it was
/// asked to keep (the source's contacts after label remapping; BI is measured against these).
pub struct Output {
    pub global: Vec<GlobalPose>,
    pub expected: Vec<ContactLabels>,
}

/// Anything that retargets a clip: a Table-1 model, or a reference.
pub trait Retargeter: Sync {
    fn retarget(&self, job: &Job) -> anyhow::Result<Output>;
}

/// Reference: the source motion copied unchanged onto the target, keeping the source's
/// contacts as they are (no remapping). On the test set (source = target) this is the ground
/// truth itself: FMD 0 and the synthesizer's own BI and FS. On the paired set it shows what not
/// retargeting at all scores.
pub struct CopySource;

impl Retargeter for CopySource {
    fn retarget(&self, job: &Job) -> anyhow::Result<Output> {
        Ok(Output {
            global: job.source_clip.global.clone(),
            expected: job.source_clip.contacts.clone(),
        })
    }
}

/// A Table-1 model: the exported decoders of one variant, run through `retarget::retarget_clip`
/// (the same session the CLI and the server use; z = 0, automatic label rules, plus `X=null`
/// for a label the target has no surface for) with the clip's own body height and frame rate.
pub struct ModelRetargeter {
    pub models: crate::infer::Models,
    /// `SessionConfig::foot_lock` (on in the CLI and the server).
    pub foot_lock: bool,
    pub method: crate::retarget::Method,
    /// `SessionConfig::tuning` (`eval --tuning`: an ablation).
    pub tuning: crate::retarget::Tuning,
}

impl Retargeter for ModelRetargeter {
    fn retarget(&self, job: &Job) -> anyhow::Result<Output> {
        let c = job.source_clip;
        let mut cfg = crate::retarget::SessionOptions {
            height: Some(c.skeleton.height),
            fps: Some(c.fps),
            foot_lock: self.foot_lock,
            method: self.method,
            tuning: self.tuning,
            ..Default::default()
        }
        .build(c.scene.clone(), job.target.clone())?;
        // What the target cannot host at all (a chair-missing pair: the source sits, the target
        // has only a desk) is dropped, as the rules say (chair → standing/null):
        // `retarget_clip` refuses such a clip unless told so explicitly.
        for l in crate::retarget::missing_surfaces(&cfg, &c.poses) {
            cfg.rules.push(l, None);
        }
        let steps = crate::retarget::retarget_clip(cfg, &c.poses, &self.models, |_, _| {})?;
        Ok(Output {
            global: steps.iter().map(|s| s.global).collect(),
            expected: steps.iter().map(|s| s.remapped).collect(),
        })
    }
}

/// Table-1 metrics over the test set.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct TestMetrics {
    pub clips: usize,
    pub frames: usize,
    pub fmd: Option<f64>,
    pub fs: Ratio,
    pub bi: Ratio,
    /// Mean joint error against the clip itself (target = source scene), cm.
    pub identity_error_cm: Ratio,
    /// Seated posture against the clip itself.
    pub posture: fidelity::PostureChange,
    pub seconds: f64,
}

/// World and root-frame key-joint error of the pairs of one adaptation rule.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct RuleErrors {
    pub pairs: usize,
    pub world_cm: Ratio,
    pub root_cm: Ratio,
    pub contact_agreement: Ratio,
    pub bi: Ratio,
    pub fs: Ratio,
}

/// Metrics over the paired set.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct PairedMetrics {
    pub pairs: usize,
    pub frames: usize,
    /// Mean key-joint position error against the ground truth, cm.
    pub key_joint_error_cm: Ratio,
    /// The same with output and ground truth each in its own root frame (posture alone), cm.
    pub root_key_joint_error_cm: Ratio,
    /// Both errors per adaptation rule (the pair's rule, e.g. `low_to_high`).
    pub by_rule: std::collections::BTreeMap<String, RuleErrors>,
    pub contact_agreement: Ratio,
    pub fs: Ratio,
    pub bi: Ratio,
    /// Seated posture of the output against the SOURCE clip (what the performer did).
    pub posture_vs_source: fidelity::PostureChange,
    /// The same over the pairs whose target keeps the source's affordance
    /// ([`crate::synth::pairs::PairRule::keeps_affordance`]).
    pub posture_same_affordance: fidelity::PostureChange,
    /// The same-affordance pairs outside the posture targets (lean within 10°, seat offset
    /// within 3 cm), each beside what the ground truth does there.
    pub posture_outliers: Vec<PostureOutlier>,
    pub seconds: f64,
}

/// One same-affordance pair whose output leaves the posture targets.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct PostureOutlier {
    pub pair: usize,
    pub rule: String,
    /// Trunk lean (degrees): source, output, ground truth.
    pub lean_deg: [f32; 3],
    /// Hips over the seat (cm): source, output, ground truth; `None` without a seat below.
    pub seat_offset_cm: [Option<f32>; 3],
}

impl PostureOutlier {
    /// `Some` when `out` leaves the targets against `src`.
    fn of(pair: usize, rule: &str, [src, out, gt]: [&fidelity::Posture; 3]) -> Option<Self> {
        let seat = |p: &fidelity::Posture| p.seat_offset.map(|o| o * 100.0);
        let moved = seat(out)
            .zip(seat(src))
            .is_some_and(|(o, s)| (o - s).abs() > 3.0);
        ((out.lean_deg - src.lean_deg).abs() > 10.0 || moved).then(|| PostureOutlier {
            pair,
            rule: rule.to_string(),
            lean_deg: [src.lean_deg, out.lean_deg, gt.lean_deg],
            seat_offset_cm: [seat(src), seat(out), seat(gt)],
        })
    }
}

fn check_len(out: &Output, n: usize, what: &str) -> anyhow::Result<()> {
    if out.global.len() != n || out.expected.len() != n {
        anyhow::bail!(
            "{what}: retargeter returned {} poses / {} contacts for {n} frames",
            out.global.len(),
            out.expected.len()
        );
    }
    Ok(())
}

/// Run `r` on every test clip (onto its own scene) and measure. Also returns the outputs.
pub fn eval_test(
    clips: &[EvalClip],
    reference: Option<&FmdReference>,
    r: &dyn Retargeter,
    progress: &(dyn Fn(usize) + Sync),
) -> anyhow::Result<(TestMetrics, Vec<Output>)> {
    let t = std::time::Instant::now();
    let outs: Vec<Output> = clips
        .par_iter()
        .map(|c| {
            let out = r.retarget(&Job {
                source_clip: c,
                target: &c.scene,
            })?;
            check_len(&out, c.len(), &format!("test clip {}", c.meta.id))?;
            progress(c.len());
            Ok(out)
        })
        .collect::<anyhow::Result<_>>()?;
    let mut m = TestMetrics {
        clips: clips.len(),
        ..Default::default()
    };
    let mut keys = Vec::with_capacity(clips.len());
    for (c, o) in clips.iter().zip(&outs) {
        m.frames += c.len();
        m.fs += metrics::foot_sliding(&o.global, c.fps, c.skeleton.height);
        m.bi += metrics::broken_interaction(&c.scene, &o.global, &o.expected);
        m.identity_error_cm += fidelity::joint_error(&o.global, &c.global);
        posture_change(&mut m.posture, c, &c.scene, &o.global);
        keys.push(key_poses(&o.global));
    }
    let refs: Vec<&[KeyPose]> = keys.iter().map(Vec::as_slice).collect();
    m.fmd = reference.and_then(|f| f.distance(&refs));
    m.seconds = t.elapsed().as_secs_f64();
    Ok((m, outs))
}

/// Add the seated-posture change of `out` (on `scene`) against the source clip `src`; returns
/// both postures (source, output) when the source sits.
fn posture_change(
    acc: &mut fidelity::PostureChange,
    src: &EvalClip,
    scene: &Scene,
    out: &[GlobalPose],
) -> Option<[fidelity::Posture; 2]> {
    let a = posture_on(src, &src.scene, &src.global)?;
    let b = posture_on(src, scene, out)?;
    acc.add(&a, &b);
    Some([a, b])
}

/// The seated posture of `poses` on `scene`, over the frames where the source clip `src` sits.
fn posture_on(src: &EvalClip, scene: &Scene, poses: &[GlobalPose]) -> Option<fidelity::Posture> {
    let seated: Vec<bool> = src.contacts.iter().map(fidelity::sits).collect();
    let n = poses.len().min(seated.len());
    fidelity::Posture::of(scene, &poses[..n], &seated[..n])
}

/// Run `r` on every pair (source clip → target scene) and compare with the ground truth.
pub fn eval_paired(
    pairs: &[EvalPair],
    r: &dyn Retargeter,
    progress: &(dyn Fn(usize) + Sync),
) -> anyhow::Result<(PairedMetrics, Vec<Output>)> {
    let t = std::time::Instant::now();
    let outs: Vec<Output> = pairs
        .par_iter()
        .map(|p| {
            let out = r.retarget(&Job {
                source_clip: &p.source,
                target: &p.target.scene,
            })?;
            check_len(
                &out,
                p.source.len(),
                &format!("pair {}", p.source.meta.id / 2),
            )?;
            progress(p.source.len());
            Ok(out)
        })
        .collect::<anyhow::Result<_>>()?;
    let mut m = PairedMetrics {
        pairs: pairs.len(),
        ..Default::default()
    };
    for (p, o) in pairs.iter().zip(&outs) {
        let gt = &p.target;
        // A pair shares its script and timings, so source and target have the same frames.
        let n = gt.len().min(o.global.len());
        m.frames += n;
        let world = metrics::key_joint_error(&o.global[..n], &gt.global[..n]);
        let root = fidelity::root_frame_key_error(&o.global[..n], &gt.global[..n]);
        m.key_joint_error_cm += world;
        m.root_key_joint_error_cm += root;
        posture_change(&mut m.posture_vs_source, &p.source, &gt.scene, &o.global);
        let rule = p.source.meta.pair.as_ref().map_or("?", |r| r.rule.as_str());
        if crate::synth::pairs::PairRule::named(rule).is_some_and(|r| r.keeps_affordance())
            && let Some([a, b]) = posture_change(
                &mut m.posture_same_affordance,
                &p.source,
                &gt.scene,
                &o.global,
            )
        {
            let truth = posture_on(&p.source, &gt.scene, &gt.global);
            let id = p.source.meta.id as usize / 2;
            if let Some(c) = truth.and_then(|t| PostureOutlier::of(id, rule, [&a, &b, &t])) {
                m.posture_outliers.push(c);
            }
        }
        let e = m.by_rule.entry(rule.to_string()).or_default();
        e.pairs += 1;
        e.world_cm += world;
        e.root_cm += root;
        let contacts = metrics::contact_agreement(
            &gt.scene,
            &o.global[..n],
            &gt.contacts[..n],
            gt.skeleton.height,
        );
        let fs = metrics::foot_sliding(&o.global, p.source.fps, p.source.skeleton.height);
        let bi = metrics::broken_interaction(&gt.scene, &o.global, &o.expected);
        m.contact_agreement += contacts;
        m.fs += fs;
        m.bi += bi;
        e.contact_agreement += contacts;
        e.fs += fs;
        e.bi += bi;
    }
    m.seconds = t.elapsed().as_secs_f64();
    Ok((m, outs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::dataset::{regenerate_pairs, regenerate_test};

    #[test]
    fn copying_the_source_is_the_test_reference_and_not_the_paired_truth() {
        let clips: Vec<EvalClip> = regenerate_test(3, 0.05, Some(2))
            .unwrap()
            .into_iter()
            .map(EvalClip::new)
            .collect();
        assert!(!clips.is_empty());
        let keys: Vec<Vec<KeyPose>> = clips.iter().map(EvalClip::key_poses).collect();
        let refs: Vec<&[KeyPose]> = keys.iter().map(Vec::as_slice).collect();
        let fmd = FmdReference::new(&refs, Default::default()).unwrap();
        let (m, _) = eval_test(&clips, Some(&fmd), &CopySource, &|_| {}).unwrap();
        assert!(m.fmd.unwrap().abs() < 1e-6, "{m:?}");
        // The synthesizer's clips pass its own FS bound.
        assert!(
            m.fs.value() <= crate::synth::check::MAX_FOOT_SLIDING as f64,
            "{m:?}"
        );
        assert_eq!(m.frames, clips.iter().map(EvalClip::len).sum::<usize>());

        let pairs: Vec<EvalPair> = regenerate_pairs(3, 1, None)
            .unwrap()
            .into_iter()
            .map(|[s, t]| EvalPair {
                source: EvalClip::new(s),
                target: EvalClip::new(t),
            })
            .collect();
        let (m, _) = eval_paired(&pairs, &CopySource, &|_| {}).unwrap();
        assert_eq!(m.pairs, 1);
        // Pair 0 is a same-type chair pair of other shapes: copying is close but not exact.
        assert!(m.key_joint_error_cm.value() > 0.0, "{m:?}");
        assert!(m.contact_agreement.value() > 0.0 && m.contact_agreement.value() <= 1.0);
    }
}
