//! Retargeted motion on a skinned glTF input's own character ([`GltfRig`]): the answer GLB
//! holds the file's own nodes, meshes, skins, materials, textures and images, its animations
//! dropped, and one new animation, `retargeted`, that plays the motion on the file's own joint
//! nodes, with the target furniture as static mesh nodes as [`super::gltf_out`] adds them
//! (docs/FORMATS.md "Results").
//!
//! - **Poses.** [`RigPoser`] puts each canonical pose on the file's rig, as the gRPC path
//!   answers a client's skeleton: a mapped joint gets the retargeted rotation with its rest
//!   correction undone, an unmapped one (fingers, twist bones) keeps its local transform from
//!   the input frame with the same index (clamped to the last, as [`super::rig`] does for a
//!   BVH), bones keep the file's lengths, and the Hips land on the retargeted Hips.
//! - **Nodes.** Each joint node's local translation and rotation are solved against its
//!   parent node's world transform as the written channels evaluate it (glTF 2.0 §3.5.3), so a
//!   scaled or turned `Armature` above the joints stays as it is; scales keep their rest
//!   values. A joint given as a `matrix` is rewritten as TRS (§3.5.3: animated nodes have no
//!   matrix).
//! - **Channels.** LINEAR, one key per frame at `i / fps` s (§3.11): a rotation per joint and a
//!   translation on every joint whose local translation moves (at least the Hips and the roots).
//! - **Kept.** The character: the joints, the skinned mesh nodes, every node above them and
//!   every node below a joint. Other nodes (the source's furniture, cameras, lights) leave the
//!   scene. The file's buffers become the one GLB buffer.
//!
//! Pure: returns bytes; the caller writes them (atomically).

use super::clip::MotionClip;
use super::gltf_in::RigNodes;
use super::gltf_out::{FLOAT, GltfWriteError, Writer, f32_bytes, take_array, vec3_bytes};
use super::rig_pose::{RigPose, RigPoser};
use crate::scene::Mesh;
use crate::skeleton::{GlobalPose, Joint, JointMap, JointSource};
use glam::{Affine3A, Quat, Vec3};
use serde_json::{Value, json};

/// A skinned glTF file's character, read once, to write retargeted motion onto.
#[derive(Clone, Debug)]
pub struct GltfRig {
    file: String,
    /// The file's glTF JSON, as it came.
    json: Value,
    nodes: RigNodes,
    /// The input's frames (world transform per clip joint), for the unmapped joints.
    frames: Vec<Vec<(Vec3, Quat)>>,
    /// Whether each clip joint carries a translation channel whatever it does.
    always_moves: Vec<bool>,
    poser: RigPoser,
}

impl GltfRig {
    /// The character of `bytes` (a `.glb` or `.gltf` named `file` in errors), whose clip and
    /// nodes [`super::gltf_in::read_rig`] read, mapped by `map` (from
    /// [`MotionClip::joint_map`]).
    pub fn new(
        file: &str,
        bytes: &[u8],
        clip: &MotionClip,
        nodes: RigNodes,
        map: &JointMap,
    ) -> Result<GltfRig, GltfWriteError> {
        let bad = |what: &str, message: String| GltfWriteError::Input {
            file: file.to_string(),
            what: what.to_string(),
            message,
        };
        let poser = RigPoser::new(clip, map, &clip.rest_correction(map))
            .map_err(|e| bad("skeleton", e.to_string()))?;
        let json = raw_json(bytes).map_err(|m| bad("glTF JSON", m))?;
        if nodes.joints.len() != clip.parents.len() {
            return Err(bad(
                "skeleton",
                format!(
                    "{} joint nodes for {} joints",
                    nodes.joints.len(),
                    clip.parents.len()
                ),
            ));
        }
        let hips = match map.sources[Joint::Hips.index()] {
            JointSource::Mapped(i) => Some(i),
            _ => None,
        };
        let always_moves = (0..clip.parents.len())
            .map(|k| clip.parents[k].is_none() || Some(k) == hips)
            .collect();
        let frames = if clip.frames.is_empty() {
            vec![clip.bind.clone()]
        } else {
            clip.frames.clone()
        };
        Ok(GltfRig {
            file: file.to_string(),
            json,
            nodes,
            frames,
            always_moves,
            poser,
        })
    }

    fn bad(&self, what: String, message: String) -> GltfWriteError {
        GltfWriteError::Input {
            file: self.file.clone(),
            what,
            message,
        }
    }

