//! Foreign rigs end to end: BVH text → `BvhFile` → `MotionClip` → canonical poses.

use super::bvh::{self, BvhFile, BvhImport, Channel, canonical_file, parse};
use super::clip::MotionClip;
use crate::skeleton::{GlobalPose, JOINT_COUNT, Joint, JointSource, Pose, RigConvention, Skeleton};
use glam::{Quat, Vec3};

/// Angle between two rotations, accurate for small angles.
fn rotation_error(a: Quat, b: Quat) -> f32 {
    let d = a * b.conjugate();
    2.0 * d.xyz().length().atan2(d.w.abs())
}

/// A Mixamo-named rig (as Blender exports it), T-pose facing +Z, centimetres, the canonical
/// proportions at 95 % (a 1.71 m character). LeftShoulder has position channels, which
/// replace its OFFSET; the hands have no end joints (derived), the head has HeadTop_End.
const MIXAMO: &str = "HIERARCHY
ROOT mixamorig:Hips
{
  OFFSET 0 90.25 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT mixamorig:Spine { OFFSET 0 9.5 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:Spine1 { OFFSET 0 11.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT mixamorig:Spine2 { OFFSET 0 11.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT mixamorig:Neck { OFFSET 0 15.2 0 CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT mixamorig:Head { OFFSET 0 10.45 0 CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT mixamorig:HeadTop_End { OFFSET 0 22.8 0 CHANNELS 3 Zrotation Xrotation Yrotation
              End Site { OFFSET 0 5 0 }
            }
          }
        }
        JOINT mixamorig:LeftShoulder
        {
          OFFSET 3.8 11.4 0
          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
          JOINT mixamorig:LeftArm { OFFSET 13.3 1.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT mixamorig:LeftForeArm { OFFSET 26.6 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
              JOINT mixamorig:LeftHand { OFFSET 24.7 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
                End Site { OFFSET 9.5 0 0 }
              }
            }
          }
        }
        JOINT mixamorig:RightShoulder { OFFSET -3.8 11.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT mixamorig:RightArm { OFFSET -13.3 1.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT mixamorig:RightForeArm { OFFSET -26.6 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
              JOINT mixamorig:RightHand { OFFSET -24.7 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
                End Site { OFFSET -9.5 0 0 }
              }
            }
          }
        }
      }
    }
  }
  JOINT mixamorig:LeftUpLeg { OFFSET 8.55 -4.75 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:LeftLeg { OFFSET 0 -39.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT mixamorig:LeftFoot { OFFSET 0 -38 0 CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT mixamorig:LeftToeBase { OFFSET 0 -5.7 12.35 CHANNELS 3 Zrotation Xrotation Yrotation
          End Site { OFFSET 0 0 5 }
        }
      }
    }
  }
  JOINT mixamorig:RightUpLeg { OFFSET -8.55 -4.75 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:RightLeg { OFFSET 0 -39.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT mixamorig:RightFoot { OFFSET 0 -38 0 CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT mixamorig:RightToeBase { OFFSET 0 -5.7 12.35 CHANNELS 3 Zrotation Xrotation Yrotation
          End Site { OFFSET 0 0 5 }
        }
      }
    }
  }
}
";

