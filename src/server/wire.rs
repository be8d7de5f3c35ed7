//! Wire ↔ domain translation for sessions: `RetargetStart` → `SessionConfig` + a
//! [`FrameDecoder`] (client skeleton and coordinate system → canonical `Pose`), and
//! `StepOutput` → `RetargetedFrame` in the client's coordinate system. Every check names the
//! request field it is about. Used by the gRPC transport only; HTTP has its own request types.

use super::cache::{SceneCache, Upload};
use super::coords::{Conversion, CoordinateSystem, meshes_to_server};
use super::engine::FrameTimes;
use super::error::ApiError;
use super::grpc::errors;
pub use super::input::{MAX_JOINTS, bvh_height, plausible_height};
use super::input::{import_options, unit_scale};
use super::proto;
use crate::motion::bvh::BvhImport;
use crate::motion::clip::{MotionClip, local_pose};
use crate::motion::hierarchy::{self, HierarchyError};
use crate::motion::limits::MotionLimits;
use crate::motion::rig_pose::{RigPose, RigPoser};
use crate::retarget::Tuning;
use crate::retarget::{
    MODEL_FPS, Method, RetargetError, SessionConfig, SessionOptions, StepOutput,
};
use crate::scene::import::{Format, UpAxis};
use crate::scene::{Label, Mesh, Scene};
use crate::skeleton::Effector;
use crate::skeleton::{GlobalPose, JOINT_COUNT, Joint, JointMap, Pose, Skeleton};
use glam::{Quat, Vec3};
use std::sync::Arc;

pub fn coordinate_system(v: i32, field: &str) -> Result<CoordinateSystem, ApiError> {
    match proto::CoordinateSystem::try_from(v) {
        Ok(proto::CoordinateSystem::Unspecified | proto::CoordinateSystem::Gltf) => {
            Ok(CoordinateSystem::Gltf)
        }
        Ok(proto::CoordinateSystem::Unity) => Ok(CoordinateSystem::Unity),
        Ok(proto::CoordinateSystem::Unreal) => Ok(CoordinateSystem::Unreal),
        Err(_) => Err(ApiError::invalid(
            field,
            format!("unknown coordinate system {v}: expected GLTF (1), UNITY (2) or UNREAL (3)"),
        )),
    }
}

pub fn label_from_proto(v: i32, field: &str) -> Result<Option<Label>, ApiError> {
    Ok(match proto::Label::try_from(v) {
        Ok(proto::Label::Unspecified) => None,
        Ok(proto::Label::Chair) => Some(Label::Chair),
        Ok(proto::Label::Desk) => Some(Label::Desk),
        Ok(proto::Label::Bed) => Some(Label::Bed),
        Ok(proto::Label::Board) => Some(Label::Board),
        Ok(proto::Label::Ground) => Some(Label::Ground),
        Ok(proto::Label::Null) => Some(Label::Null),
        Err(_) => return Err(ApiError::invalid(field, format!("unknown label {v}"))),
    })
}

pub fn label_to_proto(l: Label) -> proto::Label {
    match l {
        Label::Chair => proto::Label::Chair,
        Label::Desk => proto::Label::Desk,
        Label::Bed => proto::Label::Bed,
        Label::Board => proto::Label::Board,
        Label::Ground => proto::Label::Ground,
        Label::Null => proto::Label::Null,
    }
}

