use super::*;
use crate::skeleton::{JOINT_COUNT, Joint, Pose, Skeleton};
use glam::EulerRot;
use glam::{DQuat, Quat, Vec3};

const SMALL: &str = "HIERARCHY
ROOT Hips
{
\tOFFSET 0 0 0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
\tJOINT Chest
\t{
\t\tOFFSET 0 10 0
\t\tCHANNELS 3 Xrotation Yrotation Zrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0 5 0
\t\t}
\t}
\tJOINT Leg
\t{
\t\tOFFSET 2 -1 0
\t\tCHANNELS 2 Yposition Zrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0 -10 0
\t\t}
\t}
}
MOTION
Frames: 2
Frame Time: 0.04
0 90 0 0 0 0 0 0 0 0 0
1 90 2 90 0 0 30 40 50 5 45
";

fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
    (a - b).length() < tol
}

/// Angle between two rotations, accurate for small angles (unlike an acos of the dot).
pub(crate) fn rotation_error(a: Quat, b: Quat) -> f32 {
    let d = a * b.conjugate();
    2.0 * d.xyz().length().atan2(d.w.abs())
}

fn same_rotation(a: Quat, b: Quat, tol: f32) -> bool {
    rotation_error(a, b) < tol
}

#[test]
fn parses_hierarchy_and_motion() {
    let f = parse("small.bvh", SMALL).unwrap();
    assert_eq!(f.joints.len(), 3);
    assert_eq!(f.joints[0].name, "Hips");
    assert_eq!(f.joints[0].parent, None);
    assert_eq!(f.joints[1].parent, Some(0));
    assert_eq!(f.joints[2].parent, Some(0));
    assert_eq!(f.joints[1].offset, Vec3::new(0.0, 10.0, 0.0));
    assert_eq!(f.joints[2].end_site, Some(Vec3::new(0.0, -10.0, 0.0)));
    assert_eq!(
        f.joints[2].channels,
        vec![Channel::Yposition, Channel::Zrotation]
    );
    assert_eq!(f.channel_count(), 11);
    assert_eq!(f.frame_time, 0.04);
    assert!((f.fps() - 25.0).abs() < 1e-4);
    assert_eq!(f.frames.len(), 2);
    assert_eq!(f.frames[1][10], 45.0);
    assert_eq!(f.joint_index("Leg"), Some(2));
}

#[test]
fn global_pose_applies_channels_in_listed_order() {
    let f = parse("small.bvh", SMALL).unwrap();
    let g = f.global_pose(1);
    let hips_r = Quat::from_rotation_z(90f32.to_radians());
    assert!(close(g[0].0, Vec3::new(1.0, 90.0, 2.0), 1e-5));
    assert!(same_rotation(g[0].1, hips_r, 1e-6));
    // Chest: intrinsic X then Y then Z, in degrees, under the hips.
    let chest_local = Quat::from_rotation_x(30f32.to_radians())
        * Quat::from_rotation_y(40f32.to_radians())
        * Quat::from_rotation_z(50f32.to_radians());
    assert!(same_rotation(g[1].1, hips_r * chest_local, 1e-5));
    assert!(close(g[1].0, Vec3::new(-9.0, 90.0, 2.0), 1e-4));
    // Not the same as another order.
    let zyx = Quat::from_euler(EulerRot::ZYX, 50f32.to_radians(), 40f32.to_radians(), 0.5);
    assert!(!same_rotation(chest_local, zyx, 1e-2));
    // Leg: Yposition replaces the OFFSET's y (5, not −1); x keeps the OFFSET's 2.
    assert!(close(
        g[2].0,
        Vec3::new(1.0, 90.0, 2.0) + hips_r * Vec3::new(2.0, 5.0, 0.0),
        1e-4
    ));
    assert!(same_rotation(
        g[2].1,
        hips_r * Quat::from_rotation_z(45f32.to_radians()),
        1e-5
    ));
    // The bind pose ignores channels entirely.
    let b = f.bind_pose();
    assert_eq!(b[2], (Vec3::new(2.0, -1.0, 0.0), Quat::IDENTITY));
    assert!(
        (f.bind_height(false) - 26.0).abs() < 1e-5,
        "{}",
        f.bind_height(false)
    );
}

