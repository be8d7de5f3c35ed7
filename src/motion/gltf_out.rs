//! Skinned glTF 2.0 (GLB) of a canonical clip: what game engines and three.js import directly.
//!
//! One file holds:
//! - the 25 canonical joints as nodes (names [`Joint::NAMES`], rest TRS: translation the bone
//!   offset, rotation identity, the Hips standing at the skeleton's rest height), the same
//!   forward kinematics as [`Skeleton::forward`] (glTF 2.0 §3.5.3: `T · R · S` per node);
//! - a skin over them (glTF 2.0 §3.7.3) whose inverse bind matrices are those of that rest
//!   pose, and one mesh, `Character`, with a flat-shaded octahedron per bone (from a joint to
//!   each child; toes and head toward their end site), each vertex weighted 1 to the joint the
//!   bone leaves, so every bone moves rigidly with it;
//! - one animation, `retargeted`: a rotation channel per joint and a translation channel on
//!   the Hips, LINEAR, one key per frame at `i / fps` seconds (glTF 2.0 §3.11);
//! - the furniture as static mesh nodes, written as `scene::export` writes a scene (name,
//!   transform, `extras.label`), so the scene importer reads them back.
//!
//! glTF is metres, Y up, +Z forward (glTF 2.0 §3.4): the service's own frame, so nothing is
//! converted. Pure: returns bytes; the caller writes them (atomically).

use crate::scene::Mesh;
use crate::skeleton::{JOINT_COUNT, Joint, Pose, Skeleton};
use glam::{Affine3A, Quat, Vec3};
use serde_json::{Value, json};

// glTF 2.0 §5.1.3 (accessor component types) and §5.11.5 (buffer-view targets).
pub(super) const FLOAT: u32 = 5126;
const UNSIGNED_BYTE: u32 = 5121;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// An octahedron's half-width as a share of its bone's length, and its bounds (metres): thin
/// enough to read as a bone, thick enough to see at a character's scale.
const BONE_WIDTH_SHARE: f32 = 0.12;
const BONE_WIDTH_MIN: f32 = 0.008;
const BONE_WIDTH_MAX: f32 = 0.04;
/// Where along the bone its widest ring sits (Blender's octahedral bone display).
const BONE_RING_AT: f32 = 0.2;

/// Why a clip cannot be written as glTF. Frames are 0-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GltfWriteError {
    #[error("fps must be positive and finite, got {fps}")]
    Fps { fps: f32 },
    #[error("no frames: a glTF animation needs at least one key")]
    NoFrames,
    #[error("frame {frame}, joint {joint}: {field} is not finite")]
    NonFinite {
        frame: usize,
        joint: &'static str,
        /// `"position"` or `"rotation"` (a zero quaternion counts as non-finite).
        field: &'static str,
    },
    #[error("skeleton offset of joint {joint} is not finite")]
    Skeleton { joint: &'static str },
    #[error("furniture: {0}")]
    Furniture(String),
    #[error("{0}")]
    Container(String),
    /// The input file cannot carry the motion (`motion::gltf_rig`); names the node or image.
    #[error("{file}: {what}: {message}")]
    Input {
        file: String,
        what: String,
        message: String,
    },
}

/// A positive, finite rate and at least one frame: what every animation written needs.
pub(super) fn check_clip(fps: f32, frames: usize) -> Result<(), GltfWriteError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(GltfWriteError::Fps { fps });
    }
    if frames == 0 {
        return Err(GltfWriteError::NoFrames);
    }
    Ok(())
}