/// A proto scene upload as a cache upload.
pub fn upload(u: &proto::SceneUpload, field: &str) -> Result<Upload, ApiError> {
    let cs_field = format!("{field}.coordinate_system");
    let coords = coordinate_system(u.coordinate_system, &cs_field)?;
    match &u.content {
        None => Err(ApiError::invalid(field, "set `file` or `meshes`")),
        Some(proto::scene_upload::Content::File(_)) if coords != CoordinateSystem::Gltf => {
            Err(ApiError::invalid(
                cs_field,
                format!(
                    "{} applies to inline meshes: a file is in its own convention (glTF: \
                     metres, Y up); use file.unit_scale and file.up_axis",
                    coords.name()
                ),
            ))
        }
        Some(proto::scene_upload::Content::File(f)) => {
            let format = match proto::SceneFormat::try_from(f.format) {
                Ok(proto::SceneFormat::Unspecified) => None,
                Ok(proto::SceneFormat::Gltf) => Some(Format::Gltf),
                Ok(proto::SceneFormat::Glb) => Some(Format::Glb),
                Ok(proto::SceneFormat::Obj) => Some(Format::Obj),
                Err(_) => {
                    return Err(ApiError::invalid(
                        format!("{field}.file.format"),
                        format!("unknown scene format {}", f.format),
                    ));
                }
            };
            let up_axis = match proto::UpAxis::try_from(f.up_axis) {
                Ok(proto::UpAxis::Unspecified | proto::UpAxis::Y) => UpAxis::Y,
                Ok(proto::UpAxis::Z) => UpAxis::Z,
                Err(_) => {
                    return Err(ApiError::invalid(
                        format!("{field}.file.up_axis"),
                        format!("unknown up axis {}", f.up_axis),
                    ));
                }
            };
            let scale = if f.unit_scale == 0.0 {
                1.0
            } else {
                f.unit_scale
            };
            let scale = unit_scale(scale, &format!("{field}.file.unit_scale"))?;
            let label = label_from_proto(f.default_label, &format!("{field}.file.default_label"))?;
            if f.data.is_empty() {
                return Err(ApiError::invalid(format!("{field}.file.data"), "empty"));
            }
            Ok(Upload::File {
                bytes: f.data.clone(),
                format,
                options: import_options(scale, up_axis, label),
            })
        }
        Some(proto::scene_upload::Content::Meshes(ms)) => {
            let mut meshes = Vec::with_capacity(ms.meshes.len());
            for (i, m) in ms.meshes.iter().enumerate() {
                let f = format!("{field}.meshes.meshes[{i}]");
                let label = label_from_proto(m.label, &format!("{f}.label"))?
                    .filter(|&l| l != Label::Null)
                    .ok_or_else(|| {
                        ApiError::invalid(
                            format!("{f}.label"),
                            "set a furniture label (chair, desk, bed, board or ground)",
                        )
                    })?;
                if m.positions.len() % 3 != 0 {
                    return Err(ApiError::invalid(
                        format!("{f}.positions"),
                        format!("{} numbers is not a multiple of 3", m.positions.len()),
                    ));
                }
                if m.indices.len() % 3 != 0 {
                    return Err(ApiError::invalid(
                        format!("{f}.indices"),
                        format!("{} indices is not a multiple of 3", m.indices.len()),
                    ));
                }
                let name = if m.name.is_empty() {
                    format!("mesh {i}")
                } else {
                    m.name.clone()
                };
                let mut mesh = Mesh::new(name, label);
                mesh.positions = m
                    .positions
                    .chunks_exact(3)
                    .map(|c| Vec3::new(c[0], c[1], c[2]))
                    .collect();
                mesh.triangles = m
                    .indices
                    .chunks_exact(3)
                    .map(|c| [c[0], c[1], c[2]])
                    .collect();
                meshes.push(mesh);
            }
            meshes_to_server(&mut meshes, coords);
            Ok(Upload::Meshes(meshes))
        }
    }
}

/// Resolve a scene reference: by id from the cache, or inline (built and cached).
pub async fn scene(
    cache: &SceneCache,
    r: Option<&proto::SceneRef>,
    field: &str,
) -> Result<Arc<Scene>, ApiError> {
    match r.and_then(|r| r.scene.as_ref()) {
        None => Err(ApiError::invalid(field, "set `id` or `upload`")),
        Some(proto::scene_ref::Scene::Id(id)) => cache
            .get(id, &format!("{field}.id"))
            .await
            .map_err(|e| errors::scene_ref(e, field)),
        Some(proto::scene_ref::Scene::Upload(u)) => {
            let f = format!("{field}.upload");
            let up = upload(u, &f)?;
            Ok(cache.put(up, &f).await.map_err(errors::cache)?.0)
        }
    }
}

/// Label rules, weights, seed, height, method and fps into a session config over two scenes,
/// through the one validation every interface shares ([`SessionOptions::build`]). Proto zeros
/// mean "unset"; an unset height is `measured` (from the bind pose, [`plausible_height`]) or the
/// default. The error's field is relative to the options; [`errors::retarget`] places it in
/// `RetargetStart`.
pub fn session_config(
    source: Arc<Scene>,
    target: Arc<Scene>,
    fps: f32,
    options: Option<&proto::RetargetOptions>,
    measured: Option<f32>,
) -> Result<SessionConfig, RetargetError> {
    let default = proto::RetargetOptions::default();
    let o = options.unwrap_or(&default);
    let set = |v: f32| (v != 0.0).then_some(v);
    let w = o.weights.unwrap_or_default();
    let mut opts = SessionOptions::at_fps(fps)
        .with_height(set(o.height).or(measured))
        .with_label_rules(o.label_rules.clone())
        .with_seed((o.sample || o.seed != 0).then_some(o.seed))
        .with_foot_lock(!o.disable_foot_lock)
        .with_method(Method::parse_or_default(&o.method)?)
        .with_tuning(Tuning::from_json(&o.tuning)?);
    opts.weights.trunk = set(w.trunk);
    opts.weights.limbs = set(w.limbs);
    opts.weights.orientation = set(w.orientation);
    opts.weights.hands = set(w.hands);
    opts.weights.regularizer = set(w.regularizer);
    opts.build(source, target)
}