#[test]
fn import_scales_and_turns_z_up() {
    let t = (Vec3::new(1.0, 2.0, 3.0), Quat::from_rotation_z(0.5));
    let (p, r) = BvhImport::CENTIMETRES.apply(t);
    assert!(close(p, Vec3::new(0.01, 0.02, 0.03), 1e-7));
    assert_eq!(r, t.1);
    let z_up = BvhImport {
        scale: 1.0,
        z_up: true,
    };
    // Z up becomes Y up, −Y (Blender's front) becomes +Z, X stays X.
    let (p, _) = z_up.apply((Vec3::new(1.0, -2.0, 3.0), Quat::IDENTITY));
    assert!(close(p, Vec3::new(1.0, 3.0, 2.0), 1e-6));
    // A rotation about the file's up axis is a rotation about ours.
    let (_, r) = z_up.apply((Vec3::ZERO, Quat::from_rotation_z(0.5)));
    assert!(same_rotation(r, Quat::from_rotation_y(0.5), 1e-6));
    let f = parse("small.bvh", SMALL).unwrap();
    let fit = BvhImport::fit_height(&f, 1.3, false);
    assert!((fit.scale - 0.05).abs() < 1e-6);
}

fn err(text: &str) -> BvhError {
    parse("bad.bvh", text).unwrap_err()
}