/// A CMU-named rig (as in the cgspeed BVH conversions): ZYX channels, hip joints without
/// channels, LowerBack/Spine/Spine1, Neck/Neck1, finger bases and thumbs; no head end joint.
const CMU: &str = "HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT LHipJoint { OFFSET 0 0 0 CHANNELS 0
    JOINT LeftUpLeg { OFFSET 1.6 -1.5 0.0 CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT LeftLeg { OFFSET 0 -7.5 0 CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT LeftFoot { OFFSET 0 -7.1 0 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT LeftToeBase { OFFSET 0 -0.8 2.2 CHANNELS 3 Zrotation Yrotation Xrotation
            End Site { OFFSET 0 0 1 }
          }
        }
      }
    }
  }
  JOINT RHipJoint { OFFSET 0 0 0 CHANNELS 0
    JOINT RightUpLeg { OFFSET -1.6 -1.5 0.0 CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT RightLeg { OFFSET 0 -7.5 0 CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT RightFoot { OFFSET 0 -7.1 0 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT RightToeBase { OFFSET 0 -0.8 2.2 CHANNELS 3 Zrotation Yrotation Xrotation
            End Site { OFFSET 0 0 1 }
          }
        }
      }
    }
  }
  JOINT LowerBack { OFFSET 0 0.4 0 CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT Spine { OFFSET 0 2.1 0 CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT Spine1 { OFFSET 0 2.1 0 CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT Neck { OFFSET 0 1.5 0 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT Neck1 { OFFSET 0 1.0 0.3 CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT Head { OFFSET 0 1.2 0 CHANNELS 3 Zrotation Yrotation Xrotation
              End Site { OFFSET 0 2 0 }
            }
          }
        }
        JOINT LeftShoulder { OFFSET 0.7 1.5 0 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT LeftArm { OFFSET 2.5 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT LeftForeArm { OFFSET 4.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
              JOINT LeftHand { OFFSET 3.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
                JOINT LeftFingerBase { OFFSET 0.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
                  End Site { OFFSET 0.6 0 0 }
                }
                JOINT LThumb { OFFSET 0.4 0 0.4 CHANNELS 3 Zrotation Yrotation Xrotation
                  End Site { OFFSET 0.3 0 0.3 }
                }
              }
            }
          }
        }
        JOINT RightShoulder { OFFSET -0.7 1.5 0 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT RightArm { OFFSET -2.5 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
            JOINT RightForeArm { OFFSET -4.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
              JOINT RightHand { OFFSET -3.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
                JOINT RightFingerBase { OFFSET -0.8 0 0 CHANNELS 3 Zrotation Yrotation Xrotation
                  End Site { OFFSET -0.6 0 0 }
                }
                JOINT RThumb { OFFSET -0.4 0 0.4 CHANNELS 3 Zrotation Yrotation Xrotation
                  End Site { OFFSET -0.3 0 0.3 }
                }
              }
            }
          }
        }
      }
    }
  }
}
";

