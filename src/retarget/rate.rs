//! Frame-rate conversion: the models learned 30 FPS per-frame displacements (root velocities,
//! the previous key pose), so a session always steps at [`MODEL_FPS`] and a [`Clock`] turns
//! the client's frames, at any rate, into those model ticks and back.
//!
//! A frame at time `t` first runs every model tick at or before `t` (the source pose at each
//! tick interpolated between the two client frames around it, so no future frame is needed:
//! streams stay causal). It is then answered from the latest tick, carried forward by the
//! source's own motion since that tick ([`carry`]). So a frame that falls on a tick gets that
//! tick's answer exactly, a 30 FPS client gets the session's answers unchanged, and the same
//! motion sent at 60 and 120 FPS meets the same ticks and gets the same answers.

use super::MODEL_FPS;
use super::session::StepOutput;
use crate::skeleton::{JOINT_COUNT, Pose, Skeleton};

/// Two times closer than this (seconds) are the same instant: a frame on a tick.
const SAME_INSTANT: f64 = 1e-6;

/// The model ticks a client's frames at `fps` call for, and the answers they get.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Clock {
    fps: f64,
    /// Client frames seen.
    frames: u64,
    /// The previous client frame (to interpolate a tick between it and the next).
    prev: Option<Pose>,
    /// The next model tick to run.
    tick: u64,
    /// The latest tick run: its source pose and its answer.
    last: Option<(Pose, StepOutput)>,
}

/// A rate within this share of a whole number of FPS is that number: BVH stores the frame
/// time rounded (0.033333 s is 30.0003 FPS), which would otherwise slide the frames off the
/// model ticks over a long clip.
const WHOLE_FPS: f64 = 1e-4;

impl Clock {
    pub fn new(fps: f32) -> Clock {
        let fps = fps as f64;
        let whole = fps.round();
        Clock {
            fps: if (fps - whole).abs() <= WHOLE_FPS * fps {
                whole
            } else {
                fps
            },
            frames: 0,
            prev: None,
            tick: 0,
            last: None,
        }
    }

    /// Client frames pushed so far (the index of the next one).
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Takes the next client frame; fills `ticks` with the source poses of the model ticks it
    /// completes (none, one or several), to step in order and hand back with [`Clock::ticked`].
    pub fn push(&mut self, frame: &Pose, ticks: &mut Vec<Pose>) {
        ticks.clear();
        let t = self.frames as f64 / self.fps;
        loop {
            let at = self.tick as f64 / MODEL_FPS as f64;
            if at > t + SAME_INSTANT {
                break;
            }
            let pose = match &self.prev {
                Some(prev) if at < t - SAME_INSTANT => {
                    let w = 1.0 - (t - at) * self.fps;
                    lerp(prev, frame, w.clamp(0.0, 1.0) as f32)
                }
                _ => *frame,
            };
            ticks.push(pose);
            self.tick += 1;
        }
        self.prev = Some(*frame);
        self.frames += 1;
    }

    /// A tick's answer, in the order [`Clock::push`] listed the ticks.
    pub fn ticked(&mut self, source: Pose, out: StepOutput) {
        self.last = Some((source, out));
    }

    /// The answer to the frame last pushed, once its ticks are in; `None` before the first
    /// tick has been handed back.
    pub fn answer(&self, skeleton: &Skeleton) -> Option<StepOutput> {
        let (source, out) = self.last.as_ref()?;
        let frame = self.prev.as_ref()?;
        let mut answer = out.clone();
        answer.index = self.frames - 1;
        let t = (self.frames - 1) as f64 / self.fps;
        let at = (self.tick - 1) as f64 / MODEL_FPS as f64;
        if (t - at).abs() > SAME_INSTANT {
            answer.pose = carry(&out.pose, source, frame);
            answer.global = skeleton.forward(&answer.pose);
        }
        Some(answer)
    }
}

/// `solved` (the answer to `from`) moved on by the source's motion from `from` to `to`: the
/// hips by the source's displacement and world turn, every other joint by its local turn.
pub fn carry(solved: &Pose, from: &Pose, to: &Pose) -> Pose {
    let mut out = *solved;
    out.hips = solved.hips + (to.hips - from.hips);
    out.rotations[0] =
        (to.rotations[0] * from.rotations[0].inverse() * solved.rotations[0]).normalize();
    for k in 1..JOINT_COUNT {
        out.rotations[k] =
            (solved.rotations[k] * from.rotations[k].inverse() * to.rotations[k]).normalize();
    }
    out
}

