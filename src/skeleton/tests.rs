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

/// Names and parents from (name, parent name) rows, parents listed first.
fn tree(rows: &[(&str, &str)]) -> (Vec<String>, Vec<Option<usize>>) {
    let names: Vec<String> = rows.iter().map(|r| r.0.to_string()).collect();
    let parents = rows
        .iter()
        .map(|r| names.iter().position(|n| n == r.1))
        .collect();
    (names, parents)
}

/// The canonical skeleton itself under other names: `rename` maps each canonical name.
fn canonical_tree(rename: impl Fn(&str) -> String) -> (Vec<String>, Vec<Option<usize>>) {
    let names = Joint::NAMES.iter().map(|n| rename(n)).collect();
    let parents = Joint::ALL
        .iter()
        .map(|j| j.parent().map(Joint::index))
        .collect();
    (names, parents)
}

fn resolve(
    names: &[String],
    parents: &[Option<usize>],
    overrides: &JointOverrides,
) -> Result<JointMap, UnmappedJoints> {
    let rig = mapping::RigShape {
        names,
        parents,
        positions: &[],
    };
    JointMap::resolve(&rig, overrides)
}

#[test]
fn maps_the_canonical_rig_onto_itself() {
    for prefix in ["", "mixamorig:", "mixamorig1:", "Character1_"] {
        let (n, p) = canonical_tree(|s| format!("{prefix}{s}"));
        let m = resolve(&n, &p, &JointOverrides::default()).unwrap();
        for j in Joint::ALL {
            assert_eq!(
                m.sources[j.index()],
                JointSource::Mapped(j.index()),
                "{prefix}{j:?}"
            );
        }
    }
}

#[test]
fn overrides_read_source_equals_canonical() {
    let (n, _) = tree(&[
        ("root", ""),
        ("pelvis", "root"),
        ("torso", "pelvis"),
        ("Head", "torso"),
    ]);
    // The canonical name in any case; the source name exactly or ignoring case.
    let o = JointOverrides::parse(&n, [("PELVIS", "hips"), ("torso", "Spine")]).unwrap();
    assert_eq!(o.pairs(), [(1, Hips), (2, Spine)]);
    let e = JointOverrides::parse(&n, [("pelvis", "Waist")]).unwrap_err();
    assert!(matches!(e, OverrideError::UnknownCanonical { .. }));
    assert!(
        e.to_string().contains("`Waist` is not a canonical joint"),
        "{e}"
    );
    // The old (canonical = source) order names a source joint the rig lacks.
    let e = JointOverrides::parse(&n, [("Hips", "pelvis")]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "joint override `Hips=pelvis`: `pelvis` is not a canonical joint (one of Hips, \
         Spine, Spine1, Spine2, Neck, Head, HeadEnd, LeftShoulder, LeftArm, LeftForeArm, \
         LeftHand, LeftHandEnd, RightShoulder, RightArm, RightForeArm, RightHand, \
         RightHandEnd, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, RightUpLeg, RightLeg, \
         RightFoot, RightToeBase)"
    );
    let e = JointOverrides::parse(&n, [("chest", "Spine2")]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "joint override `chest=Spine2`: the skeleton has no joint `chest`"
    );
    let e = JointOverrides::parse(&n, [("root", "Hips"), ("pelvis", "hips")]).unwrap_err();
    assert!(matches!(
        e,
        OverrideError::Duplicate {
            canonical: "Hips",
            ..
        }
    ));
}

#[test]
fn an_override_wins_and_moves_its_joint() {
    let (mut n, p) = canonical_tree(str::to_string);
    // The automatic choice for the left upper arm is LeftArm; say it is the forearm's parent
    // under another name and the override must win.
    n[Neck.index()] = "Collar".into();
    let e = resolve(&n, &p, &JointOverrides::default()).unwrap();
    // An unnamed joint between the arm branch and the head is taken as the neck.
    assert_eq!(e.sources[Neck.index()], JointSource::Mapped(Neck.index()));
    let o = JointOverrides::parse(&n, [("Spine1", "Spine2"), ("Spine2", "Spine1")]).unwrap();
    let m = resolve(&n, &p, &o).unwrap();
    assert_eq!(
        m.sources[Spine2.index()],
        JointSource::Mapped(Spine1.index())
    );
    assert_eq!(
        m.sources[Spine1.index()],
        JointSource::Mapped(Spine2.index())
    );
    // Overriding a joint away from its automatic slot leaves that slot missing.
    let o = JointOverrides::parse(&n, [("LeftArm", "LeftShoulder")]).unwrap();
    let e = resolve(&n, &p, &o).unwrap_err();
    assert_eq!(e.missing, ["LeftArm"]);
}

#[test]
fn unmappable_lists_missing_joints() {
    let (n, p) = tree(&[("Hips", ""), ("Spine", "Hips"), ("Head", "Spine")]);
    let e = resolve(&n, &p, &JointOverrides::default()).unwrap_err();
    assert!(e.missing.contains(&"LeftArm") && e.missing.contains(&"LeftFoot"));
    // Derivable joints are never missing; the one spine joint serves Spine and Spine2.
    assert!(!e.missing.contains(&"HeadEnd") && !e.missing.contains(&"Neck"));
    assert!(!e.missing.contains(&"Spine2"));
    assert!(e.to_string().contains("LeftForeArm"), "{e}");
    assert!(e.to_string().contains("pelvis=Hips"), "{e}");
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

#[test]
fn sides_come_from_positions_when_names_have_none() {
    // The canonical rig with its side words replaced by `_a` / `_b` suffixes (no side).
    let (n, p) = canonical_tree(|s| {
        s.replace("Left", "").replace("Right", "")
            + if s.starts_with("Right") { "_a" } else { "_b" }
    });
    let s = Skeleton::default();
    let rest = s.forward(&s.rest_pose()).positions;
    let rig = mapping::RigShape {
        names: &n,
        parents: &p,
        positions: &rest,
    };
    let m = JointMap::resolve(&rig, &JointOverrides::default()).unwrap();
    for j in Joint::ALL {
        assert_eq!(
            m.sources[j.index()],
            JointSource::Mapped(j.index()),
            "{j:?}"
        );
    }
}