/// The clip as one GLB: `poses` of `skeleton` at `fps`, with `furniture` (the target scene's
/// meshes) as static nodes. See the module doc for the layout.
pub fn write_glb(
    skeleton: &Skeleton,
    fps: f32,
    poses: &[Pose],
    furniture: &[Mesh],
) -> Result<Vec<u8>, GltfWriteError> {
    check_clip(fps, poses.len())?;
    if let Some(j) = Joint::ALL
        .into_iter()
        .find(|j| !skeleton.offsets[j.index()].is_finite())
    {
        return Err(GltfWriteError::Skeleton { joint: j.name() });
    }
    let rotations = keyed_rotations(poses)?;
    let (mut doc, bin) = crate::scene::export::document(furniture)
        .map_err(|e| GltfWriteError::Furniture(e.to_string()))?;
    let mut w = Writer {
        bin,
        views: take_array(&mut doc, "bufferViews"),
        accessors: take_array(&mut doc, "accessors"),
    };
    let mut nodes = take_array(&mut doc, "nodes");
    let mut meshes = take_array(&mut doc, "meshes");
    let furniture_nodes = nodes.len();

    // Joint nodes, in canonical order (every parent precedes its children).
    let rest = skeleton.forward(&skeleton.rest_pose());
    let first = nodes.len();
    let node_of = |j: Joint| first + j.index();
    for j in Joint::ALL {
        let translation = match j.parent() {
            None => rest.positions[j.index()],
            Some(_) => skeleton.offsets[j.index()],
        };
        let mut node = json!({ "name": j.name(), "translation": translation.to_array() });
        let children: Vec<usize> = Joint::ALL
            .into_iter()
            .filter(|c| c.parent() == Some(j))
            .map(node_of)
            .collect();
        if !children.is_empty() {
            node["children"] = json!(children);
        }
        nodes.push(node);
    }

    // Inverse bind matrices: the rest pose's world transforms, inverted (glTF 2.0 §3.7.3.2).
    let bind: Vec<Affine3A> = Joint::ALL
        .iter()
        .map(|j| {
            Affine3A::from_rotation_translation(
                rest.rotations[j.index()],
                rest.positions[j.index()],
            )
        })
        .collect();
    let ibm: Vec<f32> = bind
        .iter()
        .flat_map(|b| glam::Mat4::from(b.inverse()).to_cols_array())
        .collect();
    let ibm_view = w.view(None, &f32_bytes(&ibm));
    let ibm_accessor = w.accessor(json!({
        "bufferView": ibm_view, "componentType": FLOAT, "count": JOINT_COUNT, "type": "MAT4",
    }));

    // The bone mesh, in bind (world) space, each vertex bound to one joint.
    let bones = bone_mesh(skeleton, &rest.positions);
    let (lo, hi) = bones
        .positions
        .iter()
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
    let pos_view = w.view(Some(ARRAY_BUFFER), &vec3_bytes(&bones.positions));
    let pos = w.accessor(json!({
        "bufferView": pos_view, "componentType": FLOAT, "count": bones.positions.len(),
        "type": "VEC3", "min": lo.to_array(), "max": hi.to_array(),
    }));
    let normal_view = w.view(Some(ARRAY_BUFFER), &vec3_bytes(&bones.normals));
    let normal = w.accessor(json!({
        "bufferView": normal_view, "componentType": FLOAT, "count": bones.normals.len(),
        "type": "VEC3",
    }));
    let joints: Vec<u8> = bones.joints.iter().flat_map(|&j| [j, 0, 0, 0]).collect();
    let joints_view = w.view(Some(ARRAY_BUFFER), &joints);
    let joints_accessor = w.accessor(json!({
        "bufferView": joints_view, "componentType": UNSIGNED_BYTE, "count": bones.joints.len(),
        "type": "VEC4",
    }));
    let weights: Vec<f32> = bones
        .joints
        .iter()
        .flat_map(|_| [1.0, 0.0, 0.0, 0.0])
        .collect();
    let weights_view = w.view(Some(ARRAY_BUFFER), &f32_bytes(&weights));
    let weights_accessor = w.accessor(json!({
        "bufferView": weights_view, "componentType": FLOAT, "count": bones.joints.len(),
        "type": "VEC4",
    }));
    let indices: Vec<u8> = (0..bones.positions.len() as u32)
        .flat_map(u32::to_le_bytes)
        .collect();
    let index_view = w.view(Some(ELEMENT_ARRAY_BUFFER), &indices);
    let index_accessor = w.accessor(json!({
        "bufferView": index_view, "componentType": UNSIGNED_INT,
        "count": bones.positions.len(), "type": "SCALAR",
    }));
    let character_mesh = meshes.len();
    meshes.push(json!({
        "name": "Character",
        "primitives": [{
            "attributes": {
                "POSITION": pos, "NORMAL": normal,
                "JOINTS_0": joints_accessor, "WEIGHTS_0": weights_accessor,
            },
            "indices": index_accessor,
            "mode": 4,
        }],
    }));
    let character_node = nodes.len();
    // A skinned mesh node is a scene root without a transform of its own: glTF 2.0 §3.7.3.1
    // says its transform is ignored, and validators warn otherwise.
    nodes.push(json!({ "name": "Character", "mesh": character_mesh, "skin": 0 }));

    // The animation: one shared time input, one output per channel.
    let times: Vec<f32> = (0..poses.len()).map(|i| i as f32 / fps).collect();
    let times_view = w.view(None, &f32_bytes(&times));
    let input = w.accessor(json!({
        "bufferView": times_view, "componentType": FLOAT, "count": times.len(),
        "type": "SCALAR", "min": [times[0]], "max": [times[times.len() - 1]],
    }));
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let hips: Vec<Vec3> = poses.iter().map(|p| p.hips).collect();
    let hips_view = w.view(None, &vec3_bytes(&hips));
    let hips_out = w.accessor(json!({
        "bufferView": hips_view, "componentType": FLOAT, "count": hips.len(), "type": "VEC3",
    }));
    samplers.push(json!({ "input": input, "output": hips_out, "interpolation": "LINEAR" }));
    channels.push(json!({
        "sampler": 0, "target": { "node": node_of(Joint::Hips), "path": "translation" },
    }));
    for j in Joint::ALL {
        let values: Vec<f32> = rotations[j.index()]
            .iter()
            .flat_map(|q| q.to_array())
            .collect();
        let view = w.view(None, &f32_bytes(&values));
        let out = w.accessor(json!({
            "bufferView": view, "componentType": FLOAT, "count": poses.len(), "type": "VEC4",
        }));
        channels.push(json!({
            "sampler": samplers.len(), "target": { "node": node_of(j), "path": "rotation" },
        }));
        samplers.push(json!({ "input": input, "output": out, "interpolation": "LINEAR" }));
    }

    let mut roots: Vec<usize> = (0..furniture_nodes).collect();
    roots.extend([node_of(Joint::Hips), character_node]);
    doc["scenes"] = json!([{ "name": "retargeted", "nodes": roots }]);
    doc["nodes"] = json!(nodes);
    doc["meshes"] = json!(meshes);
    doc["skins"] = json!([{
        "name": "canonical",
        "joints": Joint::ALL.map(node_of),
        "inverseBindMatrices": ibm_accessor,
        "skeleton": node_of(Joint::Hips),
    }]);
    doc["animations"] =
        json!([{ "name": "retargeted", "samplers": samplers, "channels": channels }]);
    doc["extras"] = json!({ "fps": fps, "height": skeleton.height });
    doc["accessors"] = json!(w.accessors);
    doc["bufferViews"] = json!(w.views);
    doc["buffers"] = json!([{ "byteLength": w.bin.len() }]);
    let json = serde_json::to_vec(&doc).map_err(|e| GltfWriteError::Container(e.to_string()))?;
    crate::scene::export::glb_container(&json, &w.bin)
        .map_err(|e| GltfWriteError::Container(e.to_string()))
}