/// Hips lerped, rotations slerped.
fn lerp(a: &Pose, b: &Pose, w: f32) -> Pose {
    let mut out = *a;
    out.hips = a.hips.lerp(b.hips, w);
    for k in 0..JOINT_COUNT {
        out.rotations[k] = a.rotations[k].slerp(b.rotations[k], w).normalize();
    }
    out
}

/// The pose at time `t` seconds of a clip at `fps` (hips lerped, rotations slerped; clamped to
/// the clip's ends).
pub fn pose_at(poses: &[Pose], fps: f32, t: f32) -> Pose {
    let last = poses.len().saturating_sub(1);
    let x = (t * fps).clamp(0.0, last as f32);
    let i = (x.floor() as usize).min(last);
    let j = (i + 1).min(last);
    let w = x - i as f32;
    lerp(&poses[i], &poses[j], w)
}

/// Frames at `to` FPS covering the same duration as `poses` at `from` FPS (the last frame's
/// time included).
pub fn resample(poses: &[Pose], from: f32, to: f32) -> Vec<Pose> {
    if poses.is_empty() {
        return Vec::new();
    }
    let duration = (poses.len() - 1) as f32 / from;
    let n = (duration * to).round() as usize + 1;
    (0..n)
        .map(|k| pose_at(poses, from, k as f32 / to))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Quat, Vec3};

    fn clip(fps: f32, seconds: f32) -> Vec<Pose> {
        let n = (seconds * fps) as usize + 1;
        (0..n)
            .map(|i| {
                let t = i as f32 / fps;
                let mut p = Pose::rest(Vec3::new(t, 0.9, 0.0));
                p.rotations[0] = Quat::from_rotation_y(0.5 * t);
                p
            })
            .collect()
    }

    fn ticks_of(fps: f32, frames: &[Pose]) -> Vec<Vec<Pose>> {
        let mut clock = Clock::new(fps);
        let mut ticks = Vec::new();
        frames
            .iter()
            .map(|f| {
                clock.push(f, &mut ticks);
                ticks.clone()
            })
            .collect()
    }

    #[test]
    fn model_ticks_fall_at_30_fps_whatever_the_client_rate() {
        // 30 FPS: one tick per frame, the frame itself.
        let src = clip(30.0, 1.0);
        for (f, t) in src.iter().zip(ticks_of(30.0, &src)) {
            assert_eq!(t, vec![*f]);
        }
        // 120 FPS: a tick every 4th frame, on it.
        let src = clip(120.0, 1.0);
        let ticks = ticks_of(120.0, &src);
        for (i, t) in ticks.iter().enumerate() {
            assert_eq!(t.len(), usize::from(i % 4 == 0), "frame {i}");
        }
        // 24 FPS (below the model rate, off the ticks): every tick at or before the frame,
        // interpolated between the frames around it.
        let src = clip(24.0, 1.0);
        let ticks: Vec<Pose> = ticks_of(24.0, &src).into_iter().flatten().collect();
        assert_eq!(ticks.len(), 31);
        for (k, p) in ticks.iter().enumerate() {
            assert!((p.hips.x - k as f32 / 30.0).abs() < 1e-5, "tick {k}");
        }
    }

    #[test]
    fn carrying_an_answer_by_the_source_motion_keeps_an_unchanged_source() {
        let src = clip(60.0, 1.0);
        let (a, b) = (&src[10], &src[11]);
        let carried = carry(a, a, b);
        assert!(carried.hips.distance(b.hips) < 1e-6);
        for k in 0..JOINT_COUNT {
            assert!(carried.rotations[k].angle_between(b.rotations[k]) < 1e-4);
        }
        // An answer 5 cm to the side stays 5 cm to the side.
        let mut moved = *a;
        moved.hips.z += 0.05;
        let carried = carry(&moved, a, b);
        assert!((carried.hips - b.hips - Vec3::new(0.0, 0.0, 0.05)).length() < 1e-6);
    }

    #[test]
    fn resampling_keeps_the_motion_and_the_duration() {
        let src = clip(60.0, 2.0);
        let out = resample(&src, 60.0, 30.0);
        assert_eq!(out.len(), 61);
        for (k, p) in out.iter().enumerate() {
            let t = k as f32 / 30.0;
            assert!((p.hips.x - t).abs() < 1e-5);
            let want = Quat::from_rotation_y(0.5 * t);
            assert!(p.rotations[0].angle_between(want) < 1e-4);
        }
        // Down and back up returns the original frames of a smooth clip.
        let back = resample(&out, 30.0, 60.0);
        assert_eq!(back.len(), src.len());
        for (a, b) in back.iter().zip(&src) {
            assert!(a.hips.distance(b.hips) < 1e-5);
        }
        assert!(resample(&[], 30.0, 60.0).is_empty());
    }
}