/// A rig no name map knows.
const ODD: &str = "HIERARCHY
ROOT root { OFFSET 0 0 0 CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT torso { OFFSET 0 30 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT Head { OFFSET 0 30 0 CHANNELS 3 Zrotation Xrotation Yrotation }
    JOINT arm_L { OFFSET 20 20 0 CHANNELS 3 Zrotation Xrotation Yrotation }
    JOINT arm_R { OFFSET -20 20 0 CHANNELS 3 Zrotation Xrotation Yrotation }
  }
  JOINT leg_L { OFFSET 10 -10 0 CHANNELS 3 Zrotation Xrotation Yrotation }
  JOINT leg_R { OFFSET -10 -10 0 CHANNELS 3 Zrotation Xrotation Yrotation }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 90 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
0 91 1 0 5 0 0 0 0 10 0 0 0 0 0 0 0 0 0 0 0 0 0 0
";

/// Index of a joint's channel in a frame row.
fn channel_index(f: &BvhFile, joint: &str, c: Channel) -> usize {
    let mut k = 0;
    for j in &f.joints {
        if let Some(i) = j.channels.iter().position(|&x| x == c)
            && j.name == joint
        {
            return k + i;
        }
        k += j.channels.len();
    }
    panic!("no {c} on {joint}");
}

/// A hierarchy plus hand-set frames: rows start from `base` and each frame sets
/// (joint, channel, value) entries.
fn with_frames(hierarchy: &str, frames: &[&[(&str, Channel, f32)]]) -> String {
    let empty = parse(
        "hierarchy.bvh",
        &format!("{hierarchy}MOTION\nFrames: 0\nFrame Time: 0.0333333\n"),
    )
    .unwrap();
    let mut text = format!(
        "{hierarchy}MOTION\nFrames: {}\nFrame Time: 0.0333333\n",
        frames.len()
    );
    for sets in frames {
        let mut row = vec![0.0f32; empty.channel_count()];
        // Position channels replace the OFFSET: start them at the rest value.
        for (k, j) in empty.joints.iter().enumerate() {
            for (axis, c) in [Channel::Xposition, Channel::Yposition, Channel::Zposition]
                .into_iter()
                .enumerate()
            {
                if j.channels.contains(&c) {
                    row[channel_index(&empty, &j.name, c)] = empty.joints[k].offset[axis];
                }
            }
        }
        for &(joint, c, v) in *sets {
            row[channel_index(&empty, joint, c)] = v;
        }
        let row: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        text.push_str(&row.join(" "));
        text.push('\n');
    }
    text
}

fn mixamo_clip() -> (BvhFile, MotionClip) {
    use Channel::*;
    let text = with_frames(
        MIXAMO,
        &[
            &[],
            &[
                ("mixamorig:Hips", Xposition, 10.0),
                ("mixamorig:Hips", Yposition, 85.0),
                ("mixamorig:Hips", Yrotation, 30.0),
                ("mixamorig:LeftArm", Zrotation, -80.0),
                ("mixamorig:LeftForeArm", Yrotation, 60.0),
                ("mixamorig:LeftLeg", Xrotation, 45.0),
                ("mixamorig:Spine1", Xrotation, 15.0),
                ("mixamorig:Head", Zrotation, 10.0),
            ],
            &[
                ("mixamorig:Hips", Zposition, 40.0),
                ("mixamorig:Hips", Yrotation, 90.0),
                ("mixamorig:Hips", Xrotation, 10.0),
                ("mixamorig:RightArm", Xrotation, -30.0),
                ("mixamorig:RightHand", Zrotation, 25.0),
                ("mixamorig:RightFoot", Xrotation, -20.0),
            ],
        ],
    );
    let f = parse("mixamo.bvh", &text).unwrap();
    let clip = MotionClip::from_bvh(&f, &BvhImport::CENTIMETRES);
    (f, clip)
}

#[test]
fn mixamo_rig_maps_onto_the_canonical_skeleton() {
    let (f, clip) = mixamo_clip();
    assert_eq!(f.frames.len(), 3);
    assert_eq!(clip.len(), 3);
    assert!((clip.fps - 30.0).abs() < 1e-3);
    let map = clip.joint_map(&Default::default()).unwrap();
    assert_eq!(map.convention, RigConvention::Mixamo);
    let head_end = f.joint_index("mixamorig:HeadTop_End").unwrap();
    assert_eq!(
        map.sources[Joint::HeadEnd.index()],
        JointSource::Mapped(head_end)
    );
    assert_eq!(
        map.sources[Joint::LeftHandEnd.index()],
        JointSource::Derived
    );
    assert_eq!(
        map.sources[Joint::RightHandEnd.index()],
        JointSource::Derived
    );

    let g = clip.to_canonical(&map);
    assert_eq!(g.len(), 3);
    for (k, gk) in g.iter().enumerate() {
        // Mapped joints are the source's, in metres.
        for j in Joint::ALL {
            if let JointSource::Mapped(i) = map.sources[j.index()] {
                let d = gk.position(j) - clip.frames[k][i].0;
                assert!(d.length() < 1e-6, "frame {k} {j:?}");
            }
        }
        // Derived hand ends continue the forearm → hand bone.
        for (end, hand, fore) in [
            (Joint::LeftHandEnd, Joint::LeftHand, Joint::LeftForeArm),
            (Joint::RightHandEnd, Joint::RightHand, Joint::RightForeArm),
        ] {
            let bone = gk.position(hand) - gk.position(fore);
            let want = gk.position(hand) + bone * (0.10 / 0.26);
            assert!(
                (gk.position(end) - want).length() < 1e-5,
                "frame {k} {end:?}"
            );
            assert_eq!(gk.rotations[end.index()], gk.rotations[hand.index()]);
        }
    }
    // Frame 0 is the bind pose: a T-pose facing +Z gives identity rotations.
    let bind = &g[0];
    assert!((bind.position(Joint::Hips) - Vec3::new(0.0, 0.9025, 0.0)).length() < 1e-6);
    assert!((bind.position(Joint::LeftShoulder) - Vec3::new(0.038, 1.3395, 0.0)).length() < 1e-5);
    for j in Joint::ALL {
        assert!(
            rotation_error(bind.rotations[j.index()], Quat::IDENTITY) < 1e-5,
            "{j:?}"
        );
    }
    // Frame 1: the left arm hangs (−80° about Z) and its frame says so.
    let arm = g[1].frame(Joint::LeftArm);
    let bone = (g[1].position(Joint::LeftForeArm) - arm.position).normalize();
    let along = g[1].rotations[Joint::LeftArm.index()] * Vec3::X;
    assert!((along - bone).length() < 1e-5);
    assert!(bone.y < -0.9, "{bone}");
}

#[test]
fn mixamo_canonical_poses_reproduce_the_motion() {
    // Same proportions as Skeleton::new(1.71): canonical FK of the imported local poses
    // lands on the source joints. (Derived hand ends are left out: `derive_missing` continues
    // the forearm bone, while FK follows the hand's own rotation.)
    let (_, clip) = mixamo_clip();
    let map = clip.joint_map(&Default::default()).unwrap();
    let s = Skeleton::new(0.95 * 1.8);
    let poses = clip.to_canonical_poses(&map);
    let g = clip.to_canonical(&map);
    for (k, (pose, gk)) in poses.iter().zip(&g).enumerate() {
        let fk = s.forward(pose);
        for j in Joint::ALL {
            if map.sources[j.index()] == JointSource::Derived {
                continue;
            }
            let d = (fk.position(j) - gk.position(j)).length();
            assert!(d < 1e-4, "frame {k} {j:?}: {d}");
            assert!(rotation_error(fk.rotations[j.index()], gk.rotations[j.index()]) < 1e-4);
        }
    }
}

#[test]
fn cmu_rig_maps_and_derives_the_head_end() {
    use Channel::*;
    let text = with_frames(
        CMU,
        &[
            &[("Hips", Yposition, 17.0)],
            &[
                ("Hips", Yposition, 16.5),
                ("Hips", Zposition, 3.0),
                ("Hips", Yrotation, -45.0),
                ("LeftArm", Zrotation, -60.0),
                ("LeftForeArm", Xrotation, 30.0),
                ("Neck1", Xrotation, 20.0),
                ("RightUpLeg", Xrotation, -30.0),
            ],
        ],
    );
    let f = parse("cmu.bvh", &text).unwrap();
    assert_eq!(f.joints[1].channels, vec![]);
    let mut buf = Vec::new();
    f.write(&mut buf).unwrap();
    assert_eq!(
        parse("again.bvh", std::str::from_utf8(&buf).unwrap()).unwrap(),
        f
    );
    assert_eq!(f.channel_count(), 6 + 3 * (f.joints.len() - 3));
    let import = BvhImport::fit_height(&f, 1.8, false);
    assert!(
        import.scale > 0.05 && import.scale < 0.09,
        "{}",
        import.scale
    );
    let clip = MotionClip::from_bvh(&f, &import);
    let map = clip.joint_map(&Default::default()).unwrap();
    assert_eq!(map.convention, RigConvention::Cmu);
    let idx = |n: &str| JointSource::Mapped(f.joint_index(n).unwrap());
    assert_eq!(map.sources[Joint::Spine.index()], idx("LowerBack"));
    assert_eq!(map.sources[Joint::Spine1.index()], idx("Spine"));
    assert_eq!(map.sources[Joint::Spine2.index()], idx("Spine1"));
    assert_eq!(map.sources[Joint::Neck.index()], idx("Neck"));
    assert_eq!(
        map.sources[Joint::LeftHandEnd.index()],
        idx("LeftFingerBase")
    );
    assert_eq!(map.sources[Joint::LeftToeBase.index()], idx("LeftToeBase"));
    assert_eq!(map.sources[Joint::HeadEnd.index()], JointSource::Derived);

    let g = clip.to_canonical(&map);
    for (k, gk) in g.iter().enumerate() {
        // HeadEnd continues Neck → Head by the canonical length ratio.
        let bone = gk.position(Joint::Head) - gk.position(Joint::Neck);
        let end = gk.position(Joint::HeadEnd) - gk.position(Joint::Head);
        assert!((end - bone * (0.24 / 0.11)).length() < 1e-5, "frame {k}");
        assert!(gk.positions.iter().all(|p| p.is_finite()));
    }
    assert!(g[0].position(Joint::HeadEnd).y > g[0].position(Joint::Head).y + 0.1);
    assert!((g[0].position(Joint::Hips).y - 17.0 * import.scale).abs() < 1e-6);
    // Bind-pose T-pose facing +Z: straight bones come out unrotated; the neck (and the head,
    // whose end is derived along it) gets the forward tilt of Neck1's OFFSET.
    for j in [
        Joint::Hips,
        Joint::Spine,
        Joint::LeftArm,
        Joint::RightForeArm,
        Joint::LeftLeg,
    ] {
        assert!(
            rotation_error(g[0].rotations[j.index()], Quat::IDENTITY) < 1e-5,
            "{j:?}"
        );
    }
    for j in [Joint::Neck, Joint::Head] {
        let tilt = rotation_error(g[0].rotations[j.index()], Quat::IDENTITY);
        assert!(tilt > 0.05 && tilt < 0.3, "{j:?}: {tilt}");
    }
    // Rotated frame: every canonical bone points where the source bone points.
    for (j, c) in [
        (Joint::LeftArm, Joint::LeftForeArm),
        (Joint::LeftForeArm, Joint::LeftHand),
        (Joint::RightUpLeg, Joint::RightLeg),
        (Joint::Spine, Joint::Spine1),
    ] {
        let s = Skeleton::default();
        let want = (g[1].position(c) - g[1].position(j)).normalize();
        let got = (g[1].rotations[j.index()] * s.offsets[c.index()]).normalize();
        assert!((want - got).length() < 1e-4, "{j:?}: {want} vs {got}");
    }
}

#[test]
fn unmappable_rig_lists_missing_joints() {
    let f = parse("odd.bvh", ODD).unwrap();
    let clip = MotionClip::from_bvh(&f, &BvhImport::CENTIMETRES);
    let e = clip.joint_map(&Default::default()).unwrap_err();
    assert_eq!(e.convention, RigConvention::Canonical);
    let want: Vec<&str> = Joint::ALL
        .into_iter()
        .filter(|&j| !j.is_derivable() && j != Joint::Head)
        .map(Joint::name)
        .collect();
    assert_eq!(e.missing, want);
    assert!(e.to_string().contains("LeftForeArm"));
    // An override (source = canonical) anchors the walk; the rest must still be found.
    let partial = clip.overrides([("root", "hips")]).unwrap();
    let e = clip.joint_map(&partial).unwrap_err();
    assert!(!e.missing.contains(&"Hips") && e.missing.contains(&"LeftArm"));
}

/// Deterministic varied poses (walking hips, assorted joint rotations).
fn poses(s: &Skeleton) -> Vec<Pose> {
    (0..4)
        .map(|f| {
            let t = f as f32;
            let mut p = s.rest_pose();
            p.hips += Vec3::new(0.2 * t, -0.05 * t, 0.4 * t);
            for (i, r) in p.rotations.iter_mut().enumerate() {
                let a = 0.3 * ((i as f32 + 1.0) * (t + 0.7)).sin();
                let axis = Vec3::new((i as f32).sin(), 1.0, (i as f32 * 0.7).cos()).normalize();
                *r = Quat::from_axis_angle(axis, a * (f as f32).min(1.0));
            }
            p
        })
        .collect()
}

/// A canonical-named BVH rig whose bind pose is reshaped: the bone leaving joint j (its
/// children's OFFSETs and its End Site) is turned by `shape[j]`, and the frames carry the
/// local rotations that make the rig perform `poses` anyway.
fn reshaped_rig(s: &Skeleton, poses: &[Pose], shape: &[Quat; JOINT_COUNT]) -> BvhFile {
    let mut f = canonical_file(s, 30.0, poses, 100.0).unwrap();
    for j in Joint::ALL {
        let bj = &mut f.joints[j.index()];
        if let Some(p) = j.parent() {
            bj.offset = shape[p.index()] * bj.offset;
        }
        bj.end_site = bj.end_site.map(|e| shape[j.index()] * e);
    }
    for (row, pose) in f.frames.iter_mut().zip(poses) {
        for j in Joint::ALL {
            let wp = j.parent().map_or(Quat::IDENTITY, |p| shape[p.index()]);
            let local = wp * pose.rotations[j.index()] * shape[j.index()].conjugate();
            let [z, x, y] = super::euler::zxy_degrees(local);
            let k = 3 + 3 * j.index();
            row[k..k + 3].copy_from_slice(&[z as f32, x as f32, y as f32]);
        }
    }
    // Through text, as a file would come.
    let mut buf = Vec::new();
    f.write(&mut buf).unwrap();
    parse("reshaped.bvh", std::str::from_utf8(&buf).unwrap()).unwrap()
}

fn assert_matches_truth(g: &[GlobalPose], s: &Skeleton, poses: &[Pose], what: &str) {
    for (k, (gk, pose)) in g.iter().zip(poses).enumerate() {
        let truth = s.forward(pose);
        for j in Joint::ALL {
            let d = (gk.position(j) - truth.position(j)).length();
            assert!(d < 1e-4, "{what}: frame {k} {j:?} position off by {d}");
            let a = rotation_error(gk.rotations[j.index()], truth.rotations[j.index()]);
            assert!(a < 2e-4, "{what}: frame {k} {j:?} rotation off by {a}");
        }
    }
}

fn canonical_map(clip: &MotionClip) -> crate::skeleton::JointMap {
    let map = clip.joint_map(&Default::default()).unwrap();
    assert!(
        map.sources
            .iter()
            .all(|s| matches!(s, JointSource::Mapped(_)))
    );
    map
}

#[test]
fn rest_correction_undoes_a_rotated_bind_pose() {
    let s = Skeleton::new(1.75);
    let poses = poses(&s);
    // The rig's bind pose faces +X instead of +Z.
    let yaw = Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
    let f = reshaped_rig(&s, &poses, &[yaw; JOINT_COUNT]);
    let clip = MotionClip::from_bvh(&f, &BvhImport::CENTIMETRES);
    let map = canonical_map(&clip);
    let correction = clip.rest_correction(&map);
    for (j, c) in Joint::ALL.iter().zip(correction) {
        assert!(rotation_error(c, yaw) < 1e-5, "{j:?}");
    }
    assert_matches_truth(&clip.to_canonical(&map), &s, &poses, "yawed bind");
    // The first pose is the canonical rest pose: identity rotations, although every source
    // joint is turned by −90° from its own bind pose.
    let g0 = &clip.to_canonical(&map)[0];
    for j in Joint::ALL {
        assert!(rotation_error(g0.rotations[j.index()], Quat::IDENTITY) < 1e-5);
        assert!(rotation_error(clip.frames[0][j.index()].1, yaw.conjugate()) < 1e-5);
    }
    // The bind pose itself faces +X, and says so.
    let bind = MotionClip {
        frames: vec![clip.bind.clone()],
        ..clip.clone()
    };
    let gb = &bind.to_canonical(&map)[0];
    let fwd = gb.frame(Joint::Hips).forward;
    assert!((fwd - Vec3::X).length() < 1e-5, "{fwd}");

    // Without the correction the rotations would be off by the yaw.
    let raw = clip.frames[1][Joint::Spine2.index()].1;
    let truth = s.forward(&poses[1]).rotations[Joint::Spine2.index()];
    assert!(rotation_error(raw, truth) > 1.5);
}

#[test]
fn rest_correction_handles_an_a_pose_bind() {
    let s = Skeleton::default();
    let poses = poses(&s);
    let mut shape = [Quat::IDENTITY; JOINT_COUNT];
    for j in [
        Joint::LeftArm,
        Joint::LeftForeArm,
        Joint::LeftHand,
        Joint::LeftHandEnd,
    ] {
        shape[j.index()] = Quat::from_rotation_z(-45f32.to_radians());
    }
    for j in [
        Joint::RightArm,
        Joint::RightForeArm,
        Joint::RightHand,
        Joint::RightHandEnd,
    ] {
        shape[j.index()] = Quat::from_rotation_z(45f32.to_radians());
    }
    let f = reshaped_rig(&s, &poses, &shape);
    // The left arm really hangs at 45° in the file.
    let bind = f.bind_pose();
    let d = bind[Joint::LeftForeArm.index()].0 - bind[Joint::LeftArm.index()].0;
    assert!((d.normalize() - Vec3::new(1.0, -1.0, 0.0).normalize()).length() < 1e-5);
    let clip = MotionClip::from_bvh(&f, &BvhImport::CENTIMETRES);
    let map = canonical_map(&clip);
    assert_matches_truth(&clip.to_canonical(&map), &s, &poses, "A-pose bind");
}

#[test]
fn rest_correction_handles_a_z_up_file() {
    let s = Skeleton::default();
    let poses = poses(&s);
    // A Z-up file: the whole world turned by +90° about X (Y up → Z up, +Z forward → −Y).
    let up = Quat::from_rotation_x(std::f32::consts::FRAC_PI_2);
    let mut f = canonical_file(&s, 30.0, &poses, 100.0).unwrap();
    for j in &mut f.joints {
        j.offset = up * j.offset;
        j.end_site = j.end_site.map(|e| up * e);
    }
    for (row, pose) in f.frames.iter_mut().zip(&poses) {
        let h = up * (pose.hips * 100.0);
        row[..3].copy_from_slice(&h.to_array());
        for j in Joint::ALL {
            let [z, x, y] =
                super::euler::zxy_degrees(up * pose.rotations[j.index()] * up.conjugate());
            let k = 3 + 3 * j.index();
            row[k..k + 3].copy_from_slice(&[z as f32, x as f32, y as f32]);
        }
    }
    let import = BvhImport {
        scale: 0.01,
        z_up: true,
    };
    assert!((150.0..250.0).contains(&f.bind_height(true)));
    let clip = MotionClip::from_bvh(&f, &import);
    let map = canonical_map(&clip);
    assert_matches_truth(&clip.to_canonical(&map), &s, &poses, "Z-up file");
}

#[test]
fn rest_correction_ignores_the_sources_own_joint_axes() {
    // An FBX/glTF-like clip: T-pose bind facing +Z, but every source joint carries its own
    // bind orientation (bone-aligned axes), so its world rotations are not ours.
    let s = Skeleton::default();
    let poses = poses(&s);
    let orient: Vec<Quat> = (0..JOINT_COUNT)
        .map(|i| {
            Quat::from_euler(
                glam::EulerRot::YXZ,
                i as f32 * 0.7,
                1.0 - i as f32 * 0.2,
                0.3,
            )
        })
        .collect();
    let rest = s.forward(&s.rest_pose());
    let world = |g: &GlobalPose| -> Vec<(Vec3, Quat)> {
        (0..JOINT_COUNT)
            .map(|i| (g.positions[i], g.rotations[i] * orient[i]))
            .collect()
    };
    let clip = MotionClip {
        fps: 30.0,
        joint_names: Joint::NAMES
            .iter()
            .map(|n| format!("Armature|{n}"))
            .collect(),
        parents: Joint::ALL
            .iter()
            .map(|j| j.parent().map(Joint::index))
            .collect(),
        bind: world(&rest),
        frames: poses.iter().map(|p| world(&s.forward(p))).collect(),
    };
    let map = canonical_map(&clip);
    let g = clip.to_canonical(&map);
    assert_matches_truth(&g, &s, &poses, "oriented joints");
    // In its bind pose such a rig yields identity canonical rotations.
    let bind = MotionClip {
        frames: vec![clip.bind.clone()],
        ..clip
    };
    for q in bind.to_canonical(&map)[0].rotations {
        assert!(rotation_error(q, Quat::IDENTITY) < 1e-5);
    }
}

#[test]
fn canonical_bvh_reads_back_as_canonical_poses() {
    let s = Skeleton::default();
    let poses = poses(&s);
    let mut buf = Vec::new();
    bvh::write_canonical(&s, 30.0, &poses, &mut buf, bvh::CENTIMETRES_PER_METRE).unwrap();
    let f = parse("out.bvh", std::str::from_utf8(&buf).unwrap()).unwrap();
    let clip = MotionClip::from_bvh(&f, &BvhImport::CENTIMETRES);
    let map = canonical_map(&clip);
    assert_eq!(map.convention, RigConvention::Canonical);
    let back = clip.to_canonical_poses(&map);
    for (a, b) in back.iter().zip(&poses) {
        assert!((a.hips - b.hips).length() < 1e-5);
        for j in Joint::ALL {
            assert!(rotation_error(a.rotations[j.index()], b.rotations[j.index()]) < 1e-4);
        }
    }
}

#[test]
fn a_written_canonical_bvh_measures_the_skeletons_own_height() {
    // What `retarget` measures for a BVH with no --height: the bind pose with End Sites.
    for height in [1.5, 1.8949, 2.1] {
        let s = Skeleton::new(height);
        let mut text = Vec::new();
        bvh::write_canonical(&s, 30.0, &poses(&s), &mut text, 100.0).unwrap();
        let f = parse("x.bvh", std::str::from_utf8(&text).unwrap()).unwrap();
        let measured = f.bind_height(false) / 100.0;
        assert!(
            (measured - height).abs() < 1e-3,
            "height {height}: the written file measures {measured}"
        );
    }
}