/// Turns client frames (world transforms of the client's joints, client coordinates) into
/// canonical poses: coordinate conversion, the joint name map and the rest-pose correction of
/// `motion::clip`, then local rotations.
pub struct FrameDecoder {
    to_server: Conversion,
    limits: MotionLimits,
    clip: MotionClip,
    map: JointMap,
    correction: [Quat; JOINT_COUNT],
    scratch: GlobalPose,
    /// Answers on the client's skeleton, when the start message gave one.
    poser: Option<RigPoser>,
    rig_scratch: RigPose,
}

impl FrameDecoder {
    /// From the start message's skeleton (`None`: canonical joints in canonical order).
    pub fn new(
        skeleton: Option<&proto::Skeleton>,
        coords: CoordinateSystem,
        limits: MotionLimits,
        field: &str,
    ) -> Result<FrameDecoder, ApiError> {
        let to_server = coords.to_server();
        let (names, parents, bind) = match skeleton {
            None => canonical_rig(),
            Some(s) => client_rig(s, to_server, &limits, field)?,
        };
        let clip = MotionClip::live(MODEL_FPS, names, parents, bind);
        // Client joint name → canonical joint name, as the CLI's `--joint SRC=CANONICAL`.
        let mut pairs: Vec<(&String, &String)> =
            skeleton.iter().flat_map(|s| &s.joint_map).collect();
        pairs.sort();
        let overrides = clip
            .overrides(pairs)
            .map_err(|e| ApiError::invalid(format!("{field}.joint_map"), e.to_string()))?;
        let map = clip
            .joint_map(&overrides)
            .map_err(|e| ApiError::invalid(format!("{field}.joint_names"), e.to_string()))?;
        let positions: Vec<Vec3> = clip.bind.iter().map(|b| b.0).collect();
        hierarchy::check_bones(&map, &positions).map_err(|e| hierarchy_error(&e, field))?;
        let correction = clip.rest_correction(&map);
        let poser = match skeleton {
            Some(_) => Some(
                RigPoser::new(&clip, &map, &correction)
                    .map_err(|e| ApiError::invalid(format!("{field}.parents"), e.to_string()))?,
            ),
            None => None,
        };
        Ok(FrameDecoder {
            to_server,
            limits,
            clip,
            map,
            correction,
            scratch: GlobalPose::default(),
            poser,
            rig_scratch: RigPose::default(),
        })
    }

    /// What the decoded poses depend on (coordinate system, the client's joints, the
    /// mapping), for [`super::resume::fingerprint`].
    pub fn setup(&self) -> String {
        format!(
            "{:?}|{:?}|{:?}|{:?}|{:?}",
            self.to_server, self.clip.joint_names, self.clip.parents, self.clip.bind, self.map
        )
    }

    /// The last decoded frame: world transforms of the client's joints, server frame.
    pub fn frame(&self) -> &[(Vec3, Quat)] {
        &self.clip.frames[0]
    }

    /// `global` (a canonical answer, server frame) on the client's skeleton, answering the
    /// last decoded frame, in the client's coordinates; `None` for a session on the canonical
    /// skeleton.
    pub fn rig_pose(
        &mut self,
        global: &GlobalPose,
        to_client: &Conversion,
    ) -> Option<proto::RigPose> {
        let poser = self.poser.as_ref()?;
        poser.pose_into(global, &self.clip.frames[0], &mut self.rig_scratch);
        Some(encode_rig(poser, &self.rig_scratch, to_client))
    }

    pub fn joint_count(&self) -> usize {
        self.clip.joint_names.len()
    }

    /// The rig's height: the vertical extent of its bind-pose joints (server frame, so Y), if
    /// plausible ([`plausible_height`]).
    pub fn bind_height(&self) -> Option<f32> {
        let (lo, hi) = self
            .clip
            .bind
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), (p, _)| {
                (lo.min(p.y), hi.max(p.y))
            });
        plausible_height(hi - lo)
    }

    /// One frame's joints (client order and coordinates) → canonical pose. `field` is the
    /// frame's path (`frame`, `frames[12]`).
    pub fn decode(&mut self, joints: &[proto::Transform], field: &str) -> Result<Pose, ApiError> {
        let n = self.joint_count();
        if joints.len() != n {
            return Err(ApiError::invalid(
                format!("{field}.joints"),
                format!("expected {n} joints (the skeleton's), got {}", joints.len()),
            ));
        }
        let frame = &mut self.clip.frames[0];
        frame.clear();
        for (i, t) in joints.iter().enumerate() {
            let name = &self.clip.joint_names[i];
            let at = Indexed(field, "joints", i);
            frame.push(transform(t, self.to_server, &self.limits, at, name)?);
        }
        self.clip
            .canonical_frame_into(0, &self.map, &self.correction, &mut self.scratch);
        Ok(local_pose(&self.scratch))
    }

    /// As [`FrameDecoder::rig_pose`], answering `frame` (an earlier [`FrameDecoder::frame`]).
    pub fn rig_pose_of(
        &mut self,
        global: &GlobalPose,
        frame: &[(Vec3, Quat)],
        to_client: &Conversion,
    ) -> Option<proto::RigPose> {
        let poser = self.poser.as_ref()?;
        poser.pose_into(global, frame, &mut self.rig_scratch);
        Some(encode_rig(poser, &self.rig_scratch, to_client))
    }
}

