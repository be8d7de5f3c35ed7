//! `manifest.json`: the dataset's contract with the training package (docs/DATA.md "Files") —
//! format, ray pattern, labels, effectors, key joints, skeleton, tensor table, split summaries
//! and one entry per clip. Written last, so an interrupted run never looks complete.

use super::*;
use crate::scene::{LABEL_COUNT, Label};
use crate::sensing::rays::PATTERN;
use crate::skeleton::{CONTACT_SENSORS, Effector, Joint, KEY_JOINTS};

#[derive(Serialize)]
struct Manifest<'a> {
    format: &'static str,
    format_version: u32,
    layout_version: u32,
    fps: f32,
    seed: u64,
    ray_pattern: crate::sensing::rays::RayPatternParams,
    labels: Vec<&'static str>,
    effectors: Vec<&'static str>,
    key_joints: Vec<&'static str>,
    skeleton: SkeletonMeta,
    tensors: BTreeMap<&'static str, TensorMeta>,
    splits: &'a BTreeMap<&'static str, SplitSummary>,
    clips: &'a [ClipMeta],
}

#[derive(Serialize)]
struct SkeletonMeta {
    joints: Vec<&'static str>,
    parents: Vec<Option<&'static str>>,
    contact_sensors: Vec<(&'static str, &'static str, f32)>,
    sensor_reference_height: f32,
}

#[derive(Serialize)]
struct TensorMeta {
    dtype: &'static str,
    shape: Vec<&'static str>,
    doc: &'static str,
}

fn tensor_table() -> BTreeMap<&'static str, TensorMeta> {
    let t = |dtype, shape: &[&'static str], doc| TensorMeta {
        dtype,
        shape: shape.to_vec(),
        doc,
    };
    BTreeMap::from([
        (
            "ray_pos",
            t(
                "F32",
                &["N", "540", "3"],
                "E^pos: InterFaceRays hit points in the root frame; misses (10,10,10)",
            ),
        ),
        (
            "ray_label",
            t("U8", &["N", "540"], "E^label as label index (labels[])"),
        ),
        (
            "iiw",
            t(
                "F32",
                &["N", "540", "6"],
                "E^IIW, effector columns in effectors[] order",
            ),
        ),
        (
            "contact_body",
            t(
                "U8",
                &["N", "6"],
                "c^b: 1 when the effector touches something",
            ),
        ),
        (
            "contact_furniture",
            t(
                "U8",
                &["N", "6"],
                "c^f as label index; null when not in contact",
            ),
        ),
        (
            "key_pose",
            t(
                "F32",
                &["N", "15", "9"],
                "p^key: key joints (key_joints[]) position, up, forward in the root frame",
            ),
        ),
        (
            "prev_key_pose",
            t(
                "F32",
                &["N", "15", "9"],
                "p^key of the previous frame in this frame's root frame (first frame: itself)",
            ),
        ),
        (
            "root_vel_hist",
            t(
                "F32",
                &["N", "10", "3"],
                "(dx, dz, dyaw) of the last 10 root steps, oldest first, each in the previous root's frame; zeros before the clip",
            ),
        ),
        (
            "voxel",
            t(
                "F16",
                &["N", "2048"],
                "SAMP voxel baseline: 512 × (x, y, z, occupancy), root frame",
            ),
        ),
        (
            "cylinder",
            t(
                "F16",
                &["N", "2034"],
                "NSM cylinder baseline: 9 layers × 226 sphere occupancies",
            ),
        ),
        ("clip_id", t("U32", &["N"], "index into clips[]")),
        ("frame", t("U32", &["N"], "frame index within the clip")),
    ])
}

pub(super) fn write_manifest(
    cfg: &DatasetConfig,
    clips: &[ClipMeta],
    summary: &Summary,
) -> Result<(), DatasetError> {
    let m = Manifest {
        format: FORMAT,
        format_version: FORMAT_VERSION,
        layout_version: PATTERN.layout_version,
        fps: FPS,
        seed: cfg.seed,
        ray_pattern: PATTERN,
        labels: Label::ALL.iter().map(|l| l.name()).collect(),
        effectors: Effector::ALL.iter().map(|e| e.name()).collect(),
        key_joints: KEY_JOINTS.iter().map(|j| j.name()).collect(),
        skeleton: SkeletonMeta {
            joints: Joint::NAMES.to_vec(),
            parents: Joint::ALL
                .iter()
                .map(|j| j.parent().map(Joint::name))
                .collect(),
            contact_sensors: CONTACT_SENSORS
                .iter()
                .map(|s| (s.joint.name(), s.effector.name(), s.radius_1p83))
                .collect(),
            sensor_reference_height: crate::skeleton::SENSOR_REFERENCE_HEIGHT,
        },
        tensors: tensor_table(),
        splits: &summary.splits,
        clips,
    };
    debug_assert_eq!(m.labels.len(), LABEL_COUNT);
    let path = cfg.out.join("manifest.json");
    let tmp = cfg.out.join("manifest.json.tmp");
    let text = serde_json::to_string_pretty(&m).map_err(|e| DatasetError::Write {
        path: path.clone(),
        message: e.to_string(),
    })?;
    std::fs::write(&tmp, text).map_err(io(&tmp))?;
    std::fs::rename(&tmp, &path).map_err(io(&path))?;
    Ok(())
}
