//! Exact foot placement after the whole-body solve: move one foot rigidly by a shift, bending
//! only that leg (hip and knee by analytic two-bone IK, the ankle re-aimed at the toe). The LM
//! fits key joints in a least-squares sense, so a planted toe still creeps by millimetres a frame
//! — enough to count as sliding at the 1 cm/s of the FS metric; this makes the plant exact.

use crate::skeleton::{GlobalPose, Joint, Pose, Skeleton};
use glam::{Quat, Vec3};

/// One leg's joint chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Leg {
    Left,
    Right,
}

impl Leg {
    pub const BOTH: [Leg; 2] = [Leg::Left, Leg::Right];

    /// (hip, knee, ankle, toe).
    pub fn chain(self) -> [Joint; 4] {
        match self {
            Leg::Left => [
                Joint::LeftUpLeg,
                Joint::LeftLeg,
                Joint::LeftFoot,
                Joint::LeftToeBase,
            ],
            Leg::Right => [
                Joint::RightUpLeg,
                Joint::RightLeg,
                Joint::RightFoot,
                Joint::RightToeBase,
            ],
        }
    }

    pub fn toe(self) -> Joint {
        self.chain()[3]
    }
}

/// Move `leg`'s ankle and toe by `shift` (world, metres) keeping the foot's orientation, by
/// rotating the hip, knee and ankle of `pose`; `global` (the forward kinematics of `pose`) is
/// updated for the leg. An unreachable ankle ends on the reachable shell with the toe aimed at
/// its target. Returns where the toe ended.
pub fn shift_foot(
    skeleton: &Skeleton,
    pose: &mut Pose,
    global: &mut GlobalPose,
    leg: Leg,
    shift: Vec3,
) -> Vec3 {
    let [hip, knee, ankle, toe] = leg.chain().map(Joint::index);
    let parent = Joint::Hips.index();
    let (h, k, a, t) = (
        global.positions[hip],
        global.positions[knee],
        global.positions[ankle],
        global.positions[toe],
    );
    let (ankle_to, toe_to) = (a + shift, t + shift);
    let (l1, l2) = (
        skeleton.offsets[knee].length(),
        skeleton.offsets[ankle].length(),
    );
    // Bend the knee the way it bends now; a straight leg falls back to the pelvis' forward.
    let pole = (k - h) + global.rotations[parent] * Vec3::Z * 0.05;
    let (k2, a2) = two_bone(h, ankle_to, l1, l2, pole);

    let r_hip = Quat::from_rotation_arc(dir(k - h), dir(k2 - h)) * global.rotations[hip];
    let r_knee0 = r_hip * pose.rotations[knee];
    let shin = r_knee0 * skeleton.offsets[ankle];
    let r_knee = Quat::from_rotation_arc(dir(shin), dir(a2 - k2)) * r_knee0;
    let r_ankle0 = r_knee * pose.rotations[ankle];
    let foot = r_ankle0 * skeleton.offsets[toe];
    let r_ankle = Quat::from_rotation_arc(dir(foot), dir(toe_to - a2)) * r_ankle0;

    pose.rotations[hip] = (global.rotations[parent].inverse() * r_hip).normalize();
    pose.rotations[knee] = (r_hip.inverse() * r_knee).normalize();
    pose.rotations[ankle] = (r_knee.inverse() * r_ankle).normalize();
    global.rotations[hip] = r_hip;
    global.rotations[knee] = r_knee;
    global.rotations[ankle] = r_ankle;
    global.positions[knee] = h + r_hip * skeleton.offsets[knee];
    global.positions[ankle] = global.positions[knee] + r_knee * skeleton.offsets[ankle];
    global.positions[toe] = global.positions[ankle] + r_ankle * skeleton.offsets[toe];
    global.rotations[toe] = r_ankle * pose.rotations[toe];
    global.positions[toe]
}

fn dir(v: Vec3) -> Vec3 {
    v.normalize_or(Vec3::NEG_Y)
}

