//! A small JSON pose format for pictures and tests.
//!
//! Two forms; units are metres, world is Y up (glTF), the rest pose is a T-pose facing +Z with
//! the character's left on +X. Joint names are the 25 canonical ones (`Hips`, `Spine`, …,
//! `RightToeBase`; see `skeleton::Joint`).
//!
//! **Rotations** — what the skeleton really is:
//!
//! ```json
//! {
//!   "height": 1.8,
//!   "hips": [0.0, 0.53, -0.05],
//!   "hips_rotation": [0.0, 0.0, 0.0, 1.0],
//!   "rotations": { "LeftUpLeg": [-0.7071, 0, 0, 0.7071], "LeftLeg": [0.7071, 0, 0, 0.7071] }
//! }
//! ```
//!
//! `hips` is the pelvis' world position. Quaternions are `[x, y, z, w]`; `hips_rotation` is the
//! pelvis' world rotation (also accepted as `rotations.Hips`), every other rotation is relative
//! to the joint's parent. Missing joints (and a missing `hips_rotation`) are the identity.
//! Non-unit quaternions are normalised; a zero quaternion is an error.
//!
//! **Positions** — world joint positions, enough for pictures:
//!
//! ```json
//! { "height": 1.8, "positions": { "Hips": [0, 0.53, 0], "Spine": [0, 0.63, 0], … } }
//! ```
//!
//! Every joint except the end joints (`HeadEnd`, `LeftHandEnd`, `RightHandEnd`, `LeftToeBase`,
//! `RightToeBase`) and `Spine1` is required; those are derived from their neighbours as for
//! imported rigs. Joint rotations are then the identity, except the hips, which get the
//! heading of the hip axis so that the root faces where the pelvis faces.
//!
//! `height` (default 1.8) scales the skeleton in the rotations form, and the contact spheres
//! in both. Unknown joint names, unknown fields, non-finite numbers and mixing the two forms are
//! errors that name the joint and field.

use crate::skeleton::{
    DEFAULT_HEIGHT, GlobalPose, JOINT_COUNT, Joint, JointMap, JointSource, Pose, RigConvention,
    Skeleton,
};
use glam::{Quat, Vec3};
use serde::Deserialize;
use std::collections::BTreeMap;

/// Quaternions shorter than this are rejected as zero rather than normalised.
const MIN_QUAT_NORM: f32 = 1e-6;

