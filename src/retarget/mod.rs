//! Retargeting (docs/ARCHITECTURE.md "One frame through the method"): `Session` composes sensing,
//! inference, hand targets and the whole-body solve per frame; `retarget_clip` runs a whole clip
//! through one session. The one place that composes the pure core; used by the CLI, the tests and
//! the server alike.

mod foot_lock;
mod labels;
mod options;
pub mod rate;
mod seat;
mod session;
pub mod tuning;

pub use foot_lock::FootLock;
pub use labels::LabelRules;
pub use options::{
    FPS_RANGE, HEIGHT_RANGE, MODEL_FPS, Method, SessionOptions, WeightOverrides, check_fps,
    check_height, default_weights,
};
pub use session::{
    ENGAGE_FRAMES, ENGAGED_HAND_FACTOR, REGULARIZER, Session, SessionConfig, SessionState,
    StageTimings, StepOutput,
};
pub use tuning::Tuning;

use crate::infer::{Generator, InferError};
use crate::scene::Label;
use crate::sensing::contact::ContactLabels;
use crate::skeleton::{Pose, Skeleton};

#[derive(Debug, thiserror::Error)]
pub enum RetargetError {
    #[error("{field}: {msg}")]
    Config { field: &'static str, msg: String },
    #[error("label rule `{rule}`: {msg}")]
    Rule { rule: String, msg: String },
    #[error("frame {index}: {msg}")]
    Frame { index: u64, msg: String },
    #[error("clip: {0}")]
    Clip(String),
    #[error(
        "the target scene has no surface for what the source touches ({labels}); add that furniture to the target scene or map it with a label rule, e.g. desk=board"
    )]
    NoSurface { labels: String },
    #[error("finish() called without a prepared frame")]
    Order,
    #[error("model output: {0}")]
    Model(String),
    #[error(transparent)]
    Infer(#[from] InferError),
}

impl RetargetError {
    /// The request field at fault, for wire errors (gRPC details, problem+json).
    pub fn field(&self) -> Option<String> {
        match self {
            RetargetError::Config { field, .. } => Some((*field).to_string()),
            RetargetError::Rule { .. } => Some("label_rules".into()),
            RetargetError::Frame { index, .. } => Some(format!("frames[{index}]")),
            RetargetError::Clip(_) => Some("frames".into()),
            RetargetError::NoSurface { .. } => Some("target_scene".into()),
            _ => None,
        }
    }

    /// Whether the caller's input is at fault (INVALID_ARGUMENT / 422) rather than the server.
    pub fn is_input_error(&self) -> bool {
        !matches!(
            self,
            RetargetError::Order | RetargetError::Model(_) | RetargetError::Infer(_)
        )
    }
}

/// Furniture labels the source clip touches that the target scene (after the rules) cannot offer.
/// Ground is always there; contacts explicitly mapped to null are fine.
pub fn missing_surfaces(cfg: &SessionConfig, poses: &[Pose]) -> Vec<Label> {
    let skel = Skeleton::new(cfg.height);
    let mut g = Default::default();
    let mut touched = [false; crate::scene::LABEL_COUNT];
    for p in poses {
        skel.forward_into(p, &mut g);
        let c = ContactLabels::sense(&cfg.source, &g, cfg.height);
        for (on, l) in c.body.iter().zip(c.furniture) {
            if *on {
                touched[l.index()] = true;
            }
        }
    }
    Label::ALL
        .iter()
        .copied()
        .filter(|&l| touched[l.index()] && l != Label::Ground && l != Label::Null)
        .filter(|&l| {
            let explicit_drop = cfg.rules.explicit(l) == Some(None);
            !explicit_drop && cfg.rules.remap(l, &cfg.target).is_none()
        })
        .collect()
}

/// How low the pelvis must be, as a share of the skeleton's standing hips height, for a frame to
/// look seated (a standing or walking pelvis stays above 90 %; a sitter's is near 60 %).
pub const SEATED_HIPS_SHARE: f32 = 0.75;

/// The warning every interface gives for [`seated_without_seat`] frames (`None`: none).
pub fn seat_warning(unseated: &[usize]) -> Option<String> {
    let first = unseated.first()?;
    Some(format!(
        "{} frames (first: frame {first}) sit as low as a seated pelvis but the source scene has \
         no surface under it; they follow the source without seat adaptation (is the seat \
         missing from the source scene?)",
        unseated.len()
    ))
}

/// Frames whose pelvis is as low as a sitter's while the source scene has nothing under it to sit
/// on (no contact, no furniture straight below within the hips' height): the scene probably lacks
/// the seat the motion was performed on. They still retarget, following the source; callers
/// report them as a warning.
pub fn seated_without_seat(cfg: &SessionConfig, poses: &[Pose]) -> Vec<usize> {
    let skel = Skeleton::new(cfg.height);
    let low = SEATED_HIPS_SHARE * skel.hips_height();
    let mut g = Default::default();
    let mut out = Vec::new();
    for (i, p) in poses.iter().enumerate() {
        skel.forward_into(p, &mut g);
        let hips = g.position(crate::skeleton::Joint::Hips);
        if hips.y >= low {
            continue;
        }
        let c = ContactLabels::sense(&cfg.source, &g, cfg.height);
        let seated = c
            .touches(crate::skeleton::Effector::Base)
            .is_some_and(|l| !matches!(l, Label::Ground | Label::Null));
        let below = cfg
            .source
            .cast_ray(hips, glam::Vec3::NEG_Y)
            .is_some_and(|h| !matches!(h.label, Label::Ground | Label::Null));
        if !seated && !below {
            out.push(i);
        }
    }
    out
}

/// Retarget a whole clip (canonical poses at `cfg.fps`) with one session. Checks the clip first
/// (empty, non-finite joints) and that the target can host the interaction; then answers every
/// frame in order, at the clip's own rate (the session steps at [`MODEL_FPS`], [`rate`]). `progress` is called with (done, total) frames.
pub fn retarget_clip(
    cfg: SessionConfig,
    poses: &[Pose],
    g: &dyn Generator,
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<StepOutput>, RetargetError> {
    let total = poses.len();
    retarget_clip_observed(cfg, poses, g, |_, o| progress(o.index as usize + 1, total))
}

/// [`retarget_clip`], calling `observe` after each frame with the session and the frame's
/// answer (to read what the session sensed, e.g. [`Session::target_iiw`]).
pub fn retarget_clip_observed(
    cfg: SessionConfig,
    poses: &[Pose],
    g: &dyn Generator,
    mut observe: impl FnMut(&Session, &StepOutput),
) -> Result<Vec<StepOutput>, RetargetError> {
    if poses.is_empty() {
        return Err(RetargetError::Clip("has no frames".into()));
    }
    for (i, p) in poses.iter().enumerate() {
        session::checked(p, i as u64)?;
    }
    let missing = missing_surfaces(&cfg, poses);
    if !missing.is_empty() {
        let labels = missing
            .iter()
            .map(|l| l.name())
            .collect::<Vec<_>>()
            .join(", ");
        return Err(RetargetError::NoSurface { labels });
    }
    // Another rate than the models' is converted inside the session (`rate::Clock`).
    let mut s = Session::new(cfg, g.info())?;
    let mut out = Vec::with_capacity(poses.len());
    for p in poses {
        let o = s.step(p, g)?;
        observe(&s, &o);
        out.push(o);
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests;
