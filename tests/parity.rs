//! One BVH clip through every interface: the `retarget` CLI (`--json`), the gRPC `Retarget`
//! stream, `RetargetClip`, `POST /v1/retarget` and `retarget::Session` in this process. All
//! build their session through `SessionOptions` with nothing but the clip given (height
//! measured from the bind pose, fps from the clip, every other option at its default), so the
//! retargeted world joint positions must agree to 0.1 mm.
//!
//! The gRPC client sends the BVH rig as any client would: joint names, parents and bind pose,
//! the BVH's End Sites as leaf joints (a rig's head-top bone), world transforms per frame.

mod common;

use common::rig::{fixture, put_scene, rig_of, scene_id};
use common::{Server, models_dir, run_ok};
use glam::Vec3;
use interfacerays::motion::bvh::{self, BvhImport};
use interfacerays::motion::clip::MotionClip;
use interfacerays::server::proto;
use interfacerays::skeleton::JOINT_COUNT;
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

/// Frames of the clip used (enough to sit down part way; short for a debug build).
const FRAMES: usize = 75;
/// Largest allowed distance between two interfaces' joint positions, metres.
const TOLERANCE: f32 = 1e-4;
/// The same for answers on the client's rig against the CLI's BVH, whose channels are written
/// with 6 decimals (of degrees: 1e-6° over a 1 m chain is far below this).
const RIG_TOLERANCE: f32 = 1e-4;

type World = Vec<[Vec3; JOINT_COUNT]>;

/// World joint positions of a motion JSON clip (forward kinematics on its own skeleton).
fn world_of_json(text: &str) -> World {
    let c = interfacerays::motion::json::read(text).expect("motion JSON");
    c.poses
        .iter()
        .map(|p| c.skeleton.forward(p).positions)
        .collect()
}

fn world_of_frames(frames: &[proto::RetargetedFrame]) -> World {
    frames
        .iter()
        .map(|f| {
            assert_eq!(f.world.len(), JOINT_COUNT);
            std::array::from_fn(|i| {
                let p = f.world[i].position.as_ref().unwrap();
                Vec3::new(p.x, p.y, p.z)
            })
        })
        .collect()
}

/// Largest joint distance between two clips, with where.
fn worst(a: &World, b: &World) -> (f32, usize, usize) {
    assert_eq!(a.len(), b.len(), "frame counts");
    let mut w = (0.0f32, 0, 0);
    for (f, (fa, fb)) in a.iter().zip(b).enumerate() {
        for j in 0..JOINT_COUNT {
            // NaN counts as the worst.
            let d = fa[j].distance(fb[j]);
            let d = if d.is_nan() { f32::INFINITY } else { d };
            if d > w.0 {
                w = (d, f, j);
            }
        }
    }
    w
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_interface_retargets_a_bvh_clip_to_the_same_poses() {
    parity(None).await;
}

/// The same frames played at 60 FPS: every interface converts the rate inside the session.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_interface_retargets_a_60_fps_clip_to_the_same_poses() {
    parity(Some(1.0 / 60.0)).await;
}