/// Per joint, its local rotation in every frame, normalised and kept in one hemisphere from
/// frame to frame, so LINEAR interpolation (a slerp, glTF 2.0 §3.11.2) takes the short way.
fn keyed_rotations(poses: &[Pose]) -> Result<Vec<Vec<Quat>>, GltfWriteError> {
    let mut out: Vec<Vec<Quat>> = (0..JOINT_COUNT)
        .map(|_| Vec::with_capacity(poses.len()))
        .collect();
    for (frame, pose) in poses.iter().enumerate() {
        if !pose.hips.is_finite() {
            return Err(GltfWriteError::NonFinite {
                frame,
                joint: Joint::Hips.name(),
                field: "position",
            });
        }
        for j in Joint::ALL {
            let q = pose.rotations[j.index()];
            if !(q.is_finite() && q.length_squared() > 1e-12) {
                return Err(GltfWriteError::NonFinite {
                    frame,
                    joint: j.name(),
                    field: "rotation",
                });
            }
            let mut q = q.normalize();
            let keys = &mut out[j.index()];
            if keys.last().is_some_and(|p: &Quat| p.dot(q) < 0.0) {
                q = -q;
            }
            keys.push(q);
        }
    }
    Ok(out)
}

/// The flat-shaded bone octahedra, as an unindexed triangle list.
struct Bones {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    /// The joint (skin index) each vertex moves with.
    joints: Vec<u8>,
}