/// Where the middle joint (knee, elbow) of a two-bone chain goes, and where the chain ends.
///
/// `root` is the hip/shoulder, `target` the ankle/wrist, `l1`, `l2` the bone lengths and `pole`
/// the direction the middle joint should bend toward. Unreachable targets are pulled onto the
/// reachable shell. Shared with the synthesizer (`synth::motion::ik`).
pub fn two_bone(root: Vec3, target: Vec3, l1: f32, l2: f32, pole: Vec3) -> (Vec3, Vec3) {
    let to = target - root;
    let dist = to.length();
    let u = if dist > 1e-6 { to / dist } else { Vec3::NEG_Y };
    // Keep a little bend so the knee/elbow direction stays defined.
    let max = (l1 + l2) * 0.9995;
    let min = (l1 - l2).abs() + 1e-4;
    let d = dist.clamp(min, max);
    let end = root + u * d;
    let cos_a = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let sin_a = (1.0 - cos_a * cos_a).max(0.0).sqrt();
    let v = bend_direction(u, pole);
    (root + u * (l1 * cos_a) + v * (l1 * sin_a), end)
}

/// `pole` made orthogonal to the unit vector `u` (a fallback keeps it defined when parallel).
pub fn bend_direction(u: Vec3, pole: Vec3) -> Vec3 {
    let v = pole - u * pole.dot(u);
    v.try_normalize()
        .unwrap_or_else(|| u.any_orthonormal_vector())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bent_pose(s: &Skeleton) -> Pose {
        let mut p = s.rest_pose();
        p.hips.y -= 0.08;
        for leg in Leg::BOTH {
            let [hip, knee, ankle, _] = leg.chain().map(Joint::index);
            p.rotations[hip] = Quat::from_rotation_x(-0.4);
            p.rotations[knee] = Quat::from_rotation_x(0.7);
            p.rotations[ankle] = Quat::from_rotation_x(-0.3);
        }
        p
    }

    #[test]
    fn shifted_foot_lands_exactly_and_keeps_its_orientation() {
        let s = Skeleton::default();
        let mut pose = bent_pose(&s);
        let before = s.forward(&pose);
        let mut g = before;
        let shift = Vec3::new(0.03, 0.0, -0.04);
        let toe = shift_foot(&s, &mut pose, &mut g, Leg::Left, shift);
        let after = s.forward(&pose);
        for j in [Joint::LeftFoot, Joint::LeftToeBase] {
            let want = before.position(j) + shift;
            assert!(after.position(j).distance(want) < 1e-4, "{j:?}");
            // The returned and updated global pose agree with forward kinematics.
            assert!(g.position(j).distance(after.position(j)) < 1e-5, "{j:?}");
        }
        assert!(toe.distance(after.position(Joint::LeftToeBase)) < 1e-5);
        let (fa, fb) = (before.frame(Joint::LeftFoot), after.frame(Joint::LeftFoot));
        assert!(fa.forward.dot(fb.forward) > 0.999);
        // Only the left leg moved.
        for j in Joint::ALL {
            if !Leg::Left.chain().contains(&j) {
                assert_eq!(after.position(j), before.position(j), "{j:?}");
            }
        }
    }

    #[test]
    fn unreachable_foot_stops_on_the_straight_leg() {
        let s = Skeleton::default();
        let mut pose = bent_pose(&s);
        let mut g = s.forward(&pose);
        let hip = g.position(Joint::RightUpLeg);
        shift_foot(&s, &mut pose, &mut g, Leg::Right, Vec3::new(0.0, -1.0, 0.0));
        let after = s.forward(&pose);
        let reach = s.offsets[Joint::RightLeg.index()].length()
            + s.offsets[Joint::RightFoot.index()].length();
        let d = after.position(Joint::RightFoot).distance(hip);
        assert!((d - reach).abs() < 1e-3, "{d} vs {reach}");
        assert!(after.positions.iter().all(|p| p.is_finite()));
    }
}