#[test]
fn errors_name_file_line_and_token() {
    let e = err(&SMALL.replace("\t\tOFFSET 0 10 0", "\t\tOFSET 0 10 0"));
    assert_eq!(e.line, 8);
    assert_eq!(
        e.kind,
        BvhErrorKind::UnknownKeyword {
            token: "OFSET".into()
        }
    );
    assert_eq!(e.to_string(), "bad.bvh:8: unknown keyword `OFSET`");

    // Missing brace: the Leg joint is never closed before MOTION.
    let e = err(&SMALL.replace("\t}\n}\nMOTION", "}\nMOTION"));
    assert_eq!(
        e.kind,
        BvhErrorKind::MissingBrace {
            joint: "Hips".into()
        }
    );
    assert!(
        e.to_string().contains("missing `}` closing joint `Hips`"),
        "{e}"
    );
    let e = err(&SMALL.replace("JOINT Leg\n\t{", "JOINT Leg\n"));
    assert!(
        matches!(&e.kind, BvhErrorKind::Expected { found, .. } if found == "OFFSET"),
        "{e}"
    );
    assert_eq!(e.line, 17);

    // A row with a missing channel value names the frame.
    let e = err(&SMALL.replace("30 40 50 5 45", "30 40 50 5"));
    assert_eq!(
        e.kind,
        BvhErrorKind::RowLength {
            frame: 1,
            expected: 11,
            found: 10
        }
    );
    assert_eq!(e.line, 29);
    let e = err(&SMALL.replace("30 40 50 5 45", "30 40 50 5 45 6"));
    assert!(matches!(e.kind, BvhErrorKind::RowLength { found: 12, .. }));

    // NaN / Inf name frame, channel and the joint it belongs to.
    let e = err(&SMALL.replace("30 40 50 5 45", "30 nan 50 5 45"));
    assert_eq!(
        e.kind,
        BvhErrorKind::NonFiniteValue {
            frame: 1,
            channel: 7,
            joint: "Chest".into(),
            kind: Channel::Yrotation,
            token: "nan".into()
        }
    );
    assert_eq!(
        e.to_string(),
        "bad.bvh:29: frame 1, channel 7 (Chest Yrotation): `nan` is not finite"
    );
    let e = err(&SMALL.replace("0 90 0 0 0", "0 inf 0 0 0"));
    assert!(
        matches!(&e.kind, BvhErrorKind::NonFiniteValue { frame: 0, channel: 1, joint, kind: Channel::Yposition, .. } if joint == "Hips"),
        "{e}"
    );
    let e = err(&SMALL.replace("0 90 0 0 0", "0 9o 0 0 0"));
    assert!(matches!(&e.kind, BvhErrorKind::BadValue { token, .. } if token == "9o"));

    // Frames count vs rows.
    let e = err(&SMALL.replace("Frames: 2", "Frames: 3"));
    assert_eq!(
        e.kind,
        BvhErrorKind::FrameCount {
            declared: 3,
            found: 2
        }
    );
    let e = err(&SMALL.replace("Frames: 2", "Frames: two"));
    assert!(
        matches!(&e.kind, BvhErrorKind::BadNumber { field, token } if field == "Frames" && token == "two")
    );

    // Frame Time must be positive.
    for bad in ["0", "-0.04", "nan", "x"] {
        let e = err(&SMALL.replace("Frame Time: 0.04", &format!("Frame Time: {bad}")));
        assert_eq!(
            e.kind,
            BvhErrorKind::FrameTime { token: bad.into() },
            "{bad}"
        );
        assert_eq!(e.line, 27);
    }

    // No root.
    let e = err("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
    assert_eq!(e.kind, BvhErrorKind::NoRoot);
    let e = err("");
    assert!(matches!(e.kind, BvhErrorKind::UnexpectedEof { .. }), "{e}");

    // Duplicate joint names.
    let e = err(&SMALL.replace("JOINT Leg", "JOINT Chest"));
    assert_eq!(
        e.kind,
        BvhErrorKind::DuplicateJoint {
            joint: "Chest".into(),
            first_line: 6
        }
    );
    assert_eq!(e.line, 15);

    // Channel declarations.
    let e = err(&SMALL.replace(
        "CHANNELS 2 Yposition Zrotation",
        "CHANNELS 2 Yposition Wrotation",
    ));
    assert!(
        matches!(&e.kind, BvhErrorKind::UnknownChannel { joint, token } if joint == "Leg" && token == "Wrotation")
    );
    let e = err(&SMALL.replace(
        "CHANNELS 2 Yposition Zrotation",
        "CHANNELS 2 Zrotation Zrotation",
    ));
    assert!(matches!(
        &e.kind,
        BvhErrorKind::DuplicateChannel {
            channel: Channel::Zrotation,
            ..
        }
    ));
    let e = err(&SMALL.replace("CHANNELS 2 Yposition", "CHANNELS 99999999999999 Yposition"));
    assert!(matches!(&e.kind, BvhErrorKind::ChannelCount { .. }));
    let e = err(&SMALL.replace("OFFSET 2 -1 0", "OFFSET 2 -1"));
    assert!(
        matches!(&e.kind, BvhErrorKind::BadNumber { field, token } if field == "joint `Leg` OFFSET z" && token == "CHANNELS"),
        "{e}"
    );
    let e = err(&SMALL.replace("OFFSET 2 -1 0", "OFFSET 2 -1 inf"));
    assert!(matches!(&e.kind, BvhErrorKind::BadNumber { .. }));
    let e = err(&SMALL.replace("\t\tOFFSET 2 -1 0\n", ""));
    assert_eq!(
        e.kind,
        BvhErrorKind::MissingOffset {
            joint: "Leg".into()
        }
    );
    let e = err(&SMALL.replace("MOTION", "}\nMOTION"));
    assert_eq!(e.kind, BvhErrorKind::UnmatchedBrace);
    let e = err(&SMALL.replace("\nMOTION\nFrames: 2\nFrame Time: 0.04\n0 90 0 0 0 0 0 0 0 0 0\n1 90 2 90 0 0 30 40 50 5 45\n", "\n"));
    assert_eq!(e.kind, BvhErrorKind::MissingMotion);
}

#[test]
fn tolerant_of_crlf_bom_glued_braces_and_names() {
    let text = format!(
        "\u{feff}{}",
        SMALL
            .replace("JOINT Leg\n\t{", "JOINT Left Leg{")
            .replace("Frames: 2", "Frames:2")
            .replace('\n', "\r\n")
    );
    let f = parse("crlf.bvh", &text).unwrap();
    assert_eq!(f.joints[2].name, "Left Leg");
    assert_eq!(f.frames.len(), 2);
}

/// Deterministic pseudo-random numbers for tests (no dependency on rand's API).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 40) as f32) / ((1u64 << 24) as f32)
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }

    fn rotation(&mut self) -> Quat {
        let axis = Vec3::new(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        )
        .normalize_or(Vec3::Y);
        Quat::from_axis_angle(axis, self.range(-3.1, 3.1))
    }
}