fn encode_rig(poser: &RigPoser, pose: &RigPose, to_client: &Conversion) -> proto::RigPose {
    proto::RigPose {
        root_position: Some(v3(to_client.point(pose.root_position(poser)))),
        local_rotations: pose
            .local
            .iter()
            .map(|&q| quat(to_client.rotation(q)))
            .collect(),
        world: pose
            .world
            .iter()
            .map(|&(p, q)| proto::Transform {
                position: Some(v3(to_client.point(p))),
                rotation: Some(quat(to_client.rotation(q))),
            })
            .collect(),
    }
}

/// A checked transform in the server frame: a position inside the world bound, a rotation
/// within the norm tolerance (normalised), as [`MotionLimits`] says.
/// The field path `{0}.{1}[{2}]`, written out only when an error names it: a frame decodes
/// with no allocation.
#[derive(Clone, Copy)]
struct Indexed<'a>(&'a str, &'static str, usize);

impl std::fmt::Display for Indexed<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}[{}]", self.0, self.1, self.2)
    }
}

fn transform(
    t: &proto::Transform,
    to_server: Conversion,
    limits: &MotionLimits,
    field: Indexed<'_>,
    joint: &str,
) -> Result<(Vec3, Quat), ApiError> {
    let p = t.position.as_ref().ok_or_else(|| {
        ApiError::invalid(
            format!("{field}.position"),
            format!("joint '{joint}': missing"),
        )
    })?;
    let p = limits
        .position(to_server.point(Vec3::new(p.x, p.y, p.z)))
        .map_err(|e| {
            ApiError::invalid(
                format!("{field}.position"),
                format!("joint '{joint}': {e} (metres, glTF frame)"),
            )
        })?;
    let q = t.rotation.as_ref().ok_or_else(|| {
        ApiError::invalid(
            format!("{field}.rotation"),
            format!("joint '{joint}': missing"),
        )
    })?;
    let q = limits
        .rotation(Quat::from_xyzw(q.x, q.y, q.z, q.w))
        .map_err(|e| {
            ApiError::invalid(format!("{field}.rotation"), format!("joint '{joint}': {e}"))
        })?;
    Ok((p, to_server.rotation(q)))
}

type Rig = (Vec<String>, Vec<Option<usize>>, Vec<(Vec3, Quat)>);

/// The canonical skeleton as a client rig: names, parents, the rest T-pose facing +Z.
fn canonical_rig() -> Rig {
    let skel = Skeleton::default();
    let g = skel.forward(&skel.rest_pose());
    (
        Joint::NAMES.iter().map(|s| s.to_string()).collect(),
        Joint::ALL
            .iter()
            .map(|j| j.parent().map(Joint::index))
            .collect(),
        g.positions.iter().map(|&p| (p, Quat::IDENTITY)).collect(),
    )
}

/// A `Skeleton.bvh_header` as a client rig, OFFSETs in the client's coordinates.
fn bvh_rig(s: &proto::Skeleton, to_server: Conversion, field: &str) -> Result<Rig, ApiError> {
    let field = format!("{field}.bvh_header");
    if !(s.joint_names.is_empty() && s.parents.is_empty() && s.bind.is_empty()) {
        return Err(ApiError::invalid(
            field,
            "give the skeleton either as bvh_header or as joint_names, parents and bind",
        ));
    }
    let header = s.bvh_header.split("\nMOTION").next().unwrap_or_default();
    let text = format!("{header}\nMOTION\nFrames: 0\nFrame Time: 0.0333333\n");
    let file = crate::motion::bvh::parse(&field, &text)
        .map_err(|e| ApiError::invalid(&field, e.to_string()))?;
    if file.joints.len() > MAX_JOINTS {
        return Err(ApiError::invalid(
            field,
            format!(
                "{} joints is over the limit of {MAX_JOINTS}",
                file.joints.len()
            ),
        ));
    }
    let clip = MotionClip::from_bvh(&file, &BvhImport::METRES);
    let bind = clip
        .bind
        .iter()
        .map(|&(p, q)| (to_server.point(p), to_server.rotation(q)))
        .collect();
    Ok((clip.joint_names, clip.parents, bind))
}

/// A hierarchy error naming the joint's entry: `parents[i]`, or the bind position of a bone
/// too short.
fn hierarchy_error(e: &HierarchyError, field: &str) -> ApiError {
    let path = match (e, e.joint()) {
        (HierarchyError::BoneLength { .. }, Some(i)) => format!("{field}.bind[{i}].position"),
        (_, Some(i)) => format!("{field}.parents[{i}]"),
        (_, None) => format!("{field}.parents"),
    };
    ApiError::invalid(path, e.to_string())
}

