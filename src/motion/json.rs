//! The JSON clip format: canonical local poses, one object per frame.
//!
//! ```json
//! {
//!   "fps": 30,
//!   "height": 1.8,
//!   "joints": ["Hips", "Spine", "Spine1", …, "RightToeBase"],
//!   "frames": [
//!     { "hips": [0.0, 0.95, 0.0], "rotations": [[0, 0, 0, 1], …] }
//!   ]
//! }
//! ```
//!
//! - Units are metres and seconds; the world is Y up, right-handed, the rest pose a T-pose
//!   facing +Z with the character's left on +X (as everywhere in the service).
//! - `fps` (> 0) is frames per second. `height` (> 0, default 1.8) is the canonical skeleton's
//!   height; bone lengths are the canonical ones scaled to it (`Skeleton::new(height)`).
//! - `joints` lists the 25 canonical joint names, each exactly once; it gives the order of
//!   every frame's `rotations` (the writer uses canonical order).
//! - Per frame, `hips` is the pelvis' world position; `rotations` holds one quaternion
//!   `[x, y, z, w]` per joint of `joints`: the hips' world rotation, every other joint's
//!   rotation relative to its parent (as `skeleton::Pose`). Non-unit quaternions are
//!   normalised; zero ones are errors.
//! - No other fields are allowed. Errors name the field, frame (0-based) and joint.
//!
//! The writer prints the shortest decimal that reads back to the same `f32`, so a written
//! clip reads back bit-exactly.

use super::clip::CanonicalClip;
use crate::skeleton::{DEFAULT_HEIGHT, JOINT_COUNT, Joint, Pose, Skeleton};
use glam::{Quat, Vec3};
use serde_json::{Map, Value};
use std::io::{self, Write};

/// Quaternions shorter than this are rejected as zero rather than normalised.
const MIN_QUAT_NORM: f32 = 1e-6;

/// What is wrong with a JSON clip.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JsonClipError {
    #[error("not valid JSON: {0}")]
    Syntax(String),
    #[error("`{field}`: {problem}")]
    Field { field: String, problem: String },
    #[error("frame {frame}: `{field}`: {problem}")]
    Frame {
        frame: usize,
        field: String,
        problem: String,
    },
    #[error("frame {frame}, joint {joint}: `rotations`: {problem}")]
    Rotation {
        frame: usize,
        joint: &'static str,
        problem: String,
    },
}

fn field(field: &str, problem: impl Into<String>) -> JsonClipError {
    JsonClipError::Field {
        field: field.to_string(),
        problem: problem.into(),
    }
}

/// Check an object's keys against the allowed ones.
fn keys(obj: &Map<String, Value>, allowed: &[&str]) -> Result<(), String> {
    match obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(format!(
            "unknown field `{k}` (allowed: {})",
            allowed.join(", ")
        )),
        None => Ok(()),
    }
}

/// A JSON number as a finite f32.
fn number(v: &Value) -> Result<f32, String> {
    let x = v
        .as_f64()
        .ok_or_else(|| format!("expected a number, found {}", kind(v)))?;
    let x = x as f32;
    if x.is_finite() {
        Ok(x)
    } else {
        Err("number out of f32 range".into())
    }
}

