//! A skinned, animated glTF 2.0 file (GLB, or `.gltf` with embedded buffers) as a source clip
//! ([`read`]): the skin's joints become the rig, its animation is sampled per frame.
//!
//! - **Rig.** The file's skin (glTF 2.0 §3.7.3). Several skins are one skeleton when their
//!   joints share one root joint (a character split into several meshes); the skin with the
//!   most joints is read. Joint parents are the nearest ancestor node that is a joint too.
//! - **Bind pose.** The inverse of each joint's inverse bind matrix (the joint's world
//!   transform when the mesh was bound, glTF 2.0 §3.7.3.2), else the nodes' rest transforms.
//! - **Frames.** The first animation, sampled at the rate of its keys ([`super::anim_file`]),
//!   every node's TRS from its channels (LINEAR, STEP and CUBICSPLINE as glTF 2.0 §3.11.2 and
//!   Appendix C define them), world transforms composed over the whole node tree, so a scaled
//!   or turned `Armature` above the joints counts.
//! - **Units and axes.** glTF is metres, Y up, +Z forward (glTF 2.0 §3.4), the service's own.
//!
//! Bad files are [`AnimFileError`]s naming the node: no skin, no animation, two skeletons,
//! non-uniform or mirroring scale on a joint or above one, unreadable accessors. The `gltf`
//! crate is only given documents the scene importer's checks passed, and every accessor is
//! read here with its bounds checked, so no input panics.

use super::anim_file::{
    AnimFileError, AnimFileErrorKind as Kind, check_scale, frame_count, key_rate,
};
use super::clip::MotionClip;
use ::gltf::accessor::{DataType, Dimensions};
use ::gltf::animation::{Interpolation, Property};
use ::gltf::{Accessor, Document};
use glam::{Affine3A, Mat4, Quat, Vec3, Vec4};

const FORMAT: &str = "glTF";

/// Read `bytes` (a `.glb` or `.gltf` named `file` in errors) as a source clip.
pub fn read(file: &str, bytes: &[u8]) -> Result<MotionClip, AnimFileError> {
    read_rig(file, bytes).map(|(clip, _)| clip)
}

/// Where a clip's joints sit in the file's node tree, and the file's buffers: what writing
/// motion back onto the file's own nodes needs ([`super::gltf_rig`]).
#[derive(Clone, Debug)]
pub struct RigNodes {
    /// The node of each clip joint, in clip order.
    pub joints: Vec<usize>,
    /// Every node's parent node.
    pub parents: Vec<Option<usize>>,
    /// Every node's rest transform: translation, rotation (normalised), scale.
    pub rest: Vec<(Vec3, Quat, Vec3)>,
    /// Every node, parents before their children.
    pub topo: Vec<usize>,
    /// Every node's name, `node[i]` when it has none.
    pub names: Vec<String>,
    /// The file's buffers, loaded (the GLB's BIN chunk, decoded `data:` URIs).
    pub buffers: Vec<Vec<u8>>,
}

/// [`read`], with where the clip's joints are in the file ([`RigNodes`]).
pub fn read_rig(file: &str, bytes: &[u8]) -> Result<(MotionClip, RigNodes), AnimFileError> {
    let err = |kind| AnimFileError::new(file, kind);
    let (doc, buffers) = crate::scene::import::gltf_document(file, bytes).map_err(|e| {
        let text = e.to_string();
        let message = text
            .strip_prefix(&format!("{file}: "))
            .unwrap_or(&text)
            .to_string();
        err(Kind::Parse {
            format: FORMAT,
            message,
        })
    })?;
    let reader = Reader {
        doc: &doc,
        buffers: &buffers,
    };
    let (clip, joints, parents, rest) = reader.clip().map_err(err)?;
    let topo = reader.topological(&parents);
    let names = (0..parents.len()).map(|i| reader.name(i)).collect();
    let nodes = RigNodes {
        joints,
        topo,
        names,
        parents,
        rest: rest.iter().map(|t| (t.t, t.r, t.s)).collect(),
        buffers,
    };
    Ok((clip, nodes))
}

/// A clip, the node of each of its joints, every node's parent and rest transform.
type ClipNodes = (MotionClip, Vec<usize>, Vec<Option<usize>>, Vec<Trs>);

struct Reader<'a> {
    doc: &'a Document,
    buffers: &'a [Vec<u8>],
}

/// One node's local transform parts.
#[derive(Clone, Copy)]
struct Trs {
    t: Vec3,
    r: Quat,
    s: Vec3,
}

