//! Whole-body pose from a few targets: hips, heading, trunk lean, feet, wrists, gaze. The limbs
//! are solved with analytic two-bone IK; everything else is distributed rotation.

use super::ik::{bend_direction, from_xy, from_yx, two_bone};
use crate::skeleton::{GlobalPose, Joint, Pose, Skeleton};
use glam::{Quat, Vec3};

/// Where one foot is: the ankle position, its heading and toe pitch (positive = toe down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootTarget {
    pub ankle: Vec3,
    pub yaw: f32,
    pub pitch: f32,
}

/// A wrist goal blended with the hanging arm by `weight` in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandTarget {
    pub position: Vec3,
    pub weight: f32,
}

impl HandTarget {
    pub const NONE: HandTarget = HandTarget {
        position: Vec3::ZERO,
        weight: 0.0,
    };

    pub fn at(position: Vec3) -> HandTarget {
        HandTarget {
            position,
            weight: 1.0,
        }
    }
}

/// Everything the body solver needs for one frame. `[left, right]` order for pairs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyTargets {
    pub hips: Vec3,
    /// Heading of the pelvis; 0 faces +Z.
    pub yaw: f32,
    /// Pelvis tilt about its sideways axis (positive tips the top forward).
    pub pelvis_pitch: f32,
    /// Trunk pitch in the world (positive leans forward), spread over Spine..Spine2.
    pub lean: f32,
    /// Trunk twist about the vertical, spread over Spine..Spine2.
    pub twist: f32,
    pub feet: [FootTarget; 2],
    /// Wrist (hand joint) goals; weight 0 lets the arm hang (with `arm_swing`).
    pub hands: [HandTarget; 2],
    /// Forward swing of hanging arms, metres at the wrist (walking).
    pub arm_swing: [f32; 2],
    /// A point the head turns toward, and how much (0..1: blends gaze in and out smoothly).
    pub look_at: Option<(Vec3, f32)>,
    /// How far (0..1) the elbows drop down and in instead of bending out and back: 1 rests
    /// them on the knees when leaning far forward.
    pub elbows_down: f32,
}

/// Share of the trunk lean (beyond the base pelvis tilt) taken by the pelvis.
const PELVIS_SHARE: f32 = 0.6;

/// Dropped elbows lean inward by this much against straight down (over the knees, which are
/// closer together than the shoulders).
const ELBOW_DROP_IN: f32 = 0.3;

/// Largest toe-down roll of a foot behind the body, radians.
const MAX_HEEL_OFF: f32 = 0.6;

/// Ankle position after rolling a flat foot onto its toe by `pitch` (toe stays put).
fn heel_off(skel: &Skeleton, foot: &FootTarget, toe: Joint, pitch: f32) -> Vec3 {
    let flat = Quat::from_rotation_y(foot.yaw) * Quat::from_rotation_x(foot.pitch);
    let rolled = flat * Quat::from_rotation_x(pitch);
    let o = skel.offsets[toe.index()];
    let toe_pos = foot.ankle + flat * o;
    toe_pos - rolled * o
}