/// `frame_time`: replaces the clip's own (seconds per frame).
async fn parity(frame_time: Option<f64>) {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).display().to_string();
    let fx = fixture(dir.path(), FRAMES);
    let mut text = fx.bvh.clone();
    if let Some(t) = frame_time {
        text = text
            .lines()
            .map(|l| match l.trim_start().starts_with("Frame Time:") {
                true => format!("Frame Time: {t:.7}\n"),
                false => format!("{l}\n"),
            })
            .collect();
    }
    std::fs::write(p("clip.bvh"), &text).unwrap();
    let file = bvh::parse("clip.bvh", &text).unwrap();
    assert_eq!(file.frames.len(), FRAMES);
    if let Some(t) = frame_time {
        assert!(
            (file.fps() - 1.0 / t as f32).abs() < 1e-2,
            "{} FPS",
            file.fps()
        );
    }
    let (source_glb, target_glb) = (fx.source_glb, fx.target_glb);

    // The CLI: the reference.
    run_ok(&[
        "retarget",
        "--source-clip",
        &p("clip.bvh"),
        "--source-scene",
        &p("source.glb"),
        "--target-scene",
        &p("target.glb"),
        "--out",
        &p("out.bvh"),
        "--json",
        &p("out.json"),
        "--quiet",
    ]);
    let cli = world_of_json(&std::fs::read_to_string(p("out.json")).unwrap());
    assert_eq!(cli.len(), FRAMES);
    let height =
        interfacerays::motion::json::read(&std::fs::read_to_string(p("out.json")).unwrap())
            .unwrap()
            .skeleton
            .height;
    assert!(
        height != interfacerays::skeleton::DEFAULT_HEIGHT,
        "the clip's height is measured, not defaulted"
    );

    // `retarget::Session` here, through the options every interface fills.
    let local = {
        use interfacerays::scene::import::{Format, ImportOptions, load_bytes};
        let scene = |b: &[u8]| {
            std::sync::Arc::new(load_bytes("x", b, Format::Glb, &ImportOptions::default()).unwrap())
        };
        let import = BvhImport::CENTIMETRES;
        let clip = MotionClip::from_bvh(&file, &import);
        let map = clip.joint_map(&Default::default()).unwrap();
        let cfg = interfacerays::retarget::SessionOptions {
            height: interfacerays::server::wire::bvh_height(&file, &import),
            fps: Some(file.fps()),
            ..Default::default()
        }
        .build(scene(&source_glb), scene(&target_glb))
        .unwrap();
        assert_eq!(cfg.height, height);
        let models = interfacerays::infer::Models::load(
            &models_dir(),
            &interfacerays::infer::Backend::Tract,
        )
        .unwrap();
        let out = interfacerays::retarget::retarget_clip(
            cfg,
            &clip.to_canonical_poses(&map),
            &models,
            |_, _| {},
        )
        .unwrap();
        out.iter().map(|o| o.global.positions).collect::<World>()
    };

    let server = Server::start(&[]);
    let mut c = server.client().await;
    let source = put_scene(&mut c, &source_glb).await;
    let target = put_scene(&mut c, &target_glb).await;
    let rig = rig_of(&file);
    let start = proto::RetargetStart {
        source: scene_id(&source),
        target: scene_id(&target),
        skeleton: Some(rig.skeleton.clone()),
        coordinate_system: proto::CoordinateSystem::Gltf as i32,
        fps: rig.fps,
        options: None,
        api_key: String::new(),
        resume_token: String::new(),
    };

    // The gRPC stream.
    let stream = {
        let (tx, rx) = mpsc::channel(FRAMES + 1);
        tx.send(proto::RetargetRequest {
            message: Some(proto::retarget_request::Message::Start(start.clone())),
        })
        .await
        .unwrap();
        for (i, joints) in rig.frames.iter().enumerate() {
            tx.send(proto::RetargetRequest {
                message: Some(proto::retarget_request::Message::Frame(
                    proto::SourceFrame {
                        index: i as u64,
                        joints: joints.clone(),
                    },
                )),
            })
            .await
            .unwrap();
        }
        drop(tx);
        let mut rx = c
            .retarget(ReceiverStream::new(rx))
            .await
            .unwrap()
            .into_inner();
        let mut frames = Vec::new();
        while let Some(m) = rx.message().await.expect("stream ends OK") {
            if let Some(proto::retarget_response::Message::Frame(f)) = m.message {
                assert_eq!(f.index, frames.len() as u64);
                frames.push(f);
            }
        }
        frames
    };
    let stream_rig = stream;
    let stream = world_of_frames(&stream_rig);

    // RetargetClip.
    let clip = {
        let r = c
            .retarget_clip(rig.clip_request(start.clone()))
            .await
            .unwrap()
            .into_inner();
        world_of_frames(&r.frames)
    };

    // REST, BVH in, motion JSON out.
    let rest = {
        let r = reqwest::Client::new()
            .post(format!(
                "{}/v1/retarget?source={source}&target={target}",
                server.http
            ))
            .header("content-type", "application/x-bvh")
            .body(text.clone())
            .send()
            .await
            .unwrap();
        assert_eq!(r.status(), 200);
        world_of_json(&r.text().await.unwrap())
    };

    // REST, BVH in and out: the body's own rig, the very file the CLI wrote.
    let rest_bvh = reqwest::Client::new()
        .post(format!(
            "{}/v1/retarget?source={source}&target={target}",
            server.http
        ))
        .header("content-type", "application/x-bvh")
        .header("accept", "application/x-bvh")
        .body(text.clone())
        .send()
        .await
        .unwrap();
    assert_eq!(rest_bvh.status(), 200);
    let cli_bvh = std::fs::read_to_string(p("out.bvh")).unwrap();
    assert!(
        rest_bvh.text().await.unwrap() == cli_bvh,
        "POST /v1/retarget (Accept: BVH) differs from the CLI's BVH"
    );

    // The stream's answers on the client's rig (`RetargetedFrame.rig`), against the CLI's BVH
    // on the input rig: the BVH writer and the rig poser are separate implementations.
    let written = MotionClip::from_bvh(
        &bvh::parse("out.bvh", &cli_bvh).unwrap(),
        &BvhImport::CENTIMETRES,
    );
    let mut rig_worst = 0.0f32;
    for (f, answer) in stream_rig.iter().enumerate() {
        let rig = answer.rig.as_ref().expect("an answer on the client's rig");
        assert_eq!(rig.world.len(), rig_of(&file).skeleton.joint_names.len());
        assert_eq!(rig.local_rotations.len(), rig.world.len());
        for (i, &(want, _)) in written.frames[f].iter().enumerate() {
            let got = rig.world[i].position.as_ref().unwrap();
            rig_worst = rig_worst.max(want.distance(Vec3::new(got.x, got.y, got.z)));
        }
    }
    eprintln!(
        "parity: gRPC answers on the client's rig vs the CLI's BVH: worst joint {rig_worst:.2e} m"
    );
    assert!(
        rig_worst <= RIG_TOLERANCE,
        "rig answers differ by {rig_worst} m"
    );

    for (name, other) in [
        ("Session", &local),
        ("gRPC Retarget", &stream),
        ("RetargetClip", &clip),
        ("POST /v1/retarget", &rest),
    ] {
        let (d, f, j) = worst(&cli, other);
        eprintln!(
            "parity at {} FPS: {name} vs the CLI: worst joint {d:.2e} m",
            file.fps()
        );
        assert!(
            d <= TOLERANCE,
            "{name} differs from the CLI by {d} m (frame {f}, joint {})",
            interfacerays::skeleton::Joint::NAMES[j]
        );
    }
}