    /// The file with `poses` (retargeted canonical world poses, one per output frame) at
    /// `fps` as its one animation and `furniture` as static nodes. See the module doc.
    pub fn write_glb(
        &self,
        poses: &[GlobalPose],
        fps: f32,
        furniture: &[Mesh],
    ) -> Result<Vec<u8>, GltfWriteError> {
        super::gltf_out::check_clip(fps, poses.len())?;
        check_poses(poses)?;
        let mut doc = self.json.clone();
        self.check_images(&doc)?;
        if let Some(o) = doc.as_object_mut() {
            o.remove("animations");
        }
        let mut w = Writer {
            bin: Vec::new(),
            views: take_array(&mut doc, "bufferViews"),
            accessors: take_array(&mut doc, "accessors"),
        };
        self.merge_buffers(&mut w)?;
        let mut nodes = take_array(&mut doc, "nodes");
        if nodes.len() != self.nodes.parents.len() {
            return Err(self.bad(
                "nodes".into(),
                "the JSON does not list the nodes that were read".into(),
            ));
        }
        let mut meshes = take_array(&mut doc, "meshes");
        let keep = self.character(&nodes);
        for node in &mut nodes {
            drop_children(node, &keep);
        }
        let mut roots: Vec<usize> = (0..nodes.len())
            .filter(|&i| keep[i] && self.nodes.parents[i].is_none())
            .collect();
        roots.extend(append_furniture(
            &mut w,
            &mut nodes,
            &mut meshes,
            furniture,
        )?);
        let animation = self.animation(&mut w, &mut nodes, poses, fps)?;

        let scene_name = doc["scenes"]
            .get(doc["scene"].as_u64().unwrap_or(0) as usize)
            .and_then(|s| s.get("name"))
            .cloned()
            .unwrap_or_else(|| json!("retargeted"));
        doc["scenes"] = json!([{ "name": scene_name, "nodes": roots }]);
        doc["scene"] = json!(0);
        doc["nodes"] = json!(nodes);
        if !meshes.is_empty() {
            doc["meshes"] = json!(meshes);
        }
        doc["animations"] = json!([animation]);
        doc["accessors"] = json!(w.accessors);
        doc["bufferViews"] = json!(w.views);
        doc["buffers"] = json!([{ "byteLength": w.bin.len() }]);
        let json =
            serde_json::to_vec(&doc).map_err(|e| GltfWriteError::Container(e.to_string()))?;
        crate::scene::export::glb_container(&json, &w.bin)
            .map_err(|e| GltfWriteError::Container(e.to_string()))
    }