fn bone_mesh(skeleton: &Skeleton, rest: &[Vec3; JOINT_COUNT]) -> Bones {
    let mut b = Bones {
        positions: Vec::new(),
        normals: Vec::new(),
        joints: Vec::new(),
    };
    for j in Joint::ALL {
        let from = rest[j.index()];
        let children: Vec<Vec3> = Joint::ALL
            .into_iter()
            .filter(|c| c.parent() == Some(j))
            .map(|c| rest[c.index()])
            .collect();
        // Ends get a bone toward where their end site would be: toes forward, the others on
        // along their own bone (as `bvh::write_canonical` places End Sites).
        let ends: Vec<Vec3> = if children.is_empty() {
            let o = skeleton.offsets[j.index()];
            let tip = match j {
                Joint::LeftToeBase | Joint::RightToeBase => Vec3::Z * 0.5 * o.length(),
                _ => o * 0.5,
            };
            vec![from + tip]
        } else {
            children
        };
        for to in ends {
            octahedron(&mut b, from, to, j.index() as u8);
        }
    }
    b
}

fn octahedron(b: &mut Bones, from: Vec3, to: Vec3, joint: u8) {
    let axis = to - from;
    let length = axis.length();
    if length < 1e-4 {
        return;
    }
    let dir = axis / length;
    let (u, v) = dir.any_orthonormal_pair();
    let width = (BONE_WIDTH_SHARE * length).clamp(BONE_WIDTH_MIN, BONE_WIDTH_MAX);
    let ring_centre = from + axis * BONE_RING_AT;
    let ring = [u, v, -u, -v].map(|d| ring_centre + d * width);
    for k in 0..4 {
        let (r0, r1) = (ring[k], ring[(k + 1) % 4]);
        // Counter-clockwise seen from outside (glTF 2.0 §3.7.2.1 front faces).
        for tri in [[from, r1, r0], [to, r0, r1]] {
            let n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalize_or_zero();
            for p in tri {
                b.positions.push(p);
                b.normals.push(n);
                b.joints.push(joint);
            }
        }
    }
}

/// The buffer, views and accessors being appended to.
pub(super) struct Writer {
    pub(super) bin: Vec<u8>,
    pub(super) views: Vec<Value>,
    pub(super) accessors: Vec<Value>,
}

impl Writer {
    /// Append a buffer view holding `bytes`, 4-aligned (glTF 2.0 §3.6.2.4: every accessor
    /// here has 4-byte components or 4-byte elements).
    pub(super) fn view(&mut self, target: Option<u32>, bytes: &[u8]) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let mut view = json!({
            "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len(),
        });
        if let Some(t) = target {
            view["target"] = json!(t);
        }
        self.bin.extend_from_slice(bytes);
        self.views.push(view);
        self.views.len() - 1
    }

    pub(super) fn accessor(&mut self, a: Value) -> usize {
        self.accessors.push(a);
        self.accessors.len() - 1
    }
}

pub(super) fn take_array(doc: &mut Value, key: &str) -> Vec<Value> {
    match doc.get_mut(key).map(Value::take) {
        Some(Value::Array(a)) => a,
        _ => Vec::new(),
    }
}

pub(super) fn f32_bytes(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

pub(super) fn vec3_bytes(values: &[Vec3]) -> Vec<u8> {
    values
        .iter()
        .flat_map(|v| v.to_array())
        .flat_map(f32::to_le_bytes)
        .collect()
}