/// Solve a pose; `scratch` is reused for the partial forward kinematics.
pub fn solve(skel: &Skeleton, t: &BodyTargets, scratch: &mut GlobalPose) -> Pose {
    let mut pose = Pose::rest(t.hips);
    let yaw = Quat::from_rotation_y(t.yaw);
    // Leaning is mostly hip flexion: the pelvis takes a share of the trunk pitch, the spine
    // bends through the rest. (A spine-only lean barely moves the shoulders forward.)
    let pelvis = t.pelvis_pitch + PELVIS_SHARE * (t.lean - t.pelvis_pitch);
    pose.rotations[Joint::Hips.index()] = yaw * Quat::from_rotation_x(pelvis);
    let per = Quat::from_rotation_y(t.twist / 3.0) * Quat::from_rotation_x((t.lean - pelvis) / 3.0);
    for j in [Joint::Spine, Joint::Spine1, Joint::Spine2] {
        pose.rotations[j.index()] = per;
    }
    skel.forward_into(&pose, scratch);

    if let Some((target, weight)) = t.look_at {
        let neck = scratch.rotations[Joint::Neck.index()];
        let from = scratch.position(Joint::Head);
        // Gaze in the neck's frame, clamped to a comfortable range.
        let d = (neck.inverse() * (target - from)).normalize_or(Vec3::Z);
        let gaze_yaw = d.x.atan2(d.z).clamp(-1.0, 1.0);
        let gaze_pitch = (-d.y).asin().clamp(-0.5, 0.7);
        let w = 0.5 * weight.clamp(0.0, 1.0);
        let half = Quat::from_rotation_y(gaze_yaw * w) * Quat::from_rotation_x(gaze_pitch * w);
        pose.rotations[Joint::Neck.index()] = half;
        pose.rotations[Joint::Head.index()] = half;
    }

    let fwd = yaw * Vec3::Z;
    let up = Vec3::Y;
    let legs = [
        (
            Joint::LeftUpLeg,
            Joint::LeftLeg,
            Joint::LeftFoot,
            Joint::LeftToeBase,
        ),
        (
            Joint::RightUpLeg,
            Joint::RightLeg,
            Joint::RightFoot,
            Joint::RightToeBase,
        ),
    ];
    let reach = |knee: Joint, ankle: Joint| {
        0.999 * (skel.offsets[knee.index()].length() + skel.offsets[ankle.index()].length())
    };
    // A foot behind the body rolls onto its toes (heel off, toe fixed) before the pelvis has
    // to drop; the pelvis drops only as far as the legs cannot reach.
    let mut hips_drop = 0.0f32;
    for (side, &(hip, knee, ankle, toe)) in legs.iter().enumerate() {
        let rolled = heel_off(skel, &t.feet[side], toe, MAX_HEEL_OFF);
        let h = scratch.position(hip);
        let d = rolled - h;
        let horiz = Vec3::new(d.x, 0.0, d.z).length();
        let l = reach(knee, ankle);
        let max_up = (l * l - horiz * horiz).max(0.0).sqrt();
        hips_drop = hips_drop.max(-d.y - max_up);
    }
    if hips_drop > 0.0 {
        pose.hips.y -= hips_drop;
        skel.forward_into(&pose, scratch);
    }
    for (side, &(hip, knee, ankle, toe)) in legs.iter().enumerate() {
        let mut foot = t.feet[side];
        let h = scratch.position(hip);
        let l = reach(knee, ankle);
        // Smallest heel-off that lets the leg reach (bisection: a continuous roll, no steps).
        let mut pitch = 0.0;
        if heel_off(skel, &foot, toe, 0.0).distance(h) > l {
            let (mut lo, mut hi) = (0.0, MAX_HEEL_OFF);
            for _ in 0..20 {
                let mid = 0.5 * (lo + hi);
                if heel_off(skel, &foot, toe, mid).distance(h) > l {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            pitch = hi;
        }
        if pitch > 0.0 {
            foot.ankle = heel_off(skel, &foot, toe, pitch);
            foot.pitch += pitch;
        }
        let l1 = skel.offsets[knee.index()].length();
        let l2 = skel.offsets[ankle.index()].length();
        let foot_fwd = Quat::from_rotation_y(foot.yaw) * Vec3::Z;
        // Knees follow the body more than the foot: a foot turned against the body mid-turn
        // must not flip the knee to the other side.
        let pole = (fwd + foot_fwd * 0.5).normalize_or(fwd);
        let (k, a) = two_bone(h, foot.ankle, l1, l2, pole);
        // Both bones share the knee's hinge (local +X): the normal of the plane the leg bends
        // in. Building the frames from it (not from the pole per bone) keeps them from
        // flipping when a shin points along the pole (feet far forward).
        let u = (a - h).normalize_or(-up);
        let hinge = bend_direction(u, pole).cross(u).normalize_or(yaw * Vec3::X);
        let g_thigh = from_yx(h - k, hinge);
        let g_shin = from_yx(k - a, hinge);
        let g_foot = Quat::from_rotation_y(foot.yaw) * Quat::from_rotation_x(foot.pitch);
        let g_hips = scratch.rotations[Joint::Hips.index()];
        pose.rotations[hip.index()] = g_hips.inverse() * g_thigh;
        pose.rotations[knee.index()] = g_thigh.inverse() * g_shin;
        pose.rotations[ankle.index()] = g_shin.inverse() * g_foot;
    }

    for (side, (clavicle, shoulder, elbow, wrist)) in [
        (
            Joint::LeftShoulder,
            Joint::LeftArm,
            Joint::LeftForeArm,
            Joint::LeftHand,
        ),
        (
            Joint::RightShoulder,
            Joint::RightArm,
            Joint::RightForeArm,
            Joint::RightHand,
        ),
    ]
    .into_iter()
    .enumerate()
    {
        let s = scratch.position(shoulder);
        let l1 = skel.offsets[elbow.index()].length();
        let l2 = skel.offsets[wrist.index()].length();
        let trunk = scratch.rotations[Joint::Spine2.index()];
        let out = trunk * if side == 0 { Vec3::X } else { Vec3::NEG_X };
        // Elbows bend out, back and down (or, dropped, down and a little in).
        let mut pole = (out * 0.45 - trunk * Vec3::Z * 0.55 - up * 0.7).normalize();
        if t.elbows_down > 0.0 {
            let down = (-up - out * ELBOW_DROP_IN).normalize();
            pole = pole.lerp(down, t.elbows_down.min(1.0)).normalize_or(down);
        }
        // A hanging arm: wrist below the shoulder, slightly out and forward, plus swing.
        let fwd_t = trunk * Vec3::Z;
        let idle = s + out * (0.04 * skel.height / 1.8) - up * ((l1 + l2) * 0.95)
            + fwd_t * (0.03 * skel.height / 1.8 + t.arm_swing[side]);
        let goal = t.hands[side];
        let wrist = super::curve::arc(idle, goal.position, goal.weight.clamp(0.0, 1.0));
        let (e, w) = two_bone(s, wrist, l1, l2, pole);
        let u = (w - s).normalize_or(-up);
        let v = bend_direction(u, pole);
        let (g_upper, g_fore) = if side == 0 {
            let hinge = u.cross(v);
            (from_xy(e - s, hinge), from_xy(w - e, hinge))
        } else {
            let hinge = v.cross(u);
            (from_xy(s - e, hinge), from_xy(e - w, hinge))
        };
        let g_clav = scratch.rotations[clavicle.index()];
        pose.rotations[shoulder.index()] = g_clav.inverse() * g_upper;
        pose.rotations[elbow.index()] = g_upper.inverse() * g_fore;
    }
    pose
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing(skel: &Skeleton) -> BodyTargets {
        let s = skel.scale();
        BodyTargets {
            hips: Vec3::new(0.0, 0.93 * s, 0.0),
            yaw: 0.0,
            pelvis_pitch: 0.0,
            lean: 0.0,
            twist: 0.0,
            feet: [
                FootTarget {
                    ankle: Vec3::new(0.1 * s, 0.08 * s, 0.0),
                    yaw: 0.0,
                    pitch: 0.0,
                },
                FootTarget {
                    ankle: Vec3::new(-0.1 * s, 0.08 * s, 0.0),
                    yaw: 0.0,
                    pitch: 0.0,
                },
            ],
            hands: [HandTarget::NONE; 2],
            arm_swing: [0.0; 2],
            look_at: None,
            elbows_down: 0.0,
        }
    }

    #[test]
    fn limbs_reach_their_targets() {
        let skel = Skeleton::new(1.7);
        let mut scratch = GlobalPose::default();
        let mut t = standing(&skel);
        t.yaw = 0.7;
        t.lean = 0.3;
        t.hands[0] = HandTarget::at(Vec3::new(0.3, 1.05, 0.2));
        t.hands[1] = HandTarget::at(Vec3::new(-0.05, 1.0, 0.3));
        let g = skel.forward(&solve(&skel, &t, &mut scratch));
        assert!((g.position(Joint::LeftFoot) - t.feet[0].ankle).length() < 1e-3);
        assert!((g.position(Joint::RightFoot) - t.feet[1].ankle).length() < 1e-3);
        assert!((g.position(Joint::LeftHand) - t.hands[0].position).length() < 1e-3);
        assert!((g.position(Joint::RightHand) - t.hands[1].position).length() < 1e-3);
        // Knees bend forward, elbows backward/outward.
        let fwd = Quat::from_rotation_y(t.yaw) * Vec3::Z;
        let knee = g.position(Joint::LeftLeg)
            - (g.position(Joint::LeftUpLeg) + g.position(Joint::LeftFoot)) * 0.5;
        assert!(knee.dot(fwd) > 0.0);
        let elbow = g.position(Joint::RightForeArm)
            - (g.position(Joint::RightArm) + g.position(Joint::RightHand)) * 0.5;
        assert!(elbow.dot(fwd) < 0.0);
        // Feet stay flat: toes at the ankle's side, low.
        assert!(g.position(Joint::LeftToeBase).y < 0.05);
    }

    #[test]
    fn idle_arms_hang_beside_the_body() {
        let skel = Skeleton::default();
        let g = skel.forward(&solve(&skel, &standing(&skel), &mut GlobalPose::default()));
        for (hand, shoulder) in [
            (Joint::LeftHand, Joint::LeftArm),
            (Joint::RightHand, Joint::RightArm),
        ] {
            let d = g.position(hand) - g.position(shoulder);
            assert!(d.y < -0.45, "{hand:?} hangs: {d}");
            assert!(d.x.abs() < 0.1);
        }
    }
}
