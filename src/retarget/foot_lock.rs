//! Foot locking: a toe that the solved pose puts on the ground is pinned where it landed until
//! the key pose lifts it or moves away from it; the foot then catches up in a short lifted step.
//!
//! Why: generated key poses jitter by millimetres to centimetres a frame, and the whole-body
//! LM follows them, so planted feet skated (FS 0.35–0.82 against 0.0016 for the data; FS,
//! docs/EVAL.md "Metrics", counts any grounded toe faster than 1 cm/s). The paper reports
//! FS ≈ 0.02 without saying how its feet are kept; pinning planted feet is the standard remedy
//! in motion synthesis.

use super::Tuning;
use crate::sensing::contact::TOE_GROUND_HEIGHT;
use crate::skeleton::{GlobalPose, Pose, Skeleton};
use crate::solve::feet::{Leg, shift_foot};
use glam::Vec3;

/// A grounded toe whose solved position moves slower than this (m/s, 1.8 m body) gets pinned.
pub const LOCK_SPEED: f32 = 1.5;
/// A pin lets go when the solved toe is this far from it horizontally (metres, 1.8 m body):
/// the key pose has moved on, a pin would stretch the leg.
pub const RELEASE_DISTANCE: f32 = 0.10;
/// A pin lets go when the solved toe rises this much above the ground threshold (metres).
pub const LIFT_MARGIN: f32 = 0.01;
/// A released foot catches up with the key pose in a short step of this many frames: lifted
/// to at least [`STEP_CLEARANCE`] and carried over (smoothstep), then set down straight.
/// Easing it along the floor instead would be the very sliding the lock removes.
pub const STEP_FRAMES: u32 = 5;
/// Lowest toe height during a catch-up step (metres, 1.8 m body): clear of the 4 cm "on the
/// ground" threshold of FS.
pub const STEP_CLEARANCE: f32 = 0.06;
/// A pin further than this from the solved toe (metres, 1.8 m body) was not outrun by a step,
/// which a pin lets go of just past [`RELEASE_DISTANCE`], but by a jump of the whole body: a
/// teleport, or one bad frame inside the world bound (docs/RELIABILITY.md). The foot follows at
/// once; a catch-up step would drag it back across the jump for [`STEP_FRAMES`] frames, past
/// the leg's reach. A stride of a 1.8 m body is about 0.7 m.
pub const MAX_STEP: f32 = 1.0;

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
struct Foot {
    /// The pinned toe position (world); `None` while free.
    pin: Option<Vec3>,
    /// A catch-up step under way: the horizontal offset at release and the frames done.
    step: Option<(Vec3, u32)>,
    /// The solved (unpinned) toe of the previous frame.
    last: Option<Vec3>,
    /// The toe as output the previous frame.
    shown: Option<Vec3>,
}

/// Per-session state of both feet.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FootLock {
    feet: [Foot; 2],
}