/// One animation channel, read.
struct Track {
    node: usize,
    property: Property,
    interpolation: Interpolation,
    times: Vec<f32>,
    /// Per key 3 (translation, scale) or 4 (rotation) numbers; ×3 for CUBICSPLINE.
    values: Vec<f32>,
}

impl Reader<'_> {
    fn name(&self, node: usize) -> String {
        self.doc
            .nodes()
            .nth(node)
            .and_then(|n| n.name().map(str::to_string))
            .unwrap_or_else(|| format!("node[{node}]"))
    }

    fn clip(&self) -> Result<ClipNodes, Kind> {
        let n = self.doc.nodes().len();
        let parents = self.parents()?;
        let root_of = |mut j: usize, is_joint: &dyn Fn(usize) -> bool| {
            while let Some(p) = parents[j].filter(|&p| is_joint(p)) {
                j = p;
            }
            j
        };

        // The skeleton: every skin's joints under one root joint.
        let skins: Vec<_> = self.doc.skins().collect();
        if skins.is_empty() {
            return Err(Kind::NoSkin {
                hint: "the file has no skins; export the armature with its skinned mesh",
            });
        }
        let mut skeleton_root: Option<usize> = None;
        for skin in &skins {
            let mut member = vec![false; n];
            for j in skin.joints() {
                member[j.index()] = true;
            }
            for j in skin.joints() {
                let r = root_of(j.index(), &|p| member[p]);
                match skeleton_root {
                    None => skeleton_root = Some(r),
                    Some(first) if first != r => {
                        // One armature seen through several skins, or a skin whose joints skip
                        // a helper node: one root is then inside the other's tree.
                        let inside = |x: usize, top: usize| {
                            let mut k = Some(x);
                            while let Some(i) = k {
                                if i == top {
                                    return true;
                                }
                                k = parents[i];
                            }
                            false
                        };
                        if inside(first, r) {
                            skeleton_root = Some(r);
                        } else if !inside(r, first) {
                            return Err(Kind::SeveralSkeletons {
                                first: self.name(first),
                                second: self.name(r),
                            });
                        }
                    }
                    Some(_) => {}
                }
            }
        }
        let skin = skins
            .iter()
            .max_by_key(|s| s.joints().len())
            .expect("skins is not empty");
        let skin_joints: Vec<usize> = skin.joints().map(|j| j.index()).collect();
        if skin_joints.is_empty() {
            return Err(Kind::NoSkin {
                hint: "its skin lists no joints",
            });
        }
        let mut is_joint = vec![false; n];
        for &j in &skin_joints {
            is_joint[j] = true;
        }
        // Joints parents first (depth first from the skeleton's top joint).
        let root = skeleton_root.unwrap_or(skin_joints[0]);
        let mut order = Vec::with_capacity(skin_joints.len());
        let mut stack = vec![root];
        while let Some(j) = stack.pop() {
            if is_joint[j] {
                order.push(j);
            }
            let node = self.doc.nodes().nth(j).expect("node index in range");
            let children: Vec<usize> = node.children().map(|c| c.index()).collect();
            stack.extend(children.into_iter().rev());
        }
        if order.len() != skin_joints.len() {
            let outside = skin_joints
                .iter()
                .find(|j| !order.contains(j))
                .copied()
                .unwrap_or(root);
            return Err(Kind::SeveralSkeletons {
                first: self.name(root),
                second: self.name(outside),
            });
        }

        // Nodes whose transforms reach the joints: the joints and all their ancestors.
        let mut chain = vec![false; n];
        for &j in &order {
            let mut k = Some(j);
            while let Some(i) = k {
                chain[i] = true;
                k = parents[i];
            }
        }
        let rest = self.rest_transforms()?;
        for i in (0..n).filter(|&i| chain[i]) {
            check_scale(&self.name(i), rest[i].s, "")?;
        }

        // The animation.
        let animation = self
            .doc
            .animations()
            .next()
            .ok_or_else(|| Kind::NoAnimation {
                message: "the file has no animations; export the action with it".into(),
            })?;
        let anim_name = animation
            .name()
            .map(str::to_string)
            .unwrap_or_else(|| format!("animation[{}]", animation.index()));
        let bad_anim = |message: String| Kind::BadAnimation {
            animation: anim_name.clone(),
            message,
        };
        let mut tracks = Vec::new();
        for channel in animation.channels() {
            let node = channel.target().node().index();
            let property = channel.target().property();
            if property == Property::MorphTargetWeights || !chain[node] {
                continue;
            }
            let sampler = channel.sampler();
            let what = format!("channel {} ({})", channel.index(), self.name(node));
            let times = self
                .floats(&sampler.input(), 1)
                .map_err(|m| bad_anim(format!("{what} input: {m}")))?;
            let width = if property == Property::Rotation { 4 } else { 3 };
            let values = self
                .floats(&sampler.output(), width)
                .map_err(|m| bad_anim(format!("{what} output: {m}")))?;
            let interpolation = sampler.interpolation();
            let per_key = if interpolation == Interpolation::CubicSpline {
                3 * width
            } else {
                width
            };
            if times.is_empty() || values.len() != times.len() * per_key {
                return Err(bad_anim(format!(
                    "{what}: {} keys but {} output values",
                    times.len(),
                    values.len() / width
                )));
            }
            if times.windows(2).any(|w| w[1] <= w[0]) {
                return Err(bad_anim(format!(
                    "{what}: key times must increase (glTF 2.0 §3.11.2)"
                )));
            }
            if property == Property::Scale {
                for (k, s) in values.chunks_exact(3).enumerate() {
                    let key = k / if per_key == 9 { 3 } else { 1 };
                    if per_key == 9 && k % 3 != 1 {
                        continue;
                    }
                    check_scale(
                        &self.name(node),
                        Vec3::from_slice(s),
                        &format!(" at t = {} s", times[key]),
                    )?;
                }
            }
            tracks.push(Track {
                node,
                property,
                interpolation,
                times,
                values,
            });
        }
        if !tracks.iter().any(|t| is_joint[t.node]) {
            return Err(Kind::NoAnimation {
                message: format!(
                    "animation '{anim_name}' moves none of the joints of skeleton '{}'",
                    self.name(root)
                ),
            });
        }
        let start = tracks
            .iter()
            .map(|t| t.times[0])
            .fold(f32::INFINITY, f32::min) as f64;
        let end = tracks
            .iter()
            .map(|t| t.times[t.times.len() - 1])
            .fold(f32::NEG_INFINITY, f32::max) as f64;
        let keys = tracks.iter().map(|t| t.times.len()).max().unwrap_or(1);
        let fps = key_rate(keys, end - start);
        let frames = frame_count(end - start, fps).ok_or_else(|| {
            bad_anim(format!(
                "{:.0} s at {fps} FPS is over {} frames",
                end - start,
                super::anim_file::MAX_SAMPLED_FRAMES
            ))
        })?;

        // Bind pose: inverse bind matrices, else the rest transforms.
        let topo = self.topological(&parents);
        let rest_world = world(&topo, &parents, &rest);
        let bind: Vec<(Vec3, Quat)> = match skin.inverse_bind_matrices() {
            Some(accessor) => {
                let m = self.floats(&accessor, 16).map_err(|m| Kind::BadNode {
                    node: format!("skin {}", skin.index()),
                    message: format!("inverse bind matrices: {m}"),
                })?;
                if m.len() < 16 * skin_joints.len() {
                    return Err(Kind::BadNode {
                        node: format!("skin {}", skin.index()),
                        message: format!(
                            "{} inverse bind matrices for {} joints",
                            m.len() / 16,
                            skin_joints.len()
                        ),
                    });
                }
                let slot = |j: usize| skin_joints.iter().position(|&s| s == j).unwrap_or(0);
                order
                    .iter()
                    .map(|&j| {
                        let k = slot(j) * 16;
                        let ibm = Mat4::from_cols_slice(&m[k..k + 16]);
                        let bad = || Kind::BadNode {
                            node: self.name(j),
                            message: "its inverse bind matrix is not an invertible affine \
                                      transform"
                                .into(),
                        };
                        if ibm.row(3) != Vec4::W || ibm.determinant().abs() < 1e-12 {
                            return Err(bad());
                        }
                        let (s, r, t) = ibm.inverse().to_scale_rotation_translation();
                        check_scale(&self.name(j), s, " in the bind pose")?;
                        if !(t.is_finite() && r.is_finite()) {
                            return Err(bad());
                        }
                        Ok((t, r.normalize()))
                    })
                    .collect::<Result<_, Kind>>()?
            }
            None => order.iter().map(|&j| split(rest_world[j])).collect(),
        };

        // Frames.
        let mut local = rest.clone();
        let mut out = Vec::with_capacity(frames);
        for f in 0..frames {
            let t = (start + f as f64 / fps as f64) as f32;
            for track in &tracks {
                let trs = &mut local[track.node];
                match track.property {
                    Property::Translation => trs.t = Vec3::from_slice(&track.sample(t, 3)),
                    Property::Scale => trs.s = Vec3::from_slice(&track.sample(t, 3)),
                    Property::Rotation => {
                        let q = Quat::from_slice(&track.sample(t, 4));
                        trs.r = if q.length_squared() > 1e-12 {
                            q.normalize()
                        } else {
                            Quat::IDENTITY
                        };
                    }
                    Property::MorphTargetWeights => {}
                }
            }
            let w = world(&topo, &parents, &local);
            out.push(order.iter().map(|&j| split(w[j])).collect::<Vec<_>>());
        }
        if let Some((f, i)) = out.iter().enumerate().find_map(|(f, frame)| {
            frame
                .iter()
                .position(|(p, r)| !(p.is_finite() && r.is_finite()))
                .map(|i| (f, i))
        }) {
            return Err(Kind::BadNode {
                node: self.name(order[i]),
                message: format!("its world transform in frame {f} is not finite"),
            });
        }
        let index_of = |node: usize| order.iter().position(|&j| j == node);
        let clip = MotionClip {
            fps,
            joint_names: order.iter().map(|&j| self.name(j)).collect(),
            parents: order
                .iter()
                .map(|&j| {
                    let mut p = parents[j];
                    while let Some(k) = p {
                        if is_joint[k] {
                            return index_of(k);
                        }
                        p = parents[k];
                    }
                    None
                })
                .collect(),
            bind,
            frames: out,
        };
        Ok((clip, order, parents, rest))
    }

    /// Each node's parent; a node reached twice is refused (the nodes must form trees).
    fn parents(&self) -> Result<Vec<Option<usize>>, Kind> {
        let mut parents = vec![None; self.doc.nodes().len()];
        for node in self.doc.nodes() {
            for child in node.children() {
                let c = child.index();
                if parents[c].is_some() || c == node.index() {
                    return Err(Kind::BadNode {
                        node: self.name(c),
                        message: "it has two parents: the nodes must form trees".into(),
                    });
                }
                parents[c] = Some(node.index());
            }
        }
        // A cycle has no root to reach it from.
        for start in 0..parents.len() {
            let (mut j, mut steps) = (start, 0);
            while let Some(p) = parents[j] {
                j = p;
                steps += 1;
                if steps > parents.len() {
                    return Err(Kind::BadNode {
                        node: self.name(start),
                        message: "it is its own ancestor".into(),
                    });
                }
            }
        }
        Ok(parents)
    }

    /// Nodes with every parent before its children.
    fn topological(&self, parents: &[Option<usize>]) -> Vec<usize> {
        let mut order: Vec<usize> = (0..parents.len())
            .filter(|&i| parents[i].is_none())
            .collect();
        let mut k = 0;
        while k < order.len() {
            let node = self.doc.nodes().nth(order[k]).expect("node index in range");
            order.extend(node.children().map(|c| c.index()));
            k += 1;
        }
        order
    }

    fn rest_transforms(&self) -> Result<Vec<Trs>, Kind> {
        self.doc
            .nodes()
            .map(|node| {
                let bad = |message: &str| Kind::BadNode {
                    node: self.name(node.index()),
                    message: message.to_string(),
                };
                let trs = match node.transform() {
                    ::gltf::scene::Transform::Decomposed {
                        translation,
                        rotation,
                        scale,
                    } => Trs {
                        t: Vec3::from_array(translation),
                        r: Quat::from_array(rotation),
                        s: Vec3::from_array(scale),
                    },
                    ::gltf::scene::Transform::Matrix { matrix } => {
                        let m = Mat4::from_cols_array_2d(&matrix);
                        if !m.is_finite() || m.row(3) != Vec4::W {
                            return Err(bad("its matrix is not a finite affine transform"));
                        }
                        let (s, r, t) = m.to_scale_rotation_translation();
                        Trs { t, r, s }
                    }
                };
                if !(trs.t.is_finite() && trs.r.is_finite() && trs.s.is_finite())
                    || trs.r.length_squared() < 1e-12
                {
                    return Err(bad("its transform is not finite"));
                }
                Ok(Trs {
                    r: trs.r.normalize(),
                    ..trs
                })
            })
            .collect()
    }

    /// An accessor's float values, `width` per element, every bound checked first.
    fn floats(&self, accessor: &Accessor, width: usize) -> Result<Vec<f32>, String> {
        let a = accessor.index();
        if accessor.sparse().is_some() {
            return Err(format!("accessor {a} is sparse, which is not supported"));
        }
        if accessor.data_type() != DataType::F32 || accessor.normalized() {
            return Err(format!(
                "accessor {a} holds {:?} components; only float keys are supported",
                accessor.data_type()
            ));
        }
        let dims = match accessor.dimensions() {
            Dimensions::Scalar => 1,
            Dimensions::Vec2 => 2,
            Dimensions::Vec3 => 3,
            Dimensions::Vec4 | Dimensions::Mat2 => 4,
            Dimensions::Mat3 => 9,
            Dimensions::Mat4 => 16,
        };
        if dims != width {
            return Err(format!(
                "accessor {a} has {dims} numbers per element, expected {width}"
            ));
        }
        let view = accessor
            .view()
            .ok_or_else(|| format!("accessor {a} has no buffer view"))?;
        let buffer = self
            .buffers
            .get(view.buffer().index())
            .ok_or_else(|| format!("accessor {a}: buffer {} is missing", view.buffer().index()))?;
        let element = 4 * width;
        let stride = view.stride().unwrap_or(element);
        let count = accessor.count();
        let start = view.offset().checked_add(accessor.offset());
        let view_end = view.offset().checked_add(view.length());
        let last = count
            .checked_sub(1)
            .and_then(|c| c.checked_mul(stride))
            .and_then(|c| c.checked_add(element));
        let (Some(start), Some(view_end)) = (start, view_end) else {
            return Err(format!("accessor {a}: offsets overflow"));
        };
        if stride < element || view_end > buffer.len() {
            return Err(format!(
                "accessor {a}: its buffer view does not fit its buffer or element"
            ));
        }
        if let Some(last) = last
            && start.checked_add(last).is_none_or(|e| e > view_end)
        {
            return Err(format!(
                "accessor {a}: {count} elements run past its buffer view"
            ));
        }
        let mut out = Vec::with_capacity(count * width);
        for e in 0..count {
            let at = start + e * stride;
            for c in 0..width {
                let b = &buffer[at + 4 * c..at + 4 * c + 4];
                let v = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
                if !v.is_finite() {
                    return Err(format!("accessor {a}: element {e} is not finite"));
                }
                out.push(v);
            }
        }
        Ok(out)
    }
}

