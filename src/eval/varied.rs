//! Varied performances (docs/EVAL.md "Varied performances", docs/DATA.md "Variety"): the paired
//! set's layouts and scripts performed in drawn styles (`synth --variety`) — slouched to elbows
//! on the knees, crossed or tucked legs, clasped or holding hands, turned, asymmetric arms —
//! which the shipped models never saw. Each source is retargeted onto its own scene (identity)
//! and onto its pair's target layout, and compared with the source per style: identity joint
//! error, trunk-lean change and hand-height change (`fidelity`). The ground truth's change on
//! the target is the reference for what the furniture demands.

use super::fidelity::{self, Posture, PostureChange, median};
use super::metrics::Ratio;
use super::{EvalClip, EvalPair, Job, Retargeter, posture_change};
use crate::skeleton::{GlobalPose, Joint};
use crate::synth::dataset::{regenerate_pairs, varied_pairs};
use crate::synth::script::Activity;
use crate::synth::style::signed_lean;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write;

/// Pairs of the varied set by default (`eval --varied`): three per style on average.
pub const VARIED_PAIRS: usize = 30;

/// The varied pairs of `seed` (the layouts and scripts of the paired set of that seed).
pub fn pairs(seed: u64, n: usize) -> anyhow::Result<Vec<EvalPair>> {
    Ok(varied_pairs(seed, n)?.into_iter().map(eval_pair).collect())
}

/// The default (script-average) pairs of `seed`, to compare the distributions with.
pub fn default_pairs(seed: u64, n: usize) -> anyhow::Result<Vec<EvalPair>> {
    Ok(regenerate_pairs(seed, n, None)?
        .into_iter()
        .map(eval_pair)
        .collect())
}

fn eval_pair([s, t]: [crate::synth::dataset::Regenerated; 2]) -> EvalPair {
    EvalPair {
        source: EvalClip::new(s),
        target: EvalClip::new(t),
    }
}

fn style(c: &EvalClip) -> &'static str {
    c.meta.script.style.kind.name()
}

/// One style's figures.
#[derive(Clone, Debug, Default, Serialize)]
pub struct StyleRow {
    pub style: String,
    pub pairs: usize,
    /// Pairs whose source sits (the posture figures count only those).
    pub seated: usize,
    pub frames: usize,
    /// Mean joint error onto the source's own scene, cm.
    pub identity_cm: Ratio,
    /// Posture onto the own scene against the source.
    pub identity: PostureChange,
    /// Posture onto the target layout against the source.
    pub paired: PostureChange,
    /// The ground truth on the target against the source (what the furniture demands).
    pub truth: PostureChange,
    /// Root-frame key-joint error against the ground truth, cm.
    pub root_key_cm: Ratio,
}

/// Retarget every pair's source onto its own scene and onto its target with `r`, and measure
/// per style (`all` last).
pub fn evaluate(pairs: &[EvalPair], r: &dyn Retargeter) -> anyhow::Result<Vec<StyleRow>> {
    let outs: Vec<[Vec<GlobalPose>; 2]> = pairs
        .par_iter()
        .map(|p| {
            let own = r.retarget(&Job {
                source_clip: &p.source,
                target: &p.source.scene,
            })?;
            let other = r.retarget(&Job {
                source_clip: &p.source,
                target: &p.target.scene,
            })?;
            Ok([own.global, other.global])
        })
        .collect::<anyhow::Result<_>>()?;
    let mut rows: BTreeMap<&str, StyleRow> = BTreeMap::new();
    for (p, [own, other]) in pairs.iter().zip(&outs) {
        for key in [style(&p.source), "all"] {
            let row = rows.entry(key).or_default();
            row.style = key.to_string();
            add(row, p, own, other);
        }
    }
    let all = rows.remove("all");
    Ok(rows.into_values().chain(all).collect())
}