fn client_rig(
    s: &proto::Skeleton,
    to_server: Conversion,
    limits: &MotionLimits,
    field: &str,
) -> Result<Rig, ApiError> {
    if !s.bvh_header.is_empty() {
        return bvh_rig(s, to_server, field);
    }
    let n = s.joint_names.len();
    if n == 0 || n > MAX_JOINTS {
        return Err(ApiError::invalid(
            format!("{field}.joint_names"),
            format!("expected 1 to {MAX_JOINTS} joints, got {n}"),
        ));
    }
    if s.parents.len() != n {
        return Err(ApiError::invalid(
            format!("{field}.parents"),
            format!(
                "expected {n} entries (one per joint name), got {}",
                s.parents.len()
            ),
        ));
    }
    if s.bind.len() != n {
        return Err(ApiError::invalid(
            format!("{field}.bind"),
            format!(
                "expected {n} transforms (one per joint name), got {}",
                s.bind.len()
            ),
        ));
    }
    let parents =
        hierarchy::parents_from_wire(&s.parents).map_err(|e| hierarchy_error(&e, field))?;
    let mut bind = Vec::with_capacity(n);
    for (i, t) in s.bind.iter().enumerate() {
        let at = Indexed(field, "bind", i);
        bind.push(transform(t, to_server, limits, at, &s.joint_names[i])?);
    }
    Ok((s.joint_names.clone(), parents, bind))
}