impl FootLock {
    /// Pin or step the feet of `pose` (just solved; `global` its forward kinematics, updated in
    /// place). A foot marked in `keep` follows the solve (the source's own foot: pinning it
    /// would change the performance); a pin it had is let go through a catch-up step. Returns
    /// how many feet are pinned this frame.
    pub fn apply(
        &mut self,
        skeleton: &Skeleton,
        pose: &mut Pose,
        global: &mut GlobalPose,
        fps: f32,
        keep: [bool; 2],
        tune: &Tuning,
    ) -> usize {
        let s = skeleton.scale();
        let ground = TOE_GROUND_HEIGHT * s;
        let mut pinned = 0;
        for ((foot, leg), keep) in self.feet.iter_mut().zip(Leg::BOTH).zip(keep) {
            let solved = global.position(leg.toe());
            let speed = foot
                .last
                .map_or(f32::INFINITY, |l| (solved - l).with_y(0.0).length() * fps);
            foot.last = Some(solved);
            foot.pin = match foot.pin {
                Some(p)
                    if !keep
                        && solved.y < ground + tune.lift_margin * s
                        && (p - solved).with_y(0.0).length() < tune.release_distance * s =>
                {
                    Some(p)
                }
                Some(p) => {
                    let offset = (p - solved).with_y(0.0);
                    foot.step = (offset.length() <= tune.max_step * s).then_some((offset, 0));
                    None
                }
                // Pin where the toe was shown the frame before: a landing foot comes straight
                // down instead of touching down mid-stride (that frame would count as sliding).
                None if !keep
                    && foot.step.is_none()
                    && solved.y < ground
                    && speed < tune.lock_speed * s =>
                {
                    Some(foot.shown.unwrap_or(solved).with_y(solved.y))
                }
                None => None,
            };
            let shift = match (foot.pin, &mut foot.step) {
                (Some(p), _) => {
                    pinned += 1;
                    (p - solved).with_y(0.0)
                }
                (None, Some((offset, done))) => {
                    *done += 1;
                    let t = (*done - 1) as f32 / (tune.step_frames - 1) as f32;
                    let carried = t * t * (3.0 - 2.0 * t);
                    let lift = (tune.step_clearance * s - solved.y).max(0.0);
                    let shift = *offset * (1.0 - carried) + Vec3::Y * lift;
                    if *done >= tune.step_frames {
                        foot.step = None;
                    }
                    shift
                }
                (None, None) => Vec3::ZERO,
            };
            if shift.length_squared() > 1e-12 {
                shift_foot(skeleton, pose, global, leg, shift);
            }
            let shown = global.position(leg.toe());
            foot.shown = Some(shown);
        }
        pinned
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::Joint;

    /// A standing pose, knees slightly bent (so a foot can move), drifting by `drift` metres a
    /// frame along +X.
    fn drifting(s: &Skeleton, frame: usize, drift: f32) -> Pose {
        let mut p = s.rest_pose();
        // Thigh and shin 0.3 rad off vertical lower the hips ≈ 3.8 cm; the feet stay level.
        p.hips.y -= 0.038;
        for leg in Leg::BOTH {
            let [hip, knee, ankle, _] = leg.chain().map(Joint::index);
            p.rotations[hip] = glam::Quat::from_rotation_x(-0.3);
            p.rotations[knee] = glam::Quat::from_rotation_x(0.6);
            p.rotations[ankle] = glam::Quat::from_rotation_x(-0.3);
        }
        p.hips.x += drift * frame as f32;
        p
    }

    #[test]
    fn jittering_planted_feet_stay_pinned() {
        let s = Skeleton::default();
        let mut lock = FootLock::default();
        let mut first = None;
        for f in 0..30 {
            // ±5 mm jitter around a fixed stance.
            let jitter = if f % 2 == 0 { 0.005 } else { -0.005 };
            let mut p = drifting(&s, 0, 0.0);
            p.hips.x += jitter;
            let mut g = s.forward(&p);
            // The first frame has no speed yet: nothing is pinned before the second.
            assert_eq!(
                lock.apply(&s, &mut p, &mut g, 30.0, [false; 2], &Tuning::default()),
                if f == 0 { 0 } else { 2 }
            );
            let toe = s.forward(&p).position(Joint::LeftToeBase);
            if f > 0 {
                let first = *first.get_or_insert(toe);
                assert!(toe.distance(first) < 1e-4, "frame {f}: {toe} vs {first}");
            }
        }
    }

    #[test]
    fn drifting_away_releases_the_pin_and_steps_over() {
        let s = Skeleton::default();
        let mut lock = FootLock::default();
        let mut released = None;
        let mut prev: Option<Vec3> = None;
        for f in 0..40 {
            let mut p = drifting(&s, f, 0.01); // 0.3 m/s along the floor: a skating key pose
            let mut g = s.forward(&p);
            let pinned = lock.apply(&s, &mut p, &mut g, 30.0, [false; 2], &Tuning::default());
            let toe = s.forward(&p).position(Joint::LeftToeBase);
            if f > 0 && pinned == 0 && released.is_none() {
                released = Some(f);
            }
            // The shown toe never moves along the floor below the FS ground height.
            if let Some(q) = prev {
                let moved = (toe - q).with_y(0.0).length();
                assert!(
                    toe.y >= TOE_GROUND_HEIGHT || moved < 1e-4,
                    "frame {f}: slid {moved} m"
                );
            }
            prev = Some(toe);
        }
        // Pinned at frame 1, released once the key pose is RELEASE_DISTANCE away (1 cm a frame).
        let r = released.expect("the pin never let go");
        assert!((10..=12).contains(&r), "released at {r}");
        // Pin, step, pin…: the foot never falls further behind than the release distance.
        let mut p = drifting(&s, 40, 0.01);
        let mut g = s.forward(&p);
        lock.apply(&s, &mut p, &mut g, 30.0, [false; 2], &Tuning::default());
        let key = s
            .forward(&drifting(&s, 40, 0.01))
            .position(Joint::LeftToeBase);
        let behind = (g.position(Joint::LeftToeBase) - key).with_y(0.0).length();
        assert!(
            behind < RELEASE_DISTANCE + 0.011,
            "{behind} m behind the key pose"
        );
    }

    /// One frame far away (hips 100 m off, inside the world bound): from the frame the body is
    /// back, the feet are where a run without that frame puts them (no step dragged across).
    #[test]
    fn a_one_frame_jump_is_not_stepped_back_across() {
        let s = Skeleton::default();
        let (mut clean, mut jumped) = (FootLock::default(), FootLock::default());
        for f in 0..20 {
            let mut a = drifting(&s, 0, 0.0);
            let mut ga = s.forward(&a);
            clean.apply(&s, &mut a, &mut ga, 30.0, [false; 2], &Tuning::default());
            let mut b = drifting(&s, 0, 0.0);
            if f == 10 {
                b.hips.x += 100.0;
            }
            let mut gb = s.forward(&b);
            jumped.apply(&s, &mut b, &mut gb, 30.0, [false; 2], &Tuning::default());
            if f > 10 {
                for toe in [Joint::LeftToeBase, Joint::RightToeBase] {
                    let d = ga.position(toe).distance(gb.position(toe));
                    assert!(
                        d < 1e-3,
                        "frame {f}: {toe:?} {d} m from the run without the jump"
                    );
                }
            }
        }
    }

    #[test]
    fn lifted_or_fast_feet_are_left_alone() {
        let s = Skeleton::default();
        let mut lock = FootLock::default();
        for f in 0..10 {
            let mut p = drifting(&s, f, 0.08); // 2.4 m/s: a step, not a plant
            let want = s.forward(&p);
            let mut g = want;
            let pinned = lock.apply(&s, &mut p, &mut g, 30.0, [false; 2], &Tuning::default());
            assert_eq!(pinned, 0, "frame {f}");
            assert_eq!(p, drifting(&s, f, 0.08));
        }
        let mut lock = FootLock::default();
        let mut p = drifting(&s, 0, 0.0);
        p.hips.y += 0.2;
        let mut g = s.forward(&p);
        assert_eq!(
            lock.apply(&s, &mut p, &mut g, 30.0, [false; 2], &Tuning::default()),
            0
        );
    }
}
