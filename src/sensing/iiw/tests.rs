use super::*;
use crate::scene::{Mesh, Scene, SceneLimits};
use crate::sensing::rays::{InterFaceRays, horizontal_index, vertical_index};
use crate::skeleton::{Joint, Skeleton};
use glam::{Vec3, vec3};

#[test]
fn eq3_by_hand() {
    let ub = 1.8 / 4.0; // 0.45
    assert_eq!(weight(0.05, ub), 1.0);
    // (0.1 + 0.45) / (0.3 + 0.45) = 0.7333…
    assert!((weight(0.3, ub) - 0.55 / 0.75).abs() < 1e-6);
    // 0.6 > l_b + u_b = 0.55: zero.
    assert_eq!(weight(0.6, ub), 0.0);
    // Just inside the upper bound: (0.55) / (0.54 + 0.45).
    assert!((weight(0.54, ub) - 0.55 / 0.99).abs() < 1e-6);
}

/// A pose whose hands and feet sit at chosen points, via a hand-built GlobalPose.
fn pose_with(points: &[(Joint, Vec3)]) -> GlobalPose {
    // Park every joint far away, then place the ones the test needs.
    let mut g = GlobalPose {
        positions: [vec3(50.0, 50.0, 50.0); crate::skeleton::JOINT_COUNT],
        ..Default::default()
    };
    for &(j, p) in points {
        g.positions[j.index()] = p;
    }
    g
}

#[test]
fn weights_are_means_over_indicator_joints() {
    let s = Skeleton::default();
    let scene = Scene::empty();
    let root = Root::default();
    let rays = InterFaceRays::sense(&scene, &root);
    // Ground point of vertical ray (dir 0, r = 1 m) is at (0, 0, 1).
    let a = vertical_index(0, 6);
    assert!((rays.points[a] - vec3(0.0, 0.0, 1.0)).length() < 1e-5);
    // Right foot 0.05 m above it, right toe 0.3 m away: mean(1, 0.7333).
    let g = pose_with(&[
        (Joint::RightFoot, vec3(0.0, 0.05, 1.0)),
        (Joint::RightToeBase, vec3(0.0, 0.3, 1.0)),
        (Joint::Hips, vec3(0.0, 0.3, 1.0)),
        (Joint::LeftUpLeg, vec3(0.0, 0.6, 1.0)),
        (Joint::RightUpLeg, vec3(0.0, 0.05, 1.0)),
    ]);
    let mut contacts = ContactLabels::default();
    contacts.body[Effector::RightFoot.index()] = true;
    contacts.furniture[Effector::RightFoot.index()] = Label::Ground;
    let iiw = Iiw::sense(&rays, &g, &root, &contacts, s.height);
    let rf = iiw.w[a][Effector::RightFoot.index()];
    assert!((rf - (1.0 + 0.55 / 0.75) / 2.0).abs() < 1e-5, "{rf}");
    // Base: mean over hips (0.3 → 0.7333), left hip (0.6 → 0) and right hip (0.05 → 1).
    let base = iiw.w[a][Effector::Base.index()];
    assert!(
        (base - (0.55 / 0.75 + 0.0 + 1.0) / 3.0).abs() < 1e-5,
        "{base}"
    );
    // The left foot is not in contact: masked to zero everywhere.
    assert!(
        iiw.w
            .iter()
            .all(|row| row[Effector::LeftFoot.index()] == 0.0)
    );
    // Misses carry no weight.
    assert!(iiw.w[horizontal_index(0, 0)].iter().all(|&w| w == 0.0));
}

#[test]
fn masking_follows_the_touched_label() {
    // A desk top at 0.75 m in front (z in 0.3..1.1) over the ground.
    let desk = Mesh::cuboid(
        "desk",
        Label::Desk,
        vec3(-0.6, 0.0, 0.3),
        vec3(0.6, 0.75, 1.1),
    );
    let scene = Scene::build("t", vec![desk], &SceneLimits::default()).unwrap();
    let root = Root::default();
    let rays = InterFaceRays::sense(&scene, &root);
    let hand = vec3(0.0, 0.78, 0.6);
    let g = pose_with(&[
        (Joint::RightHand, hand),
        (Joint::RightForeArm, vec3(-0.1, 0.8, 0.35)),
        (Joint::LeftHand, hand),
    ]);
    let mut c = ContactLabels::default();
    c.body[Effector::RightHand.index()] = true;
    c.furniture[Effector::RightHand.index()] = Label::Desk;
    // Left hand claims to touch the board: no board rays here, so its column is all zero.
    c.body[Effector::LeftHand.index()] = true;
    c.furniture[Effector::LeftHand.index()] = Label::Board;
    let iiw = Iiw::sense(&rays, &g, &root, &c, 1.8);
    let rh = Effector::RightHand.index();
    let mut desk_weight = 0.0;
    for a in 0..crate::sensing::rays::RAY_COUNT {
        match rays.labels[a] {
            Label::Desk => desk_weight += iiw.w[a][rh],
            _ => assert_eq!(iiw.w[a][rh], 0.0, "ray {a} label {:?}", rays.labels[a]),
        }
        assert_eq!(iiw.w[a][Effector::LeftHand.index()], 0.0);
        assert!(iiw.w[a].iter().all(|w| (0.0..=1.0).contains(w)));
    }
    assert!(
        desk_weight > 1.0,
        "desk rays near the hand should carry weight: {desk_weight}"
    );
}