fn numbers<const N: usize>(v: &Value) -> Result<[f32; N], String> {
    let a = v
        .as_array()
        .ok_or_else(|| format!("expected an array of {N} numbers, found {}", kind(v)))?;
    if a.len() != N {
        return Err(format!("expected {N} numbers, found {}", a.len()));
    }
    let mut out = [0.0; N];
    for (i, (o, x)) in out.iter_mut().zip(a).enumerate() {
        *o = number(x).map_err(|e| format!("[{i}]: {e}"))?;
    }
    Ok(out)
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Read a JSON clip.
pub fn read(text: &str) -> Result<CanonicalClip, JsonClipError> {
    let v: Value = serde_json::from_str(text).map_err(|e| JsonClipError::Syntax(e.to_string()))?;
    let obj = v
        .as_object()
        .ok_or_else(|| JsonClipError::Syntax(format!("expected an object, found {}", kind(&v))))?;
    keys(obj, &["fps", "height", "joints", "frames"]).map_err(|e| field("clip", e))?;

    let fps = obj
        .get("fps")
        .ok_or_else(|| field("fps", "missing"))
        .and_then(|v| number(v).map_err(|e| field("fps", e)))?;
    if fps <= 0.0 {
        return Err(field("fps", format!("must be positive, got {fps}")));
    }
    let height = match obj.get("height") {
        None => DEFAULT_HEIGHT,
        Some(v) => number(v).map_err(|e| field("height", e))?,
    };
    if height <= 0.0 {
        return Err(field(
            "height",
            format!("must be positive metres, got {height}"),
        ));
    }

    // joints: the order of every frame's rotations.
    let names = obj
        .get("joints")
        .ok_or_else(|| field("joints", "missing"))?
        .as_array()
        .ok_or_else(|| {
            field(
                "joints",
                "expected an array of the 25 canonical joint names",
            )
        })?;
    if names.len() != JOINT_COUNT {
        return Err(field(
            "joints",
            format!("expected {JOINT_COUNT} names, found {}", names.len()),
        ));
    }
    let mut order = [Joint::Hips; JOINT_COUNT];
    let mut seen = [false; JOINT_COUNT];
    for (i, n) in names.iter().enumerate() {
        let at = format!("joints[{i}]");
        let s = n
            .as_str()
            .ok_or_else(|| field(&at, format!("expected a joint name, found {}", kind(n))))?;
        let j = Joint::from_name(s).ok_or_else(|| {
            field(
                &at,
                format!(
                    "unknown joint `{s}` (expected a canonical name such as Hips, LeftForeArm)"
                ),
            )
        })?;
        if std::mem::replace(&mut seen[j.index()], true) {
            return Err(field(&at, format!("joint `{s}` listed twice")));
        }
        order[i] = j;
    }

    let frames = obj
        .get("frames")
        .ok_or_else(|| field("frames", "missing"))?
        .as_array()
        .ok_or_else(|| field("frames", "expected an array of frame objects"))?;
    let mut poses = Vec::with_capacity(frames.len());
    for (f, fv) in frames.iter().enumerate() {
        let ferr = |fld: &str, problem: String| JsonClipError::Frame {
            frame: f,
            field: fld.to_string(),
            problem,
        };
        let fo = fv
            .as_object()
            .ok_or_else(|| ferr("frames", format!("expected an object, found {}", kind(fv))))?;
        keys(fo, &["hips", "rotations"]).map_err(|e| ferr("frames", e))?;
        let hips = fo
            .get("hips")
            .ok_or_else(|| ferr("hips", "missing".into()))
            .and_then(|v| numbers::<3>(v).map_err(|e| ferr("hips", e)))?;
        let rots = fo
            .get("rotations")
            .ok_or_else(|| ferr("rotations", "missing".into()))?
            .as_array()
            .ok_or_else(|| ferr("rotations", "expected an array of quaternions".into()))?;
        if rots.len() != JOINT_COUNT {
            return Err(ferr(
                "rotations",
                format!("expected {JOINT_COUNT} quaternions, found {}", rots.len()),
            ));
        }
        let mut pose = Pose::rest(Vec3::from_array(hips));
        for (j, q) in order.iter().zip(rots) {
            let rerr = |problem: String| JsonClipError::Rotation {
                frame: f,
                joint: j.name(),
                problem,
            };
            let q = Quat::from_array(numbers::<4>(q).map_err(rerr)?);
            let n = q.length();
            if !(n >= MIN_QUAT_NORM && n.is_finite()) {
                return Err(rerr("zero quaternion".into()));
            }
            pose.rotations[j.index()] = q / n;
        }
        poses.push(pose);
    }
    Ok(CanonicalClip {
        fps,
        skeleton: Skeleton::new(height),
        poses,
    })
}

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// Write a JSON clip of canonical poses (joints in canonical order, one frame per line).
/// Non-finite numbers are `InvalidInput` errors naming the frame.
pub fn write<W: Write>(skeleton: &Skeleton, fps: f32, poses: &[Pose], w: W) -> io::Result<()> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(invalid(format!(
            "fps must be positive and finite, got {fps}"
        )));
    }
    if !(skeleton.height.is_finite() && skeleton.height > 0.0) {
        return Err(invalid(format!(
            "height must be positive and finite, got {}",
            skeleton.height
        )));
    }
    let mut w = io::BufWriter::new(w);
    write!(
        w,
        "{{\"fps\": {fps}, \"height\": {}, \"joints\": [",
        skeleton.height
    )?;
    for (i, n) in Joint::NAMES.iter().enumerate() {
        let sep = if i == 0 { "" } else { ", " };
        write!(w, "{sep}\"{n}\"")?;
    }
    write!(w, "],\n\"frames\": [")?;
    for (f, pose) in poses.iter().enumerate() {
        let finite = pose.hips.is_finite() && pose.rotations.iter().all(|q| q.is_finite());
        if !finite {
            return Err(invalid(format!("frame {f}: non-finite hips or rotation")));
        }
        let sep = if f == 0 { "" } else { "," };
        let h = pose.hips;
        write!(
            w,
            "{sep}\n{{\"hips\": [{}, {}, {}], \"rotations\": [",
            h.x, h.y, h.z
        )?;
        for (i, q) in pose.rotations.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            write!(w, "{sep}[{}, {}, {}, {}]", q.x, q.y, q.z, q.w)?;
        }
        write!(w, "]}}")?;
    }
    writeln!(w, "\n]}}")?;
    w.flush()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(crate::motion::proptest_cases(2048)))]
        /// The reader answers every mutation of a valid clip with a clip or an error, never a
        /// panic; what it accepts holds finite hips and unit rotations.
        #[test]
        fn reader_never_panics_on_mutated_clips(
            edits in prop::collection::vec((any::<prop::sample::Index>(), prop::sample::select(
                vec!["", "0", "-", "1e39", "NaN", "[", "]", "{", "}", ",", "\"", "null", "9999999999"],
            )), 1..4),
        ) {
            let (s, poses) = sample();
            let mut buf = Vec::new();
            write(&s, 30.0, &poses, &mut buf).unwrap();
            let mut text = String::from_utf8(buf).unwrap();
            for (at, with) in edits {
                let i = at.index(text.len());
                if text.is_char_boundary(i) && text.is_char_boundary(i + 1) {
                    text.replace_range(i..i + 1, with);
                }
            }
            if let Ok(c) = read(&text) {
                for p in &c.poses {
                    prop_assert!(p.hips.is_finite());
                    prop_assert!(p.rotations.iter().all(|q| q.is_normalized()));
                }
            }
        }
    }

    fn sample() -> (Skeleton, Vec<Pose>) {
        let s = Skeleton::new(1.7);
        let mut a = s.rest_pose();
        a.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(-0.7);
        a.rotations[Joint::Hips.index()] = Quat::from_rotation_y(1.1);
        let mut b = a;
        b.hips += Vec3::new(0.1, -0.02, 0.3);
        b.rotations[Joint::RightLeg.index()] =
            Quat::from_euler(glam::EulerRot::XYZ, 0.3, 0.1, -0.2);
        (s, vec![a, b])
    }

    fn written(s: &Skeleton, poses: &[Pose]) -> String {
        let mut buf = Vec::new();
        write(s, 30.0, poses, &mut buf).unwrap();
        String::from_utf8(buf).unwrap()
    }

    #[test]
    fn json_round_trip_is_exact() {
        let (s, poses) = sample();
        let text = written(&s, &poses);
        let c = read(&text).unwrap();
        assert_eq!(c.fps, 30.0);
        assert_eq!(c.skeleton, s);
        assert_eq!(c.poses, poses);
        // Also valid JSON for other tools.
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["joints"].as_array().unwrap().len(), JOINT_COUNT);
        assert_eq!(
            v["frames"][1]["rotations"].as_array().unwrap().len(),
            JOINT_COUNT
        );
    }

    #[test]
    fn json_joint_order_follows_joints_field() {
        let (s, poses) = sample();
        let mut v: Value = serde_json::from_str(&written(&s, &poses)).unwrap();
        // Swap the names and the rotation columns of LeftArm and Hips: same clip.
        let (a, b) = (Joint::Hips.index(), Joint::LeftArm.index());
        v["joints"].as_array_mut().unwrap().swap(a, b);
        for fr in v["frames"].as_array_mut().unwrap() {
            fr["rotations"].as_array_mut().unwrap().swap(a, b);
        }
        assert_eq!(read(&v.to_string()).unwrap().poses, poses);
    }

    #[test]
    fn json_errors_name_frame_joint_field() {
        let (s, poses) = sample();
        let good: Value = serde_json::from_str(&written(&s, &poses)).unwrap();
        let bad = |edit: &dyn Fn(&mut Value)| {
            let mut v = good.clone();
            edit(&mut v);
            read(&v.to_string()).unwrap_err()
        };
        let e = bad(&|v| v["frames"][1]["rotations"][9] = serde_json::json!([0, 0, 0, 0]));
        assert_eq!(
            e,
            JsonClipError::Rotation {
                frame: 1,
                joint: "LeftForeArm",
                problem: "zero quaternion".into()
            }
        );
        let e = bad(&|v| v["frames"][0]["rotations"][3] = serde_json::json!([0, 0, 1]));
        assert!(e.to_string().contains("frame 0, joint Spine2"), "{e}");
        let e = bad(&|v| v["frames"][1]["hips"][2] = serde_json::json!(1e300));
        assert!(
            matches!(&e, JsonClipError::Frame { frame: 1, field, .. } if field == "hips"),
            "{e}"
        );
        assert!(e.to_string().contains("[2]"), "{e}");
        let e = bad(&|v| v["frames"][0]["hips"] = serde_json::json!("up"));
        assert!(e.to_string().starts_with("frame 0: `hips`"), "{e}");
        let e = bad(&|v| {
            v["frames"][1]["rotations"].as_array_mut().unwrap().pop();
        });
        assert!(
            e.to_string().contains("expected 25 quaternions, found 24"),
            "{e}"
        );
        let e = bad(&|v| v["frames"][0]["speed"] = serde_json::json!(1));
        assert!(e.to_string().contains("unknown field `speed`"), "{e}");
        let e = bad(&|v| v["joints"][4] = serde_json::json!("Neck1"));
        assert!(
            e.to_string().contains("joints[4]") && e.to_string().contains("Neck1"),
            "{e}"
        );
        let e = bad(&|v| v["joints"][4] = serde_json::json!("Hips"));
        assert!(e.to_string().contains("listed twice"), "{e}");
        let e = bad(&|v| v["fps"] = serde_json::json!(0));
        assert!(e.to_string().starts_with("`fps`"), "{e}");
        let e = bad(&|v| v["height"] = serde_json::json!(-1.8));
        assert!(e.to_string().starts_with("`height`"), "{e}");
        let e = bad(&|v| {
            v.as_object_mut().unwrap().remove("frames");
        });
        assert_eq!(e, field("frames", "missing"));
        assert!(matches!(
            read("{\"fps\": 30,"),
            Err(JsonClipError::Syntax(_))
        ));
        assert!(matches!(read("[1, 2]"), Err(JsonClipError::Syntax(_))));
    }

    #[test]
    fn json_height_defaults_and_rotations_normalised() {
        let text = format!(
            "{{\"fps\": 24, \"joints\": {}, \"frames\": [{{\"hips\": [0, 1, 0], \"rotations\": [{}]}}]}}",
            serde_json::to_string(&Joint::NAMES).unwrap(),
            vec!["[0, 0, 0, 2]"; JOINT_COUNT].join(", ")
        );
        let c = read(&text).unwrap();
        assert_eq!(c.skeleton.height, DEFAULT_HEIGHT);
        assert_eq!(c.poses[0].rotations[7], Quat::IDENTITY);
    }

    #[test]
    fn json_writer_rejects_non_finite() {
        let (s, mut poses) = sample();
        poses[1].hips.x = f32::NAN;
        let e = write(&s, 30.0, &poses, Vec::new()).unwrap_err();
        assert!(e.to_string().contains("frame 1"), "{e}");
        assert!(write(&s, 0.0, &poses[..1], Vec::new()).is_err());
    }
}