#[test]
fn never_panics_on_truncated_or_mangled_files() {
    let mut buf = Vec::new();
    let s = Skeleton::default();
    write_canonical(&s, 30.0, &[s.rest_pose(); 2], &mut buf, 100.0).unwrap();
    let canonical = String::from_utf8(buf).unwrap();
    for text in [SMALL, canonical.as_str()] {
        let cuts: Vec<usize> = (0..=text.len())
            .filter(|&i| text.is_char_boundary(i))
            .collect();
        let mut ok = 0;
        for &i in &cuts {
            if parse("cut.bvh", &text[..i]).is_ok() {
                ok += 1;
            }
        }
        // Only cuts inside (or right after) the last row's final number can parse.
        assert!(ok < 20, "{ok}");
    }
    let mut rng = Lcg(7);
    let junk = [
        "{", "}", "JOINT", "End", "Site", "OFFSET", "CHANNELS", "7", "-", "MOTION", "\n", "nan",
        "Frames:", "1e40", "ROOT",
    ];
    let words: Vec<&str> = SMALL.split_inclusive(char::is_whitespace).collect();
    for _ in 0..3000 {
        let mut w = words.clone();
        for _ in 0..1 + (rng.next() * 3.0) as usize {
            let k = (rng.next() * w.len() as f32) as usize % w.len();
            match (rng.next() * 3.0) as usize {
                0 => {
                    w.remove(k);
                }
                1 => w[k] = junk[(rng.next() * junk.len() as f32) as usize % junk.len()],
                _ => w.insert(
                    k,
                    junk[(rng.next() * junk.len() as f32) as usize % junk.len()],
                ),
            }
        }
        let _ = parse("fuzz.bvh", &w.concat());
    }
    // Deep nesting needs no recursion.
    let mut deep = String::from("HIERARCHY\n");
    for i in 0..20000 {
        deep.push_str(&format!("JOINT j{i} {{ OFFSET 0 1 0\n"));
    }
    deep = deep.replacen("JOINT", "ROOT", 1);
    let e = parse("deep.bvh", &deep).unwrap_err();
    assert!(matches!(
        e.kind,
        BvhErrorKind::MissingMotion | BvhErrorKind::MissingBrace { .. }
    ));
}

#[test]
fn generic_write_round_trips_exactly() {
    let f = parse("small.bvh", SMALL).unwrap();
    let mut buf = Vec::new();
    f.write(&mut buf).unwrap();
    let back = parse("again.bvh", std::str::from_utf8(&buf).unwrap()).unwrap();
    assert_eq!(back, f);
    let mut broken = f.clone();
    broken.frames[0].pop();
    assert!(broken.write(Vec::new()).is_err());
    let mut broken = f;
    broken.joints.swap(0, 1);
    assert!(broken.write(Vec::new()).is_err());
}

#[test]
fn euler_zxy_recomposes_including_gimbal_lock() {
    let mut rng = Lcg(3);
    let mut qs: Vec<Quat> = (0..500).map(|_| rng.rotation()).collect();
    for x in [90.0f32, -90.0, 89.999, -89.999, 89.9, 90.0 - 1e-5] {
        for (z, y) in [
            (0.0f32, 0.0f32),
            (30.0, -50.0),
            (170.0, 175.0),
            (-120.0, 60.0),
        ] {
            qs.push(
                Quat::from_rotation_z(z.to_radians())
                    * Quat::from_rotation_x(x.to_radians())
                    * Quat::from_rotation_y(y.to_radians()),
            );
        }
    }
    for q in qs {
        let [z, x, y] = crate::motion::euler::zxy_degrees(q);
        assert!((-90.0..=90.0).contains(&x));
        assert!(z.abs() <= 180.0 && y.abs() <= 180.0);
        let back = DQuat::from_rotation_z(z.to_radians())
            * DQuat::from_rotation_x(x.to_radians())
            * DQuat::from_rotation_y(y.to_radians());
        let q64 = DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64).normalize();
        assert!(back.angle_between(q64) < 1e-6, "{q:?} → {z} {x} {y}");
    }
}