fn add(row: &mut StyleRow, p: &EvalPair, own: &[GlobalPose], other: &[GlobalPose]) {
    let src = &p.source;
    row.pairs += 1;
    row.frames += src.len();
    row.seated += usize::from(src.contacts.iter().any(fidelity::sits));
    row.identity_cm += fidelity::joint_error(own, &src.global);
    posture_change(&mut row.identity, src, &src.scene, own);
    posture_change(&mut row.paired, src, &p.target.scene, other);
    posture_change(&mut row.truth, src, &p.target.scene, &p.target.global);
    let n = other.len().min(p.target.len());
    row.root_key_cm += fidelity::root_frame_key_error(&other[..n], &p.target.global[..n]);
}

/// The source clips' distributions per style: signed trunk lean and hand heights while seated
/// at rest (per clip medians over the seated frames of its rest steps, where the style shows),
/// and the walking speed.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Distribution {
    pub style: String,
    pub clips: usize,
    pub seated: usize,
    /// Min, median, max over clips of the signed trunk lean at rest, degrees (negative: back,
    /// `synth::style::signed_lean`).
    pub lean_deg: [f32; 3],
    /// Min, median, max over clips and hands of the hand height above the hips, cm.
    pub hand_height_cm: [f32; 3],
    /// Min, median, max over clips of the median walking speed, m/s.
    pub walk_speed: [f32; 3],
}

/// Distributions of the pairs' sources per style (`all` last), labelled `set`'s name for the
/// all row.
pub fn distributions(pairs: &[EvalPair], all: &str) -> Vec<Distribution> {
    let mut by: BTreeMap<&str, Vec<&EvalClip>> = BTreeMap::new();
    for p in pairs {
        by.entry(style(&p.source)).or_default().push(&p.source);
        by.entry(all).or_default().push(&p.source);
    }
    let last = by.remove(all);
    by.into_iter()
        .chain(last.map(|v| (all, v)))
        .map(|(name, clips)| distribution(name, &clips))
        .collect()
}

fn distribution(name: &str, clips: &[&EvalClip]) -> Distribution {
    let (mut postures, mut lean) = (Vec::new(), Vec::new());
    for c in clips {
        let at_rest = seated_at_rest(c);
        if let Some(p) = Posture::of(&c.scene, &c.global, &at_rest) {
            postures.push(p);
        }
        let signed: Vec<f32> = c
            .global
            .iter()
            .zip(&at_rest)
            .filter(|(_, r)| **r)
            .map(|(g, _)| signed_lean(g))
            .collect();
        lean.extend(median(signed));
    }
    let hands = postures
        .iter()
        .flat_map(|p| p.hand_height.map(|h| h * 100.0))
        .collect();
    let speed = clips.iter().filter_map(|c| walk_speed(c)).collect();
    Distribution {
        style: name.to_string(),
        clips: clips.len(),
        seated: postures.len(),
        lean_deg: spread(lean),
        hand_height_cm: spread(hands),
        walk_speed: spread(speed),
    }
}

/// Frames where the clip sits during a rest step (the script's timeline: walk in, turn, sit
/// down, then the steps in order).
fn seated_at_rest(c: &EvalClip) -> Vec<bool> {
    let s = &c.meta.script;
    let mut t = s.walk_in + s.turn + s.transition;
    let mut rest = Vec::new();
    for (step, a) in s.steps.iter().zip(&c.meta.activities) {
        if *a == Activity::Rest {
            rest.push((t, t + step.duration));
        }
        t += step.duration;
    }
    (0..c.len())
        .map(|i| {
            let t = i as f32 / c.fps;
            fidelity::sits(&c.contacts[i]) && rest.iter().any(|&(a, b)| t >= a && t <= b)
        })
        .collect()
}

/// Median horizontal hips speed over a clip's walking frames, m/s.
fn walk_speed(c: &EvalClip) -> Option<f32> {
    let v = (1..c.len())
        .filter(|&i| c.segments[i] == "walk" && c.segments[i - 1] == "walk")
        .map(|i| {
            let d = c.global[i].position(Joint::Hips) - c.global[i - 1].position(Joint::Hips);
            glam::Vec2::new(d.x, d.z).length() * c.fps
        })
        .collect();
    median(v)
}

/// Min, median, max (zeros when empty).
fn spread(mut v: Vec<f32>) -> [f32; 3] {
    v.sort_by(f32::total_cmp);
    match (v.first(), median(v.clone()), v.last()) {
        (Some(&lo), Some(mid), Some(&hi)) => [lo, mid, hi],
        _ => [0.0; 3],
    }
}