/// What a pose file describes.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseFile {
    pub skeleton: Skeleton,
    /// The local pose, for the rotations form; `None` for the positions form.
    pub pose: Option<Pose>,
    /// World joint transforms (forward kinematics of `pose`, or the given positions).
    pub global: GlobalPose,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseFileError {
    #[error("not valid pose JSON: {0}")]
    Json(String),
    #[error(
        "{field}: unknown joint '{name}' (expected a canonical name such as Hips, Spine2, LeftForeArm)"
    )]
    UnknownJoint { field: &'static str, name: String },
    #[error("{field}: '{joint}' has a non-finite number (NaN or Inf)")]
    NonFinite { field: &'static str, joint: String },
    #[error("{field}: '{joint}' is a zero quaternion")]
    ZeroQuaternion { field: &'static str, joint: String },
    #[error("height must be a positive finite number of metres, got {0}")]
    Height(f32),
    #[error("positions: missing joints {0:?}")]
    MissingJoints(Vec<&'static str>),
    #[error("{0}")]
    Form(&'static str),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    height: Option<f32>,
    hips: Option<[f32; 3]>,
    hips_rotation: Option<[f32; 4]>,
    rotations: Option<BTreeMap<String, [f32; 4]>>,
    positions: Option<BTreeMap<String, [f32; 3]>>,
}

/// Parse a pose file's text.
pub fn parse(text: &str) -> Result<PoseFile, PoseFileError> {
    let raw: Raw = serde_json::from_str(text).map_err(|e| PoseFileError::Json(e.to_string()))?;
    let height = raw.height.unwrap_or(DEFAULT_HEIGHT);
    if !(height.is_finite() && height > 0.0) {
        return Err(PoseFileError::Height(height));
    }
    let skeleton = Skeleton::new(height);
    let rotations_form =
        raw.hips.is_some() || raw.hips_rotation.is_some() || raw.rotations.is_some();
    match (raw.positions, raw.hips) {
        (Some(_), _) if rotations_form => Err(PoseFileError::Form(
            "give either positions, or hips with rotations, not both",
        )),
        (Some(positions), _) => Ok(PoseFile {
            skeleton,
            pose: None,
            global: from_positions(&positions)?,
        }),
        (None, Some(hips)) => {
            let pose = from_rotations(hips, raw.hips_rotation, raw.rotations.unwrap_or_default())?;
            let global = skeleton.forward(&pose);
            Ok(PoseFile {
                skeleton,
                pose: Some(pose),
                global,
            })
        }
        (None, None) => Err(PoseFileError::Form(
            "missing 'hips' (rotations form) or 'positions' (positions form)",
        )),
    }
}

fn joint(field: &'static str, name: &str) -> Result<Joint, PoseFileError> {
    Joint::from_name(name).ok_or_else(|| PoseFileError::UnknownJoint {
        field,
        name: name.to_string(),
    })
}

fn quat(field: &'static str, joint: &str, q: [f32; 4]) -> Result<Quat, PoseFileError> {
    if !q.iter().all(|c| c.is_finite()) {
        return Err(PoseFileError::NonFinite {
            field,
            joint: joint.to_string(),
        });
    }
    let q = Quat::from_array(q);
    let n = q.length();
    if n < MIN_QUAT_NORM {
        return Err(PoseFileError::ZeroQuaternion {
            field,
            joint: joint.to_string(),
        });
    }
    Ok(q / n)
}

fn vec(field: &'static str, joint: &str, v: [f32; 3]) -> Result<Vec3, PoseFileError> {
    let v = Vec3::from_array(v);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PoseFileError::NonFinite {
            field,
            joint: joint.to_string(),
        })
    }
}

fn from_rotations(
    hips: [f32; 3],
    hips_rotation: Option<[f32; 4]>,
    rotations: BTreeMap<String, [f32; 4]>,
) -> Result<Pose, PoseFileError> {
    let mut pose = Pose::rest(vec("hips", "Hips", hips)?);
    if let Some(q) = hips_rotation {
        pose.rotations[Joint::Hips.index()] = quat("hips_rotation", "Hips", q)?;
    }
    for (name, q) in &rotations {
        let j = joint("rotations", name)?;
        if j == Joint::Hips && hips_rotation.is_some() {
            return Err(PoseFileError::Form(
                "the hips rotation is given twice (hips_rotation and rotations.Hips)",
            ));
        }
        pose.rotations[j.index()] = quat("rotations", name, *q)?;
    }
    Ok(pose)
}

fn from_positions(positions: &BTreeMap<String, [f32; 3]>) -> Result<GlobalPose, PoseFileError> {
    let mut g = GlobalPose::default();
    let mut sources = [JointSource::Derived; JOINT_COUNT];
    for (name, p) in positions {
        let j = joint("positions", name)?;
        g.positions[j.index()] = vec("positions", name, *p)?;
        sources[j.index()] = JointSource::Mapped(j.index());
    }
    let missing: Vec<&'static str> = Joint::ALL
        .into_iter()
        .filter(|&j| {
            sources[j.index()] == JointSource::Derived && !(j.is_end() || j == Joint::Spine1)
        })
        .map(Joint::name)
        .collect();
    if !missing.is_empty() {
        return Err(PoseFileError::MissingJoints(missing));
    }
    // Heading from the hip axis (left = +X at rest, so forward = left × up).
    let left = g.position(Joint::LeftUpLeg) - g.position(Joint::RightUpLeg);
    let fwd = left.cross(Vec3::Y);
    if fwd.x.abs() + fwd.z.abs() > 1e-6 {
        g.rotations[Joint::Hips.index()] = Quat::from_rotation_y(fwd.x.atan2(fwd.z));
    }
    let map = JointMap {
        convention: RigConvention::Canonical,
        sources,
    };
    map.derive_missing(&mut g);
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn rotations_form_runs_forward_kinematics() {
        let f = parse(
            r#"{"height": 1.8, "hips": [1, 0.9, 2], "hips_rotation": [0, 0.7071068, 0, 0.7071068],
                "rotations": {"LeftArm": [0, 0, -2, 2]}}"#,
        )
        .unwrap();
        let pose = f.pose.unwrap();
        assert_eq!(pose.hips, Vec3::new(1.0, 0.9, 2.0));
        // Non-unit [0,0,-2,2] is normalised: −90° about Z, so the left arm hangs down.
        let q = pose.rotations[Joint::LeftArm.index()];
        assert!((q.length() - 1.0).abs() < 1e-6);
        let arm = f.global.position(Joint::LeftForeArm) - f.global.position(Joint::LeftArm);
        assert!(arm.normalize().dot(Vec3::NEG_Y) > 0.999, "{arm}");
        // Hips turned 90° about Y: the hips face world +X.
        let fwd = f.global.rotations[0] * Vec3::Z;
        assert!((fwd - Vec3::X).length() < 1e-5);
        // Missing joints are identity.
        assert_eq!(pose.rotations[Joint::Spine.index()], Quat::IDENTITY);
        assert_eq!(f.skeleton.height, 1.8);
    }

    #[test]
    fn hips_in_rotations_map_is_the_hips_rotation() {
        let f =
            parse(r#"{"hips": [0, 1, 0], "rotations": {"Hips": [0, 0.7071068, 0, 0.7071068]}}"#)
                .unwrap();
        let yaw = Quat::from_rotation_y(FRAC_PI_2);
        assert!(f.pose.unwrap().rotations[0].angle_between(yaw) < 1e-4);
        let twice = parse(
            r#"{"hips": [0, 1, 0], "hips_rotation": [0,0,0,1], "rotations": {"Hips": [0,0,0,1]}}"#,
        );
        assert!(matches!(twice, Err(PoseFileError::Form(_))), "{twice:?}");
    }

    #[test]
    fn errors_name_the_joint_and_field() {
        let e =
            parse(r#"{"hips": [0, 1, 0], "rotations": {"LeftElbow": [0, 0, 0, 1]}}"#).unwrap_err();
        assert_eq!(
            e,
            PoseFileError::UnknownJoint {
                field: "rotations",
                name: "LeftElbow".into()
            }
        );
        assert!(e.to_string().contains("LeftElbow") && e.to_string().contains("rotations"));

        // JSON has no NaN literal; a number past f32 range parses to Inf.
        let e =
            parse(r#"{"hips": [0, 1, 0], "rotations": {"Neck": [0, 1e39, 0, 1]}}"#).unwrap_err();
        assert_eq!(
            e,
            PoseFileError::NonFinite {
                field: "rotations",
                joint: "Neck".into()
            },
            "{e}"
        );
        let e = parse(r#"{"hips": [0, 1e39, 0]}"#).unwrap_err();
        assert!(
            e.to_string().contains("hips") && e.to_string().contains("Hips"),
            "{e}"
        );

        let e =
            parse(r#"{"hips": [0, 1, 0], "rotations": {"RightLeg": [0, 0, 0, 0]}}"#).unwrap_err();
        assert!(
            e.to_string().contains("RightLeg") && e.to_string().contains("zero"),
            "{e}"
        );

        let e = parse(r#"{"positions": {"Hips": [0, 1, 0], "Tail": [0, 1, -1]}}"#).unwrap_err();
        assert!(
            e.to_string().contains("Tail") && e.to_string().contains("positions"),
            "{e}"
        );

        let e = parse(r#"{"positions": {"Hips": [0, 1, 0]}}"#).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("LeftFoot") && !msg.contains("HeadEnd"),
            "{msg}"
        );

        assert!(matches!(
            parse(r#"{"hips": [0, 1, 0], "positions": {}}"#),
            Err(PoseFileError::Form(_))
        ));
        assert!(matches!(
            parse(r#"{"height": 1.8}"#),
            Err(PoseFileError::Form(_))
        ));
        assert!(matches!(
            parse(r#"{"hips": [0, 1, 0], "height": -1}"#),
            Err(PoseFileError::Height(_))
        ));
        assert!(matches!(
            parse(r#"{"hips": [0, 1, 0], "scale": 2}"#),
            Err(PoseFileError::Json(_))
        ));
        assert!(matches!(
            parse(r#"{"hips": [0, 1]}"#),
            Err(PoseFileError::Json(_))
        ));
    }

    #[test]
    fn positions_form_derives_ends_and_heading() {
        // The rest pose turned to face world +X, written out as positions.
        let s = Skeleton::default();
        let mut pose = s.rest_pose();
        pose.rotations[0] = Quat::from_rotation_y(FRAC_PI_2);
        let g = s.forward(&pose);
        let mut map = serde_json::Map::new();
        for j in Joint::ALL {
            if j.is_end() || j == Joint::Spine1 {
                continue;
            }
            map.insert(j.name().into(), serde_json::json!(g.position(j).to_array()));
        }
        let text = serde_json::json!({ "positions": map }).to_string();
        let f = parse(&text).unwrap();
        assert!(f.pose.is_none());
        for j in [
            Joint::Spine1,
            Joint::HeadEnd,
            Joint::LeftHandEnd,
            Joint::RightToeBase,
        ] {
            let d = f.global.position(j).distance(g.position(j));
            assert!(d < 1e-3, "{j:?} derived {d} m off");
        }
        let root = crate::sensing::root::Root::from_pose(&f.global);
        assert!((root.yaw - FRAC_PI_2).abs() < 1e-4, "{}", root.yaw);
    }
}