    /// Images must travel inside the GLB: an image file beside the input is not in the answer.
    fn check_images(&self, doc: &Value) -> Result<(), GltfWriteError> {
        let images = doc.get("images").and_then(Value::as_array);
        for (i, image) in images.into_iter().flatten().enumerate() {
            let Some(uri) = image.get("uri").and_then(Value::as_str) else {
                continue;
            };
            if !uri.starts_with("data:") {
                let what = match image.get("name").and_then(Value::as_str) {
                    Some(n) => format!("image {i} '{n}'"),
                    None => format!("image {i}"),
                };
                return Err(self.bad(
                    what,
                    format!(
                        "its texture is the file '{uri}', which is not in the input; embed it \
                         (GLB, or a data: URI), or ask for the canonical skeleton (rig canonical)"
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Every buffer of the file into the one GLB buffer, each 4-aligned (no accessor's
    /// component is wider, glTF 2.0 §3.6.2.4), its views pointed there.
    fn merge_buffers(&self, w: &mut Writer) -> Result<(), GltfWriteError> {
        let mut base = Vec::with_capacity(self.nodes.buffers.len());
        for b in &self.nodes.buffers {
            align4(&mut w.bin);
            base.push(w.bin.len());
            w.bin.extend_from_slice(b);
        }
        for (i, view) in w.views.iter_mut().enumerate() {
            let b = view.get("buffer").and_then(Value::as_u64).unwrap_or(0) as usize;
            let Some(&at) = base.get(b) else {
                return Err(GltfWriteError::Input {
                    file: self.file.clone(),
                    what: format!("buffer view {i}"),
                    message: format!("buffer {b} is not in the file"),
                });
            };
            let offset = view.get("byteOffset").and_then(Value::as_u64).unwrap_or(0) as usize;
            view["buffer"] = json!(0);
            view["byteOffset"] = json!(at + offset);
        }
        Ok(())
    }

    /// Which nodes are the character: the joints of every skin and the nodes with a skin,
    /// everything above them, everything below a joint.
    fn character(&self, nodes: &[Value]) -> Vec<bool> {
        let parents = &self.nodes.parents;
        let mut is_joint = vec![false; parents.len()];
        for &j in &self.nodes.joints {
            is_joint[j] = true;
        }
        for skin in self.json["skins"].as_array().into_iter().flatten() {
            for j in skin["joints"].as_array().into_iter().flatten() {
                if let Some(j) = j
                    .as_u64()
                    .map(|j| j as usize)
                    .filter(|&j| j < is_joint.len())
                {
                    is_joint[j] = true;
                }
            }
        }
        let mut keep = vec![false; parents.len()];
        for i in (0..parents.len()).filter(|&i| is_joint[i] || nodes[i].get("skin").is_some()) {
            let mut k = Some(i);
            while let Some(n) = k.filter(|&n| !keep[n]) {
                keep[n] = true;
                k = parents[n];
            }
        }
        let mut below = is_joint;
        for &i in &self.nodes.topo {
            if let Some(p) = parents[i] {
                below[i] |= below[p];
            }
            keep[i] |= below[i];
        }
        keep
    }

    /// The new animation's samplers and channels (their data appended to `w`); joint nodes
    /// given as a matrix become TRS.
    fn animation(
        &self,
        w: &mut Writer,
        nodes: &mut [Value],
        poses: &[GlobalPose],
        fps: f32,
    ) -> Result<Value, GltfWriteError> {
        let (translations, rotations) = self.local_keys(poses)?;
        let times: Vec<f32> = (0..poses.len()).map(|i| i as f32 / fps).collect();
        let times_view = w.view(None, &f32_bytes(&times));
        let input = w.accessor(json!({
            "bufferView": times_view, "componentType": FLOAT, "count": times.len(),
            "type": "SCALAR", "min": [times[0]], "max": [times[times.len() - 1]],
        }));
        let (mut samplers, mut channels) = (Vec::new(), Vec::new());
        let mut channel = |w: &mut Writer, node: usize, path: &str, bytes: Vec<u8>, ty: &str| {
            let view = w.view(None, &bytes);
            let out = w.accessor(json!({
                "bufferView": view, "componentType": FLOAT, "count": times.len(), "type": ty,
            }));
            channels.push(json!({
                "sampler": samplers.len(), "target": { "node": node, "path": path },
            }));
            samplers.push(json!({ "input": input, "output": out, "interpolation": "LINEAR" }));
        };
        for (k, &node) in self.nodes.joints.iter().enumerate() {
            let (t0, r0, s0) = self.nodes.rest[node];
            if let Some(n) = nodes[node].as_object_mut()
                && n.remove("matrix").is_some()
            {
                n.insert("translation".into(), json!(t0.to_array()));
                n.insert("rotation".into(), json!(r0.to_array()));
                n.insert("scale".into(), json!(s0.to_array()));
            }
            let moves = |t: &Vec3| (*t - t0).length() > 1e-4 * t0.length() + 1e-6;
            if self.always_moves[k] || translations[k].iter().any(moves) {
                let bytes = vec3_bytes(&translations[k]);
                channel(w, node, "translation", bytes, "VEC3");
            }
            let values: Vec<f32> = rotations[k].iter().flat_map(|q| q.to_array()).collect();
            channel(w, node, "rotation", f32_bytes(&values), "VEC4");
        }
        Ok(json!({ "name": "retargeted", "samplers": samplers, "channels": channels }))
    }

    /// Per clip joint, its node's local translation and rotation in every frame; rotations
    /// kept in one hemisphere from frame to frame, so LINEAR takes the short way (§3.11.2).
    #[allow(clippy::type_complexity)]
    fn local_keys(
        &self,
        poses: &[GlobalPose],
    ) -> Result<(Vec<Vec<Vec3>>, Vec<Vec<Quat>>), GltfWriteError> {
        let n = self.nodes.parents.len();
        let joints = self.nodes.joints.len();
        let mut slot = vec![None; n];
        for (k, &node) in self.nodes.joints.iter().enumerate() {
            slot[node] = Some(k);
        }
        let mut translations = vec![Vec::with_capacity(poses.len()); joints];
        let mut rotations: Vec<Vec<Quat>> = vec![Vec::with_capacity(poses.len()); joints];
        let mut world = vec![Affine3A::IDENTITY; n];
        let mut rig = RigPose::default();
        let last = self.frames.len() - 1;
        for (f, pose) in poses.iter().enumerate() {
            self.poser
                .pose_into(pose, &self.frames[f.min(last)], &mut rig);
            for &i in &self.nodes.topo {
                let parent = self.nodes.parents[i].map_or(Affine3A::IDENTITY, |p| world[p]);
                let (t0, r0, s) = self.nodes.rest[i];
                let (t, r) = match slot[i] {
                    None => (t0, r0),
                    Some(k) => {
                        let (position, rotation) = rig.world[k];
                        let (_, pr, _) = parent.to_scale_rotation_translation();
                        let t = parent.inverse().transform_point3(position);
                        let mut r = (pr.normalize().inverse() * rotation).normalize();
                        if !(t.is_finite() && r.is_finite()) {
                            return Err(self.bad(
                                format!("node '{}'", self.nodes.names[i]),
                                format!("its transform in frame {f} is not finite"),
                            ));
                        }
                        if rotations[k].last().is_some_and(|p: &Quat| p.dot(r) < 0.0) {
                            r = -r;
                        }
                        translations[k].push(t);
                        rotations[k].push(r);
                        (t, r)
                    }
                };
                world[i] = parent * Affine3A::from_scale_rotation_translation(s, r, t);
            }
        }
        Ok((translations, rotations))
    }
}

/// Every canonical joint's rotation and the Hips' position finite.
fn check_poses(poses: &[GlobalPose]) -> Result<(), GltfWriteError> {
    for (frame, p) in poses.iter().enumerate() {
        if !p.positions[Joint::Hips.index()].is_finite() {
            return Err(GltfWriteError::NonFinite {
                frame,
                joint: Joint::Hips.name(),
                field: "position",
            });
        }
        if let Some(j) = Joint::ALL.into_iter().find(|j| {
            let q = p.rotations[j.index()];
            !(q.is_finite() && q.length_squared() > 1e-12)
        }) {
            return Err(GltfWriteError::NonFinite {
                frame,
                joint: j.name(),
                field: "rotation",
            });
        }
    }
    Ok(())
}

/// The glTF JSON of a GLB (its JSON chunk) or of a `.gltf` (the whole file).
fn raw_json(bytes: &[u8]) -> Result<Value, String> {
    let json = if bytes.starts_with(b"glTF") {
        ::gltf::Glb::from_slice(bytes)
            .map_err(|e| e.to_string())?
            .json
    } else {
        bytes.into()
    };
    serde_json::from_slice(&json).map_err(|e| e.to_string())
}

/// A node's children without the nodes that are not kept (no `children` when none is left:
/// glTF arrays are never empty).
fn drop_children(node: &mut Value, keep: &[bool]) {
    let Some(o) = node.as_object_mut() else {
        return;
    };
    if let Some(Value::Array(c)) = o.get_mut("children") {
        c.retain(|c| {
            c.as_u64()
                .is_some_and(|c| keep.get(c as usize) == Some(&true))
        });
        if c.is_empty() {
            o.remove("children");
        }
    }
}

/// `furniture` as the scene exporter writes it, appended; returns its nodes.
fn append_furniture(
    w: &mut Writer,
    nodes: &mut Vec<Value>,
    meshes: &mut Vec<Value>,
    furniture: &[Mesh],
) -> Result<Vec<usize>, GltfWriteError> {
    let (mut doc, bin) = crate::scene::export::document(furniture)
        .map_err(|e| GltfWriteError::Furniture(e.to_string()))?;
    align4(&mut w.bin);
    let (base, views, accessors, mesh0, node0) = (
        w.bin.len(),
        w.views.len(),
        w.accessors.len(),
        meshes.len(),
        nodes.len(),
    );
    w.bin.extend_from_slice(&bin);
    for mut v in take_array(&mut doc, "bufferViews") {
        let offset = v.get("byteOffset").and_then(Value::as_u64).unwrap_or(0) as usize;
        v["byteOffset"] = json!(base + offset);
        w.views.push(v);
    }
    for mut a in take_array(&mut doc, "accessors") {
        shift(&mut a, "bufferView", views);
        w.accessors.push(a);
    }
    for mut m in take_array(&mut doc, "meshes") {
        if let Some(prims) = m.get_mut("primitives").and_then(Value::as_array_mut) {
            for p in prims {
                if let Some(attrs) = p.get_mut("attributes").and_then(Value::as_object_mut) {
                    attrs.values_mut().for_each(|a| shift_index(a, accessors));
                }
                shift(p, "indices", accessors);
            }
        }
        meshes.push(m);
    }
    let added = take_array(&mut doc, "nodes");
    let count = added.len();
    for mut n in added {
        shift(&mut n, "mesh", mesh0);
        nodes.push(n);
    }
    Ok((node0..node0 + count).collect())
}

fn shift(object: &mut Value, key: &str, by: usize) {
    if let Some(v) = object.get_mut(key) {
        shift_index(v, by);
    }
}

fn shift_index(v: &mut Value, by: usize) {
    if let Some(i) = v.as_u64() {
        *v = json!(i as usize + by);
    }
}

fn align4(bin: &mut Vec<u8>) {
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
}