impl Track {
    /// The channel's value at `t` (clamped to its first and last keys).
    fn sample(&self, t: f32, width: usize) -> Vec<f32> {
        let times = &self.times;
        let cubic = self.interpolation == Interpolation::CubicSpline;
        // Key k's value: the middle of (in-tangent, value, out-tangent) for CUBICSPLINE.
        let value = |k: usize| {
            let at = if cubic {
                (3 * k + 1) * width
            } else {
                k * width
            };
            &self.values[at..at + width]
        };
        let last = times.len() - 1;
        if t <= times[0] {
            return value(0).to_vec();
        }
        if t >= times[last] {
            return value(last).to_vec();
        }
        let k = times.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (times[k], times[k + 1]);
        let dt = t1 - t0;
        let s = (t - t0) / dt;
        match self.interpolation {
            Interpolation::Step => value(k).to_vec(),
            Interpolation::Linear if width == 4 => {
                let (a, b) = (Quat::from_slice(value(k)), Quat::from_slice(value(k + 1)));
                a.normalize().slerp(b.normalize(), s).to_array().to_vec()
            }
            Interpolation::Linear => value(k)
                .iter()
                .zip(value(k + 1))
                .map(|(a, b)| a + (b - a) * s)
                .collect(),
            // glTF 2.0 Appendix C: Hermite with tangents scaled by the key interval.
            Interpolation::CubicSpline => {
                let out_tangent = &self.values[(3 * k + 2) * width..(3 * k + 3) * width];
                let in_tangent = &self.values[(3 * (k + 1)) * width..(3 * (k + 1) + 1) * width];
                let (s2, s3) = (s * s, s * s * s);
                let (h00, h10, h01, h11) = (
                    2.0 * s3 - 3.0 * s2 + 1.0,
                    s3 - 2.0 * s2 + s,
                    -2.0 * s3 + 3.0 * s2,
                    s3 - s2,
                );
                (0..width)
                    .map(|c| {
                        h00 * value(k)[c]
                            + h10 * dt * out_tangent[c]
                            + h01 * value(k + 1)[c]
                            + h11 * dt * in_tangent[c]
                    })
                    .collect()
            }
        }
    }
}

/// World transforms of every node from local TRS, parents first along `topo`.
fn world(topo: &[usize], parents: &[Option<usize>], local: &[Trs]) -> Vec<Affine3A> {
    let mut out = vec![Affine3A::IDENTITY; local.len()];
    for &i in topo {
        let l = local[i];
        let m = Affine3A::from_scale_rotation_translation(l.s, l.r, l.t);
        out[i] = parents[i].map_or(m, |p| out[p] * m);
    }
    out
}

/// Position and rotation of a world transform (its uniform scale dropped).
fn split(m: Affine3A) -> (Vec3, Quat) {
    let (_, r, t) = m.to_scale_rotation_translation();
    (t, r.normalize())
}