/// A synthesized-like sequence: walking hips, random joint rotations, near-gimbal elbows.
fn varied_poses(s: &Skeleton, n: usize) -> Vec<Pose> {
    let mut rng = Lcg(11);
    (0..n)
        .map(|f| {
            let mut p = s.rest_pose();
            p.hips += Vec3::new(0.3 * f as f32, rng.range(-0.3, 0.1), -0.7 * f as f32);
            for r in p.rotations.iter_mut() {
                *r = rng.rotation();
            }
            let gimbal = [90.0f32, -90.0, 89.99, -89.995][f % 4];
            p.rotations[Joint::LeftForeArm.index()] = Quat::from_rotation_z(0.4)
                * Quat::from_rotation_x(gimbal.to_radians())
                * Quat::from_rotation_y(-1.2);
            p.rotations[Joint::Hips.index()] =
                Quat::from_rotation_x(gimbal.to_radians()) * Quat::from_rotation_y(2.5);
            p
        })
        .collect()
}

#[test]
fn write_canonical_round_trips_forward_kinematics() {
    let s = Skeleton::new(1.74);
    let poses = varied_poses(&s, 12);
    let mut buf = Vec::new();
    write_canonical(&s, 30.0, &poses, &mut buf, CENTIMETRES_PER_METRE).unwrap();
    let text = String::from_utf8(buf).unwrap();
    let f = parse("canonical.bvh", &text).unwrap();

    let names: Vec<&str> = f.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, Joint::NAMES);
    assert_eq!(f.channel_count(), 6 + 3 * (JOINT_COUNT - 1));
    assert_eq!(
        f.joints[0].channels,
        [
            Channel::Xposition,
            Channel::Yposition,
            Channel::Zposition,
            Channel::Zrotation,
            Channel::Xrotation,
            Channel::Yrotation
        ]
    );
    for (j, bj) in Joint::ALL.iter().zip(&f.joints) {
        assert_eq!(bj.parent, j.parent().map(Joint::index));
        assert_eq!(bj.end_site.is_some(), j.is_end(), "{j:?}");
        if *j != Joint::Hips {
            assert_eq!(bj.channels, CANONICAL_ROTATION_ORDER);
            assert!(close(bj.offset, s.offsets[j.index()] * 100.0, 1e-4));
        }
    }
    assert_eq!(f.joints[0].offset, Vec3::ZERO);
    assert!((f.fps() - 30.0).abs() < 1e-3);
    assert_eq!(f.frames.len(), poses.len());
    for (k, pose) in poses.iter().enumerate() {
        let truth = s.forward(pose);
        let g = f.global_pose(k);
        for j in Joint::ALL {
            let (p, r) = g[j.index()];
            let d = (p / 100.0 - truth.position(j)).length();
            assert!(d < 1e-4, "frame {k} {j:?}: {d} m");
            let a = rotation_error(r, truth.rotations[j.index()]);
            assert!(a < 1e-4, "frame {k} {j:?}: {a} rad");
        }
    }
    // Written in metres, read back in metres.
    let mut buf = Vec::new();
    write_canonical(&s, 30.0, &poses[..2], &mut buf, 1.0).unwrap();
    let f = parse("m.bvh", std::str::from_utf8(&buf).unwrap()).unwrap();
    let g = f.global_pose(1);
    assert!(close(
        g[Joint::HeadEnd.index()].0,
        s.forward(&poses[1]).position(Joint::HeadEnd),
        1e-4
    ));
}

#[test]
fn write_canonical_rejects_bad_input() {
    let s = Skeleton::default();
    let mut p = s.rest_pose();
    assert!(write_canonical(&s, 0.0, &[p], Vec::new(), 100.0).is_err());
    assert!(write_canonical(&s, 30.0, &[p], Vec::new(), f32::NAN).is_err());
    p.rotations[Joint::LeftHand.index()] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    let e = write_canonical(&s, 30.0, &[s.rest_pose(), p], Vec::new(), 100.0).unwrap_err();
    assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
    assert!(e.to_string().contains("frame 1, joint LeftHand"), "{e}");
}