/// The varied section: what was run, the results per style, the distributions.
#[derive(Clone, Debug, Default, Serialize)]
pub struct VariedReport {
    pub seed: u64,
    pub method: String,
    pub rows: Vec<StyleRow>,
    pub varied: Vec<Distribution>,
    /// The same pairs without styles (the paired set's sources).
    pub default: Vec<Distribution>,
}

impl VariedReport {
    /// The results table (docs/EVAL.md).
    pub fn results_markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Varied pairs of seed {} (`synth --variety`), retargeted with the {} method. Lean \
             and hand height: medians over the frames where the source sits, per clip; the \
             changes are against the source, seated clips only.\n",
            self.seed, self.method
        );
        let _ = writeln!(
            s,
            "| Style | Pairs (seated) | Identity error (cm) | Identity lean change (°) | \
             Identity hand change (cm) | Target lean change (°) | Ground truth lean change \
             (°) | Target hand change (cm) | Ground truth hand change (cm) | Root-frame \
             key-joint error vs GT (cm) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for r in &self.rows {
            let _ = writeln!(
                s,
                "| {} | {} ({}) | {:.2} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
                r.style,
                r.pairs,
                r.seated,
                r.identity_cm.value(),
                r.identity.lean_deg.value(),
                r.identity.hand_height_cm.value(),
                r.paired.lean_deg.value(),
                r.truth.lean_deg.value(),
                r.paired.hand_height_cm.value(),
                r.truth.hand_height_cm.value(),
                r.root_key_cm.value()
            );
        }
        s
    }

    /// The distributions table (docs/DATA.md).
    pub fn distributions_markdown(&self) -> String {
        let mut s = String::from(
            "| Style | Clips (seated at rest) | Trunk lean at rest (°, negative back) min / \
             median / max | Hand height above the hips at rest (cm) min / median / max | \
             Walking speed (m/s) min / median / max |\n|---|---:|---|---|---|\n",
        );
        for d in self.varied.iter().chain(&self.default) {
            let f = |v: [f32; 3], p: usize| format!("{:.p$} / {:.p$} / {:.p$}", v[0], v[1], v[2]);
            let _ = writeln!(
                s,
                "| {} | {} ({}) | {} | {} | {} |",
                d.style,
                d.clips,
                d.seated,
                f(d.lean_deg, 0),
                f(d.hand_height_cm, 0),
                f(d.walk_speed, 2)
            );
        }
        s
    }
}

/// Run the varied section: `n` varied pairs of `seed` through `r` (named `method`).
pub fn run(seed: u64, n: usize, r: &dyn Retargeter, method: &str) -> anyhow::Result<VariedReport> {
    let varied = pairs(seed, n)?;
    let default = default_pairs(seed, n)?;
    Ok(VariedReport {
        seed,
        method: method.to_string(),
        rows: evaluate(&varied, r)?,
        varied: distributions(&varied, "all varied"),
        // Every default clip is `neutral`: only the all row.
        default: distributions(&default, "default (no style)")
            .pop()
            .into_iter()
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::CopySource;

    /// Copying the source is the identity: no error, no change; the ground truth on a target
    /// of another shape changes the posture (the figures see a difference when there is one).
    #[test]
    fn copy_source_has_no_identity_error_and_styles_are_reported() {
        let p = pairs(1, 4).unwrap();
        assert!(!p.is_empty());
        let rows = evaluate(&p, &CopySource).unwrap();
        let all = rows.last().unwrap();
        assert_eq!(all.style, "all");
        assert_eq!(all.pairs, p.len());
        assert_eq!(all.identity_cm.value(), 0.0);
        assert_eq!(all.identity.lean_deg.value(), 0.0);
        assert!(rows.len() >= 2, "at least one style row and `all`");
        let d = distributions(&p, "all varied");
        assert_eq!(d.last().unwrap().clips, p.len());
        assert!(d.iter().all(|d| d.walk_speed[0] > 0.3), "{d:?}");
    }
}
