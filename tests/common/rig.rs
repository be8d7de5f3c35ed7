//! A BVH clip as a gRPC client sends it, and the synthesized scenes the stream tests use.

use glam::{Quat, Vec3};
use interfacerays::motion::bvh::{self, BvhImport};
use interfacerays::motion::clip::MotionClip;
use interfacerays::retarget::{SessionConfig, SessionOptions};
use interfacerays::scene::import::{Format, ImportOptions, load_bytes};
use interfacerays::server::proto;
use interfacerays::skeleton::Pose;
use std::path::Path;
use std::sync::Arc;

/// The first `n` frames of a BVH file (the text after `Frame Time:` is one line per frame).
pub fn truncate_bvh(text: &str, n: usize) -> String {
    let mut out = String::new();
    let mut motion = None;
    for line in text.lines() {
        match motion {
            None => {
                if line.trim_start().starts_with("Frames:") {
                    out.push_str(&format!("Frames: {n}\n"));
                    continue;
                }
                if line.trim_start().starts_with("Frame Time:") {
                    motion = Some(0);
                }
                out.push_str(line);
                out.push('\n');
            }
            Some(k) if k < n && !line.trim().is_empty() => {
                out.push_str(line);
                out.push('\n');
                motion = Some(k + 1);
            }
            Some(_) => {}
        }
    }
    out
}

pub fn transform(p: Vec3, q: Quat) -> proto::Transform {
    proto::Transform {
        position: Some(proto::Vec3 {
            x: p.x,
            y: p.y,
            z: p.z,
        }),
        rotation: Some(proto::Quat {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        }),
    }
}

/// The BVH rig as a gRPC client sends it: its joints, then one leaf joint per End Site.
pub struct Rig {
    pub skeleton: proto::Skeleton,
    pub frames: Vec<Vec<proto::Transform>>,
    pub fps: f32,
}

pub fn rig_of(file: &bvh::BvhFile) -> Rig {
    let import = BvhImport::CENTIMETRES;
    let clip = MotionClip::from_bvh(file, &import);
    // End Sites: (parent joint, offset in metres in the parent's frame).
    let ends: Vec<(usize, Vec3)> = file
        .joints
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.end_site.map(|e| (i, e * import.scale)))
        .collect();
    let with_ends = |pose: &[(Vec3, Quat)]| -> Vec<proto::Transform> {
        let mut out: Vec<_> = pose.iter().map(|&(p, q)| transform(p, q)).collect();
        for &(i, e) in &ends {
            let (p, q) = pose[i];
            out.push(transform(p + q * e, q));
        }
        out
    };
    let mut names = clip.joint_names.clone();
    let mut parents: Vec<i32> = clip
        .parents
        .iter()
        .map(|p| p.map_or(-1, |p| p as i32))
        .collect();
    for &(i, _) in &ends {
        names.push(format!("{}.end_site", clip.joint_names[i]));
        parents.push(i as i32);
    }
    Rig {
        skeleton: proto::Skeleton {
            joint_names: names,
            parents,
            bind: with_ends(&clip.bind),
            joint_map: Default::default(),
            bvh_header: String::new(),
        },
        frames: clip.frames.iter().map(|f| with_ends(f)).collect(),
        fps: clip.fps,
    }
}

pub fn scene_id(id: &str) -> Option<proto::SceneRef> {
    Some(proto::SceneRef {
        scene: Some(proto::scene_ref::Scene::Id(id.to_string())),
    })
}

impl Rig {
    /// The whole clip as one RetargetClip request.
    pub fn clip_request(&self, start: proto::RetargetStart) -> proto::RetargetClipRequest {
        proto::RetargetClipRequest {
            start: Some(start),
            frames: self
                .frames
                .iter()
                .enumerate()
                .map(|(i, j)| proto::SourceFrame {
                    index: i as u64,
                    joints: j.clone(),
                })
                .collect(),
        }
    }
}

/// Uploads a scene file (format sniffed) with PutScene; its content id.
pub async fn put_scene(
    c: &mut proto::retargeter_client::RetargeterClient<tonic::transport::Channel>,
    bytes: &[u8],
) -> String {
    let file = proto::SceneFile {
        data: bytes.to_vec().into(),
        ..Default::default()
    };
    let scene = proto::SceneUpload {
        content: Some(proto::scene_upload::Content::File(file)),
        coordinate_system: 0,
    };
    let r = c.put_scene(proto::PutSceneRequest { scene: Some(scene) });
    r.await.unwrap().into_inner().id
}

/// A sitting clip with its scene, and another chair scene to retarget onto.
pub struct Fixture {
    /// The first `frames` frames of the clip, BVH text.
    pub bvh: String,
    pub source_glb: Vec<u8>,
    pub target_glb: Vec<u8>,
}

/// Synthesizes the fixture into `dir` with the CLI.
pub fn fixture(dir: &Path, frames: usize) -> Fixture {
    let p = |n: &str| dir.join(n).display().to_string();
    super::run_ok(&[
        "synth-clip",
        "--kind",
        "chair",
        "--seed",
        "2",
        "--out",
        &p("full.bvh"),
        "--glb",
        &p("source.glb"),
    ]);
    super::run_ok(&[
        "synth-clip",
        "--kind",
        "chair",
        "--seed",
        "5",
        "--test-split",
        "--out",
        &p("other.bvh"),
        "--glb",
        &p("target.glb"),
    ]);
    let full = std::fs::read_to_string(p("full.bvh")).unwrap();
    Fixture {
        bvh: truncate_bvh(&full, frames),
        source_glb: std::fs::read(p("source.glb")).unwrap(),
        target_glb: std::fs::read(p("target.glb")).unwrap(),
    }
}

/// The fixture as a session's input, built as the server builds one from a BVH upload: the
/// config from the source chair onto the other one, and the clip's canonical poses.
pub fn fixture_session(dir: &Path, frames: usize) -> (SessionConfig, Vec<Pose>) {
    let fx = fixture(dir, frames);
    let file = bvh::parse("clip.bvh", &fx.bvh).unwrap();
    let import = BvhImport::CENTIMETRES;
    let clip = MotionClip::from_bvh(&file, &import);
    let poses = clip.to_canonical_poses(&clip.joint_map(&Default::default()).unwrap());
    let scene =
        |b: &[u8]| Arc::new(load_bytes("x", b, Format::Glb, &ImportOptions::default()).unwrap());
    let cfg = SessionOptions {
        height: interfacerays::server::wire::bvh_height(&file, &import),
        fps: Some(file.fps()),
        ..Default::default()
    }
    .build(scene(&fx.source_glb), scene(&fx.target_glb))
    .unwrap();
    (cfg, poses)
}
