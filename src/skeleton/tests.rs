use super::*;
use std::f32::consts::FRAC_PI_2;

#[test]
fn hierarchy_is_topological() {
    for j in Joint::ALL {
        if let Some(p) = j.parent() {
            assert!(p.index() < j.index(), "{j:?}");
        }
        assert_eq!(Joint::from_name(j.name()), Some(j));
    }
}

#[test]
fn rest_pose_has_the_height() {
    for h in [1.55, 1.8, 1.95] {
        let s = Skeleton::new(h);
        let g = s.forward(&s.rest_pose());
        assert!((g.position(HeadEnd).y - h).abs() < 1e-5);
        // Left is +X, toes point +Z, feet near the ground.
        assert!(g.position(LeftHand).x > 0.5 * h / 1.8);
        assert!(g.position(LeftToeBase).z > 0.0);
        assert!(g.position(LeftToeBase).y.abs() < 0.03);
    }
}

#[test]
fn fk_applies_parent_rotation() {
    let s = Skeleton::default();
    let mut pose = s.rest_pose();
    // Bend the left elbow 90° about +Y: the hand swings from +X to -Z (forward is +Z).
    pose.rotations[LeftForeArm.index()] = Quat::from_rotation_y(FRAC_PI_2);
    let g = s.forward(&pose);
    let d = g.position(LeftHand) - g.position(LeftForeArm);
    assert!((d - Vec3::new(0.0, 0.0, -0.26)).length() < 1e-5, "{d}");
    // Turning the hips turns everything.
    let mut pose = s.rest_pose();
    pose.rotations[0] = Quat::from_rotation_y(FRAC_PI_2);
    let g = s.forward(&pose);
    let f = g.frame(Head);
    assert!((f.forward - Vec3::X).length() < 1e-5);
    assert!((f.up - Vec3::Y).length() < 1e-5);
    assert_eq!(JointFrame::from_array(f.to_array()), f);
}

#[test]
fn sensors_cover_effectors() {
    for e in Effector::ALL {
        let sensor_joints: Vec<Joint> = CONTACT_SENSORS
            .iter()
            .filter(|s| s.effector == e)
            .map(|s| s.joint)
            .collect();
        assert_eq!(sensor_joints.len(), e.joints().len());
        for j in e.joints() {
            assert!(sensor_joints.contains(j));
        }
    }
    assert_eq!(KEY_JOINTS.len(), 15);
}

