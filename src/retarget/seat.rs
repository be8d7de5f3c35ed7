//! Seat contact, while the source sits (base effector on furniture): a solved pelvis hovering
//! above the target's seat is lowered straight onto it, keeping the feet
//! ([`settle_on_seat`]); seated feet the solve lifted off the floor are put back on it
//! ([`plant_seated_feet`]).
//!
//! Why: the solved pelvis stays 2.8 cm (median) / 5.5 cm (p90) off the Eq. 12 base target, and a
//! seated thigh joint sits only a centimetre or two inside its 10 cm sphere, so that error alone
//! broke the seat contact (BI) in most broken frames. Users judge "seat reached" first.

use super::Tuning;
use crate::scene::{Label, Scene};
use crate::sensing::contact::{COLLIDER_RADIUS, ContactLabels};
use crate::skeleton::{CONTACT_SENSORS, Effector, GlobalPose, Joint, Pose, Skeleton};
use crate::solve::feet::{Leg, shift_foot};
use glam::Vec3;

/// The base joints whose spheres make the seat contact.
const BASE: [Joint; 3] = [Joint::Hips, Joint::LeftUpLeg, Joint::RightUpLeg];
/// How deep into its sphere the nearest seat surface ends up (metres): inside, not at the rim.
pub const SEAT_DEPTH: f32 = 0.02;
/// The most the trunk is lowered in one frame (metres): a larger gap means the pelvis is not
/// over this seat (standing in front of it), which is the key pose's business.
pub const MAX_SETTLE: f32 = 0.12;

/// Lower `pose` so a base sphere rests on the furniture below it with `label`; the feet keep
/// their place. Returns how far the trunk went down (0 when it already touches or no seat of
/// that label is below within [`MAX_SETTLE`]).
pub fn settle_on_seat(
    scene: &Scene,
    skeleton: &Skeleton,
    label: Label,
    pose: &mut Pose,
    global: &mut GlobalPose,
    t: &Tuning,
) -> f32 {
    // The paper's fixed 10 cm colliders, as BI measures.
    let radius = COLLIDER_RADIUS;
    let mut gap = f32::INFINITY;
    for j in BASE {
        let c = global.position(j);
        if scene.sphere_contact(c, radius).is_some() {
            return 0.0;
        }
        if let Some(hit) = scene.cast_ray(c, Vec3::NEG_Y)
            && hit.label == label
        {
            gap = gap.min(hit.t - (radius - t.seat_depth));
        }
    }
    if !(gap > 0.0 && gap <= t.max_settle) {
        return 0.0;
    }
    raise_trunk(skeleton, pose, global, -gap);
    gap
}

/// Move the whole body but the feet up by `dy` (down when negative): the feet keep their place
/// through the leg IK.
pub fn raise_trunk(skeleton: &Skeleton, pose: &mut Pose, global: &mut GlobalPose, dy: f32) {
    let up = Vec3::new(0.0, dy, 0.0);
    pose.hips += up;
    for p in global.positions.iter_mut() {
        *p += up;
    }
    for leg in Leg::BOTH {
        shift_foot(skeleton, pose, global, leg, -up);
    }
}

/// The most a seated foot is lowered onto the floor (metres, for a 1.8 m body): a foot higher
/// than this is lifted on purpose (crossed legs, feet on a rail), which is the key pose's business.
pub const MAX_PLANT: f32 = 0.30;
/// How far every contact sphere of a foot must clear the ground before the foot counts as lifted
/// off it (metres, for a 1.8 m body): a foot at the edge of contact is left as solved, since
/// sensing flickers there (fed the true key poses, a 0 margin moved a lifting foot 4 cm).
pub const PLANT_CLEARANCE: f32 = 0.03;