/// A floor with nothing to sit on, as OBJ.
const FLOOR_OBJ: &str = "o floor\nv -5 0 -5\nv 5 0 -5\nv 5 0 5\nv -5 0 5\nf 1 3 2\nf 1 4 3\n";

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_sitter_without_a_seat_gets_the_same_warning_on_every_interface() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).display().to_string();
    // Long enough to be seated for a while.
    let fx = fixture(dir.path(), 240);
    std::fs::write(p("clip.bvh"), &fx.bvh).unwrap();
    std::fs::write(p("floor.obj"), FLOOR_OBJ).unwrap();
    std::fs::write(p("target.glb"), &fx.target_glb).unwrap();
    let out = std::process::Command::new(common::bin())
        .args([
            "retarget",
            "--source-clip",
            &p("clip.bvh"),
            "--source-scene",
        ])
        .args([&p("floor.obj"), "--target-scene", &p("target.glb")])
        .args(["--out", &p("out.bvh"), "--quiet", "--models"])
        .arg(models_dir())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    let cli = stderr
        .lines()
        .find_map(|l| l.strip_prefix("warning: "))
        .expect("the CLI warns")
        .to_string();
    assert!(cli.contains("no surface under it"), "{cli}");

    let server = Server::start(&[]);
    let mut c = server.client().await;
    let source = put_scene(&mut c, FLOOR_OBJ.as_bytes()).await;
    let target = put_scene(&mut c, &fx.target_glb).await;
    let r = reqwest::Client::new()
        .post(format!(
            "{}/v1/retarget?source={source}&target={target}",
            server.http
        ))
        .header("content-type", "application/x-bvh")
        .body(fx.bvh.clone())
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let header = r.headers()["warning"].to_str().unwrap().to_string();
    assert_eq!(header, format!("199 interfacerays \"{cli}\""));

    let rig = rig_of(&bvh::parse("clip.bvh", &fx.bvh).unwrap());
    let start = proto::RetargetStart {
        source: scene_id(&source),
        target: scene_id(&target),
        skeleton: Some(rig.skeleton.clone()),
        fps: rig.fps,
        ..Default::default()
    };
    let clip = c
        .retarget_clip(rig.clip_request(start))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(clip.warnings, vec![cli]);
}