#[test]
fn contact_radii_scale_with_height() {
    let pelvis = CONTACT_SENSORS[0];
    assert_eq!(pelvis.joint, Hips);
    assert!((pelvis.radius(1.83) - 0.15).abs() < 1e-6);
    assert!((pelvis.radius(0.915) - 0.075).abs() < 1e-6);
    let hand = CONTACT_SENSORS
        .iter()
        .find(|s| s.joint == LeftHand)
        .unwrap();
    assert!((hand.radius(1.83 * 1.1) - 0.077).abs() < 1e-6);
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

#[test]
fn maps_mixamo() {
    let n: Vec<String> = [
        "Hips",
        "Spine",
        "Spine1",
        "Spine2",
        "Neck",
        "Head",
        "HeadTop_End",
        "LeftShoulder",
        "LeftArm",
        "LeftForeArm",
        "LeftHand",
        "RightShoulder",
        "RightArm",
        "RightForeArm",
        "RightHand",
        "LeftUpLeg",
        "LeftLeg",
        "LeftFoot",
        "LeftToeBase",
        "RightUpLeg",
        "RightLeg",
        "RightFoot",
        "RightToeBase",
    ]
    .iter()
    .map(|s| format!("mixamorig:{s}"))
    .collect();
    let m = JointMap::resolve(&n, &HashMap::new()).unwrap();
    assert_eq!(m.convention, RigConvention::Mixamo);
    assert_eq!(m.sources[HeadEnd.index()], JointSource::Mapped(6));
    assert_eq!(m.sources[LeftHandEnd.index()], JointSource::Derived);
}

#[test]
fn maps_cmu() {
    let n = names(&[
        "Hips",
        "LHipJoint",
        "LeftUpLeg",
        "LeftLeg",
        "LeftFoot",
        "LeftToeBase",
        "RHipJoint",
        "RightUpLeg",
        "RightLeg",
        "RightFoot",
        "RightToeBase",
        "LowerBack",
        "Spine",
        "Spine1",
        "Neck",
        "Neck1",
        "Head",
        "LeftShoulder",
        "LeftArm",
        "LeftForeArm",
        "LeftHand",
        "LeftFingerBase",
        "RightShoulder",
        "RightArm",
        "RightForeArm",
        "RightHand",
        "RightFingerBase",
    ]);
    let m = JointMap::resolve(&n, &HashMap::new()).unwrap();
    assert_eq!(m.convention, RigConvention::Cmu);
    assert_eq!(m.sources[Spine.index()], JointSource::Mapped(11));
    assert_eq!(m.sources[Spine2.index()], JointSource::Mapped(13));
    assert_eq!(m.sources[LeftHandEnd.index()], JointSource::Mapped(21));
}

#[test]
fn maps_unreal_and_unity() {
    let ue = names(&[
        "root",
        "pelvis",
        "spine_01",
        "spine_02",
        "spine_03",
        "neck_01",
        "head",
        "clavicle_l",
        "upperarm_l",
        "lowerarm_l",
        "hand_l",
        "clavicle_r",
        "upperarm_r",
        "lowerarm_r",
        "hand_r",
        "thigh_l",
        "calf_l",
        "foot_l",
        "ball_l",
        "thigh_r",
        "calf_r",
        "foot_r",
        "ball_r",
    ]);
    let m = JointMap::resolve(&ue, &HashMap::new()).unwrap();
    assert_eq!(m.convention, RigConvention::UnrealMannequin);
    assert_eq!(m.sources[Hips.index()], JointSource::Mapped(1));
    assert_eq!(m.sources[Spine2.index()], JointSource::Mapped(4));

    let unity = names(&[
        "Hips",
        "Spine",
        "Chest",
        "Neck",
        "Head",
        "LeftShoulder",
        "LeftUpperArm",
        "LeftLowerArm",
        "LeftHand",
        "RightShoulder",
        "RightUpperArm",
        "RightLowerArm",
        "RightHand",
        "LeftUpperLeg",
        "LeftLowerLeg",
        "LeftFoot",
        "RightUpperLeg",
        "RightLowerLeg",
        "RightFoot",
    ]);
    let m = JointMap::resolve(&unity, &HashMap::new()).unwrap();
    assert_eq!(m.convention, RigConvention::UnityHumanoid);
    assert_eq!(m.sources[Spine2.index()], JointSource::Mapped(2));
    assert_eq!(m.sources[Spine1.index()], JointSource::Derived);
    assert_eq!(m.sources[LeftToeBase.index()], JointSource::Derived);
}

#[test]
fn unmappable_lists_missing_joints() {
    let n = names(&["Hips", "Spine", "Head"]);
    let e = JointMap::resolve(&n, &HashMap::new()).unwrap_err();
    assert!(e.missing.contains(&"Spine2") && e.missing.contains(&"LeftFoot"));
    assert!(!e.missing.contains(&"HeadEnd"));
    assert!(e.to_string().contains("LeftForeArm"));
    // An override fixes a missing name.
    let mut all: Vec<String> = Joint::NAMES.iter().map(|s| s.to_string()).collect();
    all[Neck.index()] = "Collar".into();
    assert!(JointMap::resolve(&all, &HashMap::new()).is_err());
    let ov = HashMap::from([("Neck".to_string(), "Collar".to_string())]);
    assert!(JointMap::resolve(&all, &ov).is_ok());
}

#[test]
fn derived_end_joints_match_rest_pose() {
    let s = Skeleton::new(1.7);
    let truth = s.forward(&s.rest_pose());
    let mut g = truth;
    for j in [
        HeadEnd,
        LeftHandEnd,
        RightHandEnd,
        LeftToeBase,
        RightToeBase,
        Spine1,
    ] {
        g.positions[j.index()] = Vec3::splat(99.0);
    }
    let map = JointMap {
        convention: RigConvention::Canonical,
        sources: Joint::ALL.map(|j| {
            if j.is_end() || j == Spine1 {
                JointSource::Derived
            } else {
                JointSource::Mapped(j.index())
            }
        }),
    };
    map.derive_missing(&mut g);
    for j in Joint::ALL {
        assert!((g.position(j) - truth.position(j)).length() < 1e-4, "{j:?}");
    }
}