fn v3(v: Vec3) -> proto::Vec3 {
    proto::Vec3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn quat(q: Quat) -> proto::Quat {
    proto::Quat {
        x: q.x,
        y: q.y,
        z: q.z,
        w: q.w,
    }
}

fn micros(d: std::time::Duration) -> u32 {
    u32::try_from(d.as_micros()).unwrap_or(u32::MAX)
}

/// Contacts per effector.
pub fn contacts(c: &crate::sensing::contact::ContactLabels) -> Vec<proto::Contact> {
    Effector::ALL
        .iter()
        .map(|e| proto::Contact {
            effector: e.name().to_string(),
            label: label_to_proto(c.furniture[e.index()]) as i32,
        })
        .collect()
}

/// Scene info for the wire.
pub fn scene_info(scene: &crate::scene::Scene) -> proto::SceneInfo {
    let s = scene.stats();
    let v = v3;
    proto::SceneInfo {
        id: scene.id().to_string(),
        meshes: s.meshes as u32,
        triangles: s.triangles as u64,
        degenerate_skipped: s.degenerate_skipped as u64,
        primitives_skipped: s.primitives_skipped as u64,
        bounds_min: scene.bounds().map(|b| v(b.0)),
        bounds_max: scene.bounds().map(|b| v(b.1)),
        labels: super::cache::furniture_labels(scene)
            .map(|l| label_to_proto(l) as i32)
            .collect(),
    }
}

/// A step's output in the client's coordinate system.
pub fn encode_frame(out: &StepOutput, c: &Conversion, t: FrameTimes) -> proto::RetargetedFrame {
    let root_q = out.root.rotation();
    proto::RetargetedFrame {
        index: out.index,
        hips: Some(v3(c.point(out.pose.hips))),
        local_rotations: out
            .pose
            .rotations
            .iter()
            .map(|&q| quat(c.rotation(q)))
            .collect(),
        world: (0..JOINT_COUNT)
            .map(|i| proto::Transform {
                position: Some(v3(c.point(out.global.positions[i]))),
                rotation: Some(quat(c.rotation(out.global.rotations[i]))),
            })
            .collect(),
        key_pose: out
            .key_pose
            .joints
            .iter()
            .map(|f| proto::JointFrame {
                position: Some(v3(c.point(f.position))),
                up: Some(v3(c.vector(f.up))),
                forward: Some(v3(c.vector(f.forward))),
            })
            .collect(),
        root: Some(proto::Root {
            position: Some(v3(c.point(out.root.position))),
            rotation: Some(quat(c.rotation(root_q))),
        }),
        source_contacts: contacts(&out.source_contacts),
        remapped_contacts: contacts(&out.remapped),
        rig: None,
        resume_token: String::new(),
        timings: Some(proto::StageTimings {
            sensing_us: micros(t.sensing),
            inference_us: micros(t.inference),
            solve_us: micros(t.solve),
            total_us: micros(t.total),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rest_frame(coords: CoordinateSystem) -> Vec<proto::Transform> {
        let skel = Skeleton::default();
        let g = skel.forward(&skel.rest_pose());
        let back = coords.from_server();
        (0..JOINT_COUNT)
            .map(|i| proto::Transform {
                position: Some(v3(back.point(g.positions[i]))),
                rotation: Some(quat(back.rotation(g.rotations[i]))),
            })
            .collect()
    }

    /// Floats as a client may send them: ordinary, huge, tiny, NaN and infinite.
    fn wire_float() -> impl proptest::strategy::Strategy<Value = f32> {
        use proptest::prelude::*;
        prop_oneof![
            4 => -2.0f32..2.0,
            1 => prop::sample::select(vec![
                f32::NAN, f32::INFINITY, -f32::INFINITY, 1e30, -1e30, 1e5, 0.0, f32::MIN_POSITIVE,
            ]),
            1 => any::<f32>(),
        ]
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(
            crate::motion::proptest_cases(1024),
        ))]
        /// A rest frame with random joints overwritten: the decoder answers a pose inside the
        /// limits or an error naming one joint, never a panic.
        #[test]
        fn stream_frames_decode_or_name_a_joint(
            edits in proptest::collection::vec(
                (0..JOINT_COUNT, proptest::array::uniform7(wire_float())), 1..4),
        ) {
            let mut d = FrameDecoder::new(
                None, CoordinateSystem::Unreal, MotionLimits::default(), "start.skeleton",
            ).unwrap();
            let mut joints = rest_frame(CoordinateSystem::Unreal);
            for (j, v) in edits {
                joints[j] = proto::Transform {
                    position: Some(proto::Vec3 { x: v[0], y: v[1], z: v[2] }),
                    rotation: Some(proto::Quat { x: v[3], y: v[4], z: v[5], w: v[6] }),
                };
            }
            match d.decode(&joints, "frame") {
                Ok(pose) => {
                    proptest::prop_assert!(pose.hips.is_finite());
                    proptest::prop_assert!(pose.hips.abs().max_element() <= 1000.0);
                    proptest::prop_assert!(pose.rotations.iter().all(|q| q.is_finite()));
                }
                Err(e) => {
                    let f = e.field.unwrap_or_default();
                    proptest::prop_assert!(f.starts_with("frame.joints["), "{}", f);
                }
            }
        }
    }

    #[test]
    fn canonical_frames_decode_in_every_coordinate_system() {
        for cs in [
            CoordinateSystem::Gltf,
            CoordinateSystem::Unity,
            CoordinateSystem::Unreal,
        ] {
            let mut d =
                FrameDecoder::new(None, cs, MotionLimits::default(), "start.skeleton").unwrap();
            let pose = d.decode(&rest_frame(cs), "frame").unwrap();
            let skel = Skeleton::default();
            assert!(
                (pose.hips - skel.rest_pose().hips).length() < 1e-4,
                "{cs:?}"
            );
            for q in pose.rotations {
                assert!(q.dot(Quat::IDENTITY).abs() > 1.0 - 1e-4, "{cs:?}: {q}");
            }
        }
    }

    #[test]
    fn bad_frames_name_the_field() {
        let mut d = FrameDecoder::new(
            None,
            CoordinateSystem::Gltf,
            MotionLimits::default(),
            "start.skeleton",
        )
        .unwrap();
        let mut f = rest_frame(CoordinateSystem::Gltf);
        f[3].position.as_mut().unwrap().y = f32::NAN;
        let e = d.decode(&f, "frame").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("frame.joints[3].position"));
        assert!(e.message.contains("Spine2"), "{}", e.message);
        let e = d.decode(&f[..5], "frame").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("frame.joints"));
        let mut f = rest_frame(CoordinateSystem::Gltf);
        f[0].rotation = Some(proto::Quat::default());
        let e = d.decode(&f, "frame").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("frame.joints[0].rotation"));
    }

    #[test]
    fn unknown_enum_values_are_invalid() {
        let e = coordinate_system(7, "start.coordinate_system").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("start.coordinate_system"));
        assert!(label_from_proto(42, "x").is_err());
    }

    /// A horizontal square (a seat) of side 0.5 m centred on `centre`, in an engine's axes and
    /// unit, its one triangle pair facing the engine's up (numeric normal along `up`).
    fn seat(centre: Vec3, up: Vec3, unit: f32) -> proto::Mesh {
        let (a, b) = if up == Vec3::Y {
            (Vec3::X, Vec3::Z)
        } else {
            (Vec3::X, Vec3::Y)
        };
        // Order the corners so (c1 − c0) × (c2 − c0) is +up.
        let (a, b) = if a.cross(b).dot(up) > 0.0 {
            (a, b)
        } else {
            (b, a)
        };
        let h = 0.25 / unit;
        let c = [
            centre - a * h - b * h,
            centre + a * h - b * h,
            centre + a * h + b * h,
            centre - a * h + b * h,
        ];
        proto::Mesh {
            name: "seat".into(),
            label: proto::Label::Chair as i32,
            positions: c.iter().flat_map(|v| v.to_array()).collect(),
            indices: vec![0, 1, 2, 0, 2, 3],
        }
    }

    #[test]
    fn scenes_and_poses_authored_in_an_engine_land_together() {
        // Per engine: its forward and up axes, metres per unit, and where forward lands in
        // glTF (Unity: glTFast's mirror keeps +Z; Unreal: Epic's exporter keeps +X).
        let cases = [
            (CoordinateSystem::Gltf, Vec3::Z, Vec3::Y, 1.0, Vec3::Z),
            (CoordinateSystem::Unity, Vec3::Z, Vec3::Y, 1.0, Vec3::Z),
            (CoordinateSystem::Unreal, Vec3::X, Vec3::Z, 0.01, Vec3::X),
        ];
        for (cs, forward, up, unit, gltf_forward) in cases {
            let to = cs.to_server();
            // A character at the origin turned 0° and 90° about the engine's up axis (the
            // engines' yaw), a chair 1 m in front of it.
            for yaw in [0.0f32, 90.0] {
                let q = Quat::from_axis_angle(up, yaw.to_radians());
                let facing = q * forward;
                let u = proto::SceneUpload {
                    content: Some(proto::scene_upload::Content::Meshes(proto::SceneMeshes {
                        meshes: vec![seat(facing / unit, up, unit)],
                    })),
                    coordinate_system: match cs {
                        CoordinateSystem::Gltf => proto::CoordinateSystem::Gltf,
                        CoordinateSystem::Unity => proto::CoordinateSystem::Unity,
                        CoordinateSystem::Unreal => proto::CoordinateSystem::Unreal,
                    } as i32,
                };
                let Upload::Meshes(meshes) = upload(&u, "scene").unwrap() else {
                    panic!("meshes")
                };
                let m = &meshes[0];
                let centre = m.positions.iter().sum::<Vec3>() / m.positions.len() as f32;
                // The character's forward, converted as a pose's rotation and axis.
                let f = to.rotation(q) * to.vector(forward);
                assert!(
                    (centre - f).length() < 1e-5,
                    "{cs:?} {yaw}°: {centre} vs {f}"
                );
                assert!((centre.length() - 1.0).abs() < 1e-5, "{cs:?}: 1 m in front");
                if yaw == 0.0 {
                    assert!((f - gltf_forward).length() < 1e-6, "{cs:?}: {f}");
                }
                // Still a seat facing up, winding and all.
                for t in &m.triangles {
                    let [a, b, c] = t.map(|i| m.positions[i as usize]);
                    let n = (b - a).cross(c - a).normalize();
                    assert!((n - Vec3::Y).length() < 1e-5, "{cs:?}: normal {n}");
                }
            }
        }
    }

    #[test]
    fn files_keep_their_own_convention() {
        let u = proto::SceneUpload {
            content: Some(proto::scene_upload::Content::File(proto::SceneFile {
                data: vec![1u8].into(),
                ..Default::default()
            })),
            coordinate_system: proto::CoordinateSystem::Unreal as i32,
        };
        let e = upload(&u, "scene").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("scene.coordinate_system"));
    }

    #[test]
    fn options_map_onto_session_options() {
        let (a, b) = (Arc::new(Scene::empty()), Arc::new(Scene::empty()));
        let o = proto::RetargetOptions {
            method: "paper".into(),
            sample: true,
            ..Default::default()
        };
        let c = session_config(a.clone(), b.clone(), 30.0, Some(&o), Some(1.6)).unwrap();
        assert_eq!(c.method, Method::Paper);
        assert_eq!(c.seed, Some(0), "sample with seed 0");
        assert_eq!(c.height, 1.6, "measured height when none is given");
        let c = session_config(a.clone(), b.clone(), 30.0, None, None).unwrap();
        assert_eq!((c.method, c.seed), (Method::Faithful, None));
        assert_eq!(c.height, crate::skeleton::DEFAULT_HEIGHT);
        let o = proto::RetargetOptions {
            seed: 7,
            height: 1.7,
            ..Default::default()
        };
        let c = session_config(a.clone(), b.clone(), 30.0, Some(&o), Some(1.6)).unwrap();
        assert_eq!((c.seed, c.height), (Some(7), 1.7));
        let o = proto::RetargetOptions {
            method: "best".into(),
            ..Default::default()
        };
        // Placed in `RetargetStart` by the transport's one mapping.
        let at_start = |e: RetargetError| errors::retarget(&e, errors::Frames::Clip).field;
        let e = session_config(a.clone(), b.clone(), 30.0, Some(&o), None)
            .err()
            .unwrap();
        assert_eq!(at_start(e).as_deref(), Some("start.options.method"));
        let tuned = |json: &str| proto::RetargetOptions {
            tuning: json.into(),
            ..Default::default()
        };
        let c = session_config(
            a.clone(),
            b.clone(),
            30.0,
            Some(&tuned(r#"{"reach_share": 1}"#)),
            None,
        );
        assert_eq!(c.unwrap().tuning.reach_share, 1.0);
        for (json, field) in [
            (r#"{"reach_share": 2}"#, "start.options.tuning.reach_share"),
            (r#"{"reach": 1}"#, "start.options.tuning"),
        ] {
            let e = session_config(a.clone(), b.clone(), 30.0, Some(&tuned(json)), None);
            assert_eq!(at_start(e.err().unwrap()).as_deref(), Some(field), "{json}");
        }
        let e = session_config(a, b, 5.0, None, None).err().unwrap();
        assert_eq!(at_start(e).as_deref(), Some("start.fps"));
        assert_eq!(plausible_height(0.017), None);
        assert_eq!(plausible_height(1.75), Some(1.75));
    }

    #[test]
    fn client_skeleton_checks() {
        let s = proto::Skeleton {
            joint_names: vec!["Hips".into(), "Spine".into()],
            parents: vec![-1],
            bind: vec![],
            joint_map: Default::default(),
            bvh_header: String::new(),
        };
        let e = FrameDecoder::new(
            Some(&s),
            CoordinateSystem::Gltf,
            MotionLimits::default(),
            "start.skeleton",
        )
        .err()
        .unwrap();
        assert_eq!(e.field.as_deref(), Some("start.skeleton.parents"));
    }

    /// A BVH header is the same skeleton as its joints given one by one.
    #[test]
    fn a_bvh_header_gives_the_skeleton_of_its_joints() {
        let text = include_str!("../../assets/real/mocapbank_sit.bvh");
        let file = crate::motion::bvh::parse("sit", text).unwrap();
        let clip = MotionClip::from_bvh(&file, &BvhImport::METRES);
        let explicit = proto::Skeleton {
            joint_names: clip.joint_names.clone(),
            parents: clip
                .parents
                .iter()
                .map(|p| p.map_or(-1, |p| p as i32))
                .collect(),
            bind: clip
                .bind
                .iter()
                .map(|&(p, _)| proto::Transform {
                    position: Some(v3(p)),
                    rotation: Some(quat(Quat::IDENTITY)),
                })
                .collect(),
            ..Default::default()
        };
        let header = proto::Skeleton {
            bvh_header: text.to_string(),
            ..Default::default()
        };
        let cs = CoordinateSystem::Gltf;
        let a = FrameDecoder::new(Some(&explicit), cs, MotionLimits::default(), "s").unwrap();
        let b = FrameDecoder::new(Some(&header), cs, MotionLimits::default(), "s").unwrap();
        assert_eq!(a.setup(), b.setup());
        // Both at once is refused, naming the header.
        let both = proto::Skeleton {
            bvh_header: text.to_string(),
            ..explicit
        };
        let e = FrameDecoder::new(Some(&both), cs, MotionLimits::default(), "s")
            .err()
            .unwrap();
        assert_eq!(e.field.as_deref(), Some("s.bvh_header"));
        let bad = proto::Skeleton {
            bvh_header: "HIERARCHY\nROOT".into(),
            ..Default::default()
        };
        let e = FrameDecoder::new(Some(&bad), cs, MotionLimits::default(), "s")
            .err()
            .unwrap();
        assert_eq!(e.field.as_deref(), Some("s.bvh_header"));
    }

    /// `joint_map` reads client name → canonical name, as `--joint SRC=CANONICAL` does.
    #[test]
    fn joint_map_reads_client_name_to_canonical() {
        let (mut names, parents, bind) = canonical_rig();
        names[Joint::Head.index()] = "skull".into();
        let skeleton = |map: &[(&str, &str)]| proto::Skeleton {
            joint_names: names.clone(),
            parents: parents.iter().map(|p| p.map_or(-1, |p| p as i32)).collect(),
            bind: bind
                .iter()
                .map(|&(p, q)| proto::Transform {
                    position: Some(v3(p)),
                    rotation: Some(quat(q)),
                })
                .collect(),
            joint_map: map
                .iter()
                .map(|&(k, v)| (k.to_string(), v.to_string()))
                .collect(),
            bvh_header: String::new(),
        };
        let new = |s: &proto::Skeleton| {
            FrameDecoder::new(
                Some(s),
                CoordinateSystem::Gltf,
                MotionLimits::default(),
                "start.skeleton",
            )
        };
        let e = new(&skeleton(&[])).err().unwrap();
        assert_eq!(e.field.as_deref(), Some("start.skeleton.joint_names"));
        assert!(e.message.contains("Head"), "{}", e.message);
        assert!(new(&skeleton(&[("skull", "head")])).is_ok());
        let e = new(&skeleton(&[("Head", "skull")])).err().unwrap();
        assert_eq!(e.field.as_deref(), Some("start.skeleton.joint_map"));
        assert!(
            e.message.contains("`skull` is not a canonical joint"),
            "{}",
            e.message
        );
    }
}
