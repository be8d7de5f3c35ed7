//! Pose and root arguments shared by `render` and `rays`: pose files (`render::pose_file`),
//! the built-in poses that go with the built-in scenes, and the `--root X,Z,YAW` parser.

use crate::render::pose_file;
use crate::sensing::root::Root;
use crate::skeleton::{GlobalPose, Joint, Pose, Skeleton};
use crate::solve::feet::two_bone;
use anyhow::{Context, bail};
use glam::{Quat, Vec3, vec3};

/// `--help` text on pose files, for the subcommands that take a `--pose`.
macro_rules! pose_help {
    () => {
        r#"POSE FILES (JSON; metres, Y up, rest pose is a T-pose facing +Z with the left on +X)

  Rotations form: pelvis world position, quaternions [x, y, z, w]; hips_rotation is the
  pelvis' world rotation (also accepted as rotations.Hips), others are parent-relative.
  Missing joints are the identity; non-unit quaternions are normalised.

    {"height": 1.8, "hips": [0, 0.53, -0.05], "hips_rotation": [0, 0, 0, 1],
     "rotations": {"LeftUpLeg": [-0.7071, 0, 0, 0.7071], "LeftLeg": [0.7071, 0, 0, 0.7071]}}

  Positions form: world joint positions (rotations identity; the hips face along the hip
  axis). All joints but Spine1 and the end joints (HeadEnd, *HandEnd, *ToeBase) are required.

    {"height": 1.8, "positions": {"Hips": [0, 0.95, 0], "Spine": [0, 1.05, 0], ...}}

  Joint names: Hips Spine Spine1 Spine2 Neck Head HeadEnd LeftShoulder LeftArm LeftForeArm
  LeftHand LeftHandEnd RightShoulder RightArm RightForeArm RightHand RightHandEnd LeftUpLeg
  LeftLeg LeftFoot LeftToeBase RightUpLeg RightLeg RightFoot RightToeBase"#
    };
}
pub(crate) use pose_help;

/// `--root X,Z,YAW`: metres, metres, degrees (yaw 0 faces +Z, positive turns toward +X).
pub fn parse_root(s: &str) -> Result<Root, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let nums: Result<Vec<f32>, _> = parts.iter().map(|p| p.parse::<f32>()).collect();
    match nums.as_deref() {
        Ok([x, z, yaw]) if [x, z, yaw].iter().all(|v| v.is_finite()) => {
            Ok(Root::new(*x, *z, yaw.to_radians()))
        }
        _ => Err(format!(
            "expected X,Z,YAW (three finite numbers), got '{s}'"
        )),
    }
}

/// A pose file or a built-in pose: the skeleton and its world pose.
pub fn load_pose(spec: &str) -> anyhow::Result<(Skeleton, GlobalPose)> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        let s = Skeleton::default();
        let pose = builtin_pose(&s, name)?;
        let g = s.forward(&pose);
        return Ok((s, g));
    }
    let text = std::fs::read_to_string(spec).with_context(|| format!("{spec}: cannot read"))?;
    let f = pose_file::parse(&text).with_context(|| format!("{spec}: bad pose file"))?;
    Ok((f.skeleton, f.global))
}

/// Built-in poses for the built-in scenes: `seated` (on the chair, hands on the desk) and
/// `standing` (arms down, in front of the chair).
pub fn builtin_pose(s: &Skeleton, name: &str) -> anyhow::Result<Pose> {
    match name {
        "seated" => Ok(seated_at_desk(s)),
        "standing" => {
            let mut p = s.rest_pose();
            p.hips.z = 0.45;
            p.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(-75f32.to_radians());
            p.rotations[Joint::RightArm.index()] = Quat::from_rotation_z(75f32.to_radians());
            Ok(p)
        }
        _ => bail!("builtin:{name}: unknown pose; expected builtin:seated or builtin:standing"),
    }
}

/// Sitting on the built-in chair (pelvis 8 cm above the seat), thighs forward, shins down, feet
/// on the ground, torso leaning a little forward, both hands on the desk top.
fn seated_at_desk(s: &Skeleton) -> Pose {
    let mut p = s.rest_pose();
    p.hips = vec3(0.0, 0.53, -0.05);
    for (hip, knee) in [
        (Joint::LeftUpLeg, Joint::LeftLeg),
        (Joint::RightUpLeg, Joint::RightLeg),
    ] {
        // Hip flexion 90° puts the thigh forward; the knee bends it back down.
        p.rotations[hip.index()] = Quat::from_rotation_x(-90f32.to_radians());
        p.rotations[knee.index()] = Quat::from_rotation_x(90f32.to_radians());
    }
    p.rotations[Joint::Spine.index()] = Quat::from_rotation_x(8f32.to_radians());
    p.rotations[Joint::Spine2.index()] = Quat::from_rotation_x(4f32.to_radians());
    p.rotations[Joint::Neck.index()] = Quat::from_rotation_x(-6f32.to_radians());
    // Palms 3 cm above the desk top (0.75 m), shoulder-width apart, elbows out and down.
    for (arm, fore, hand, side) in [
        (Joint::LeftArm, Joint::LeftForeArm, Joint::LeftHand, 1.0),
        (Joint::RightArm, Joint::RightForeArm, Joint::RightHand, -1.0),
    ] {
        let target = vec3(0.2 * side, 0.78, 0.5);
        let g = s.forward(&p);
        let shoulder = g.position(arm);
        let (a, b) = (
            s.offsets[fore.index()].length(),
            s.offsets[hand.index()].length(),
        );
        let (elbow, _) = two_bone(shoulder, target, a, b, vec3(side, -1.0, 0.0));
        aim(s, &mut p, arm, fore, elbow);
        aim(s, &mut p, fore, hand, target);
    }
    p
}

/// Turn `joint` so that its `child` lies toward `toward` (world), by the smallest rotation.
fn aim(s: &Skeleton, p: &mut Pose, joint: Joint, child: Joint, toward: Vec3) {
    let g = s.forward(p);
    let now = g.position(child) - g.position(joint);
    let want = toward - g.position(joint);
    let turn = Quat::from_rotation_arc(now.normalize(), want.normalize());
    let world = turn * g.rotations[joint.index()];
    let parent = joint
        .parent()
        .map_or(Quat::IDENTITY, |j| g.rotations[j.index()]);
    p.rotations[joint.index()] = (parent.inverse() * world).normalize();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_argument_is_metres_and_degrees() {
        let r = parse_root("-1, 2.5, 90").unwrap();
        assert_eq!(r.position, vec3(-1.0, 0.0, 2.5));
        assert!((r.yaw - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!(parse_root("1,2").is_err() && parse_root("1,2,x").is_err());
        assert!(parse_root("1,2,inf").is_err());
    }

    #[test]
    fn poses_load_from_builtins_and_name_bad_files() {
        let (s, g) = load_pose("builtin:standing").unwrap();
        assert_eq!(s.height, crate::skeleton::DEFAULT_HEIGHT);
        assert!(g.position(Joint::Hips).y > 0.8);
        let e = load_pose("builtin:lying").unwrap_err();
        assert!(format!("{e:#}").contains("builtin:lying"));
        let e = load_pose("/nonexistent/pose.json").unwrap_err();
        assert!(format!("{e:#}").contains("pose.json"));
    }
}