/// Seated feet the source keeps on the floor but the solve lifted off it (the generated key pose
/// of a sitter often stretches its legs forward, toes 10–20 cm up). For a seated character (the
/// caller's test, as for [`settle_on_seat`]): a foot that `remapped` has on the ground and whose
/// contact spheres all clear it by [`PLANT_CLEARANCE`] is lowered straight down until its toe or
/// ankle, whichever comes first, is at its height in `rest` (the skeleton's rest pose, forward),
/// by the same leg IK; the pelvis stays. Returns how many feet were lowered.
pub fn plant_seated_feet(
    skeleton: &Skeleton,
    rest: &GlobalPose,
    remapped: &ContactLabels,
    pose: &mut Pose,
    global: &mut GlobalPose,
    t: &Tuning,
) -> usize {
    let s = skeleton.scale();
    let mut planted = 0;
    for (leg, eff) in [
        (Leg::Left, Effector::LeftFoot),
        (Leg::Right, Effector::RightFoot),
    ] {
        let [_, _, ankle, toe] = leg.chain();
        let grounded = CONTACT_SENSORS
            .iter()
            .filter(|c| c.effector == eff)
            .any(|c| {
                global.position(c.joint).y < c.radius(skeleton.height) + t.plant_clearance * s
            });
        if remapped.touches(eff) != Some(Label::Ground) || grounded {
            continue;
        }
        let drop = (global.position(toe).y - rest.position(toe).y)
            .min(global.position(ankle).y - rest.position(ankle).y);
        if drop > 0.0 && drop <= t.max_plant * s {
            shift_foot(skeleton, pose, global, leg, Vec3::new(0.0, -drop, 0.0));
            planted += 1;
        }
    }
    planted
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Mesh, SceneLimits};
    use glam::{Quat, vec3};

    /// A 45 cm seat block and a pose sitting `above` metres over it: hips, thighs forward.
    fn seated(above: f32) -> (Scene, Skeleton, Pose) {
        let seat = Mesh::cuboid(
            "seat",
            Label::Chair,
            vec3(-0.3, 0.0, -0.3),
            vec3(0.3, 0.45, 0.3),
        );
        let scene = Scene::build("t", vec![seat], &SceneLimits::default()).unwrap();
        let s = Skeleton::default();
        let mut p = s.rest_pose();
        for leg in Leg::BOTH {
            let [hip, knee, _, _] = leg.chain().map(Joint::index);
            p.rotations[hip] = Quat::from_rotation_x(-1.45);
            p.rotations[knee] = Quat::from_rotation_x(1.45);
        }
        // Thigh joints (the lowest base joints) `above` + sphere radius over the seat top.
        let g = s.forward(&p);
        let lowest = BASE
            .iter()
            .map(|&j| g.position(j).y)
            .fold(f32::INFINITY, f32::min);
        p.hips.y += 0.45 + COLLIDER_RADIUS + above - lowest;
        p.hips.z -= 0.1;
        (scene, s, p)
    }

    #[test]
    fn hovering_pelvis_settles_into_contact_and_feet_stay() {
        let (scene, s, mut pose) = seated(0.05);
        let mut g = s.forward(&pose);
        let feet = [Joint::LeftToeBase, Joint::RightFoot].map(|j| g.position(j));
        assert!(BASE.iter().all(|&j| {
            scene
                .sphere_contact(g.position(j), COLLIDER_RADIUS)
                .is_none()
        }));
        let down = settle_on_seat(
            &scene,
            &s,
            Label::Chair,
            &mut pose,
            &mut g,
            &Tuning::default(),
        );
        assert!((down - (0.05 + SEAT_DEPTH)).abs() < 2e-3, "lowered {down}");
        let after = s.forward(&pose);
        assert!(BASE.iter().any(|&j| {
            scene
                .sphere_contact(after.position(j), COLLIDER_RADIUS)
                .is_some()
        }));
        for (j, want) in [Joint::LeftToeBase, Joint::RightFoot].iter().zip(feet) {
            assert!(after.position(*j).distance(want) < 2e-3, "{j:?} moved");
            assert!(
                g.position(*j).distance(after.position(*j)) < 1e-4,
                "{j:?} global stale"
            );
        }
    }

    #[test]
    fn hovering_seated_feet_are_planted_and_the_pelvis_stays() {
        let (_, s, mut pose) = seated(0.0);
        // Knees straightened forward: the toes end well off the floor.
        for leg in Leg::BOTH {
            pose.rotations[leg.chain()[1].index()] = Quat::from_rotation_x(1.0);
        }
        let mut g = s.forward(&pose);
        let rest = s.forward(&s.rest_pose());
        let toe = Joint::LeftToeBase;
        assert!(g.position(toe).y > 0.1, "lifted: {}", g.position(toe).y);
        let hips = g.position(Joint::Hips);
        let mut contacts = ContactLabels::default();
        let mut touch = |e: Effector, l: Label| {
            contacts.body[e.index()] = true;
            contacts.furniture[e.index()] = l;
        };
        touch(Effector::LeftFoot, Label::Ground);
        // Only the foot the source has on the floor comes down.
        let right_before = g.position(Joint::RightToeBase);
        assert_eq!(
            plant_seated_feet(&s, &rest, &contacts, &mut pose, &mut g, &Tuning::default()),
            1
        );
        let after = s.forward(&pose);
        let low = (after.position(toe).y - rest.position(toe).y)
            .min(after.position(Joint::LeftFoot).y - rest.position(Joint::LeftFoot).y);
        assert!(low.abs() < 2e-3, "toe/ankle {low} m off their rest height");
        assert!(after.position(Joint::Hips).distance(hips) < 1e-5);
        assert!(after.position(Joint::RightToeBase).distance(right_before) < 1e-5);
        assert!(
            g.position(toe).distance(after.position(toe)) < 1e-4,
            "global stale"
        );
        // A foot still touching (the one just planted) is left as solved.
        let planted = pose;
        assert_eq!(
            plant_seated_feet(&s, &rest, &contacts, &mut pose, &mut g, &Tuning::default()),
            0
        );
        assert_eq!(pose, planted);
    }

    #[test]
    fn touching_far_or_other_label_is_left_alone() {
        let (scene, s, pose) = seated(-0.01);
        for (label, p) in [
            (Label::Chair, pose),
            (Label::Desk, seated(0.05).2),
            (Label::Chair, seated(0.3).2),
        ] {
            let mut q = p;
            let mut g = s.forward(&q);
            assert_eq!(
                settle_on_seat(&scene, &s, label, &mut q, &mut g, &Tuning::default()),
                0.0
            );
            assert_eq!(q, p);
        }
    }
}
