//! The real `interfacerays serve` process on loopback, driven over gRPC (the crate's own
//! generated client) and HTTP: a 300-frame stream, REST round trips in JSON and BVH, bad
//! inputs and their statuses, a client that disconnects, and a SIGTERM drain.
//!
//! The server runs the shipped models (`assets/models`, or `IR_TEST_MODELS`) on the default
//! tract backend; fixtures come from `interfacerays synth-clip`.

mod common;

use common::{Server, bin};
use interfacerays::server::proto::{self, retargeter_client::RetargeterClient};
use interfacerays::skeleton::JOINT_COUNT;
use std::process::Command;
use std::sync::OnceLock;
use std::time::{Duration, Instant};
use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tonic::transport::Channel;

/// Clip + scenes written once per test binary.
struct Fixtures {
    _dir: tempfile::TempDir,
    clip_json: String,
    clip_bvh: String,
    source_glb: Vec<u8>,
    target_glb: Vec<u8>,
}

fn fixtures() -> &'static Fixtures {
    static F: OnceLock<Fixtures> = OnceLock::new();
    F.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let run = |args: &[&str]| {
            let o = Command::new(bin()).args(args).output().unwrap();
            assert!(
                o.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        };
        let p = |n: &str| d.join(n).display().to_string();
        run(&[
            "synth-clip",
            "--kind",
            "chair",
            "--seed",
            "2",
            "--out",
            &p("clip.bvh"),
            "--json",
            &p("clip.json"),
            "--glb",
            &p("source.glb"),
        ]);
        run(&[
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
        Fixtures {
            clip_json: std::fs::read_to_string(d.join("clip.json")).unwrap(),
            clip_bvh: std::fs::read_to_string(d.join("clip.bvh")).unwrap(),
            source_glb: std::fs::read(d.join("source.glb")).unwrap(),
            target_glb: std::fs::read(d.join("target.glb")).unwrap(),
            _dir: dir,
        }
    })
}

fn glb_upload(bytes: &[u8]) -> proto::SceneUpload {
    proto::SceneUpload {
        content: Some(proto::scene_upload::Content::File(proto::SceneFile {
            data: bytes.to_vec().into(),
            ..Default::default()
        })),
        ..Default::default()
    }
}

async fn put(c: &mut RetargeterClient<Channel>, bytes: &[u8]) -> String {
    c.put_scene(proto::PutSceneRequest {
        scene: Some(glb_upload(bytes)),
    })
    .await
    .expect("PutScene")
    .into_inner()
    .id
}

/// The fixture clip as source frames (world transforms of the canonical joints).
fn source_frames() -> (f32, f32, Vec<Vec<proto::Transform>>) {
    let clip = interfacerays::motion::json::read(&fixtures().clip_json).unwrap();
    let frames = clip
        .poses
        .iter()
        .map(|p| {
            let g = clip.skeleton.forward(p);
            (0..JOINT_COUNT)
                .map(|i| proto::Transform {
                    position: Some(proto::Vec3 {
                        x: g.positions[i].x,
                        y: g.positions[i].y,
                        z: g.positions[i].z,
                    }),
                    rotation: Some(proto::Quat {
                        x: g.rotations[i].x,
                        y: g.rotations[i].y,
                        z: g.rotations[i].z,
                        w: g.rotations[i].w,
                    }),
                })
                .collect()
        })
        .collect();
    (clip.fps, clip.skeleton.height, frames)
}

fn by_id(id: &str) -> Option<proto::SceneRef> {
    Some(proto::SceneRef {
        scene: Some(proto::scene_ref::Scene::Id(id.to_string())),
    })
}

fn start_msg(source: &str, target: &str, fps: f32, height: f32) -> proto::RetargetRequest {
    proto::RetargetRequest {
        message: Some(proto::retarget_request::Message::Start(
            proto::RetargetStart {
                source: by_id(source),
                target: by_id(target),
                skeleton: None,
                coordinate_system: proto::CoordinateSystem::Gltf as i32,
                fps,
                options: Some(proto::RetargetOptions {
                    height,
                    ..Default::default()
                }),
                api_key: String::new(),
                resume_token: String::new(),
            },
        )),
    }
}

fn frame_msg(index: u64, joints: Vec<proto::Transform>) -> proto::RetargetRequest {
    proto::RetargetRequest {
        message: Some(proto::retarget_request::Message::Frame(
            proto::SourceFrame { index, joints },
        )),
    }
}

/// An open stream: a sender for requests and the response stream.
struct Stream {
    tx: mpsc::Sender<proto::RetargetRequest>,
    rx: tonic::Streaming<proto::RetargetResponse>,
}

async fn open(c: &mut RetargeterClient<Channel>, first: proto::RetargetRequest) -> Stream {
    let (tx, rx) = mpsc::channel(400);
    tx.send(first).await.unwrap();
    let rx = c
        .retarget(ReceiverStream::new(rx))
        .await
        .expect("stream opens")
        .into_inner();
    Stream { tx, rx }
}

/// The stream's next frame, or the status that ended it.
async fn next_frame(s: &mut Stream) -> Result<Option<proto::RetargetedFrame>, tonic::Status> {
    loop {
        match s.rx.message().await? {
            None => return Ok(None),
            Some(proto::RetargetResponse {
                message: Some(proto::retarget_response::Message::Frame(f)),
            }) => return Ok(Some(f)),
            Some(_) => continue,
        }
    }
}

fn finite(v: &Option<proto::Vec3>) -> bool {
    v.as_ref()
        .is_some_and(|v| v.x.is_finite() && v.y.is_finite() && v.z.is_finite())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn stream_of_300_frames_is_answered_in_order_and_sits_on_the_target_chair() {
    let f = fixtures();
    let server = Server::start(&[]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let info = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(glb_upload(&f.target_glb)),
        })
        .await
        .unwrap()
        .into_inner();
    assert!(
        info.cached,
        "second upload of the same scene is a cache hit"
    );
    let tb = info.info.unwrap();
    let (lo, hi) = (tb.bounds_min.unwrap(), tb.bounds_max.unwrap());

    let (fps, height, frames) = source_frames();
    let n = 300.min(frames.len());
    assert!(n >= 150, "fixture clip too short: {}", frames.len());
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    match s.rx.message().await.unwrap() {
        Some(proto::RetargetResponse {
            message: Some(proto::retarget_response::Message::Started(st)),
        }) => {
            assert_eq!(st.target_scene_id, target);
            assert_eq!(st.joint_names.len(), JOINT_COUNT);
        }
        other => panic!("first response must be `started`: {other:?}"),
    }
    let sender = {
        let tx = s.tx.clone();
        let frames = frames.clone();
        tokio::spawn(async move {
            for (i, j) in frames.into_iter().take(n).enumerate() {
                tx.send(frame_msg(i as u64, j)).await.unwrap();
            }
        })
    };
    let mut seated = 0;
    let mut seated_on_target = 0;
    for i in 0..n {
        let fr = next_frame(&mut s)
            .await
            .expect("no error")
            .expect("a frame");
        assert_eq!(fr.index, i as u64, "responses in order");
        assert_eq!(fr.local_rotations.len(), JOINT_COUNT);
        assert_eq!(fr.world.len(), JOINT_COUNT);
        assert_eq!(fr.key_pose.len(), 15);
        assert!(finite(&fr.hips), "frame {i}: hips not finite");
        assert!(fr.world.iter().all(|t| finite(&t.position)));
        assert_eq!(fr.source_contacts.len(), 6);
        let t = fr.timings.unwrap();
        assert!(t.total_us >= t.solve_us);
        // Pelvis on the seat while seated: when the source pelvis sits on its chair, the
        // retargeted hips are over the target chair, at sitting height.
        let base = &fr.source_contacts[0];
        assert_eq!(base.effector, "base");
        if base.label == proto::Label::Chair as i32 {
            seated += 1;
            let h = fr.hips.unwrap();
            let margin = 0.25;
            if h.x > lo.x - margin
                && h.x < hi.x + margin
                && h.z > lo.z - margin
                && h.z < hi.z + margin
                && h.y > 0.2
                && h.y < hi.y + 0.5
            {
                seated_on_target += 1;
            }
        }
    }
    sender.await.unwrap();
    drop(std::mem::replace(&mut s.tx, mpsc::channel(1).0));
    assert!(
        next_frame(&mut s).await.unwrap().is_none(),
        "exactly one response per frame"
    );
    assert!(
        seated > 10,
        "the fixture clip sits down ({seated} seated frames)"
    );
    assert!(
        seated_on_target * 10 >= seated * 8,
        "hips over the target chair in only {seated_on_target} of {seated} seated frames"
    );
    assert_eq!(server.metric("interfacerays_sessions_active").await, 0.0);
}

async fn post(url: String, ct: &str, body: Vec<u8>, accept: Option<&str>) -> reqwest::Response {
    let mut r = reqwest::Client::new()
        .post(url)
        .header("content-type", ct)
        .body(body);
    if let Some(a) = accept {
        r = r.header("accept", a);
    }
    r.send().await.unwrap()
}

/// Upload a GLB scene over REST, returning its id.
async fn rest_scene(h: &str, glb: &[u8]) -> String {
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        glb.to_vec(),
        None,
    )
    .await;
    assert!(r.status().is_success(), "{:?}", r.text().await);
    r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string()
}

/// The base's label in a frame's `source_contacts` or `remapped_contacts`.
fn base_label<'a>(frame: &'a serde_json::Value, key: &str) -> &'a str {
    let c = frame[key].as_array().expect(key);
    assert_eq!(c.len(), 6, "{key}: {c:?}");
    assert_eq!(c[0]["effector"], "base");
    c[0]["label"].as_str().unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rest_annotated_json_has_contacts_and_metrics_per_frame() {
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let source = rest_scene(h, &f.source_glb).await;
    let target = rest_scene(h, &f.target_glb).await;
    let url = format!("{h}/v1/retarget?source={source}&target={target}");
    let body = || f.clip_json.clone().into_bytes();
    let r = post(
        format!("{url}&annotate=true"),
        "application/json",
        body(),
        None,
    )
    .await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let v: serde_json::Value = r.json().await.unwrap();
    let frames = v["frames"].as_array().unwrap();
    // The poses are those of the plain answer: the fields are additive.
    let r = post(url.clone(), "application/json", body(), None).await;
    let plain = interfacerays::motion::json::read(&r.text().await.unwrap()).unwrap();
    assert_eq!(frames.len(), plain.poses.len());
    let k = frames.len() / 2;
    let hips: Vec<f32> = serde_json::from_value(frames[k]["hips"].clone()).unwrap();
    assert_eq!(hips, plain.poses[k].hips.to_array().to_vec());
    // The clip sits on its chair: where the source's base touches the chair, the target's
    // chair is what the model was asked for.
    let seated: Vec<_> = frames
        .iter()
        .filter(|fr| base_label(fr, "source_contacts") == "chair")
        .collect();
    assert!(seated.len() > frames.len() / 5, "{} seated", seated.len());
    assert!(
        seated
            .iter()
            .all(|fr| base_label(fr, "remapped_contacts") == "chair")
    );
    let (mut sliding, mut broken) = (0u64, 0usize);
    for fr in frames {
        let m = &fr["metrics"];
        let n = m["foot_sliding"].as_u64().expect("foot_sliding");
        assert!(n <= 2, "{m}");
        sliding += n;
        let speed = m["slide_speed"].as_f64().unwrap();
        let depth = m["penetration"].as_f64().unwrap();
        assert!(speed.is_finite() && speed >= 0.0, "{m}");
        assert!(depth.is_finite() && (0.0..0.3).contains(&depth), "{m}");
        broken += usize::from(
            m["broken_interaction"]
                .as_bool()
                .expect("broken_interaction"),
        );
    }
    // Foot lock is on: few toes slide (the clip itself: FS 0.0012, docs/EVAL.md), and most
    // frames keep their interaction.
    assert!(
        sliding as usize <= frames.len() / 20,
        "{sliding} sliding toes"
    );
    assert!(broken < frames.len() / 2, "{broken} broken frames");
    // Only a JSON answer carries them.
    let r = post(
        format!("{url}&annotate=true"),
        "application/json",
        body(),
        Some("application/x-bvh"),
    )
    .await;
    assert_eq!(r.status(), 400);
    let p: serde_json::Value = r.json().await.unwrap();
    assert_eq!(p["field"], "annotate", "{p}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rest_round_trips_in_json_and_bvh() {
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        f.source_glb.clone(),
        None,
    )
    .await;
    assert_eq!(r.status(), 201);
    let source = r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        f.source_glb.clone(),
        None,
    )
    .await;
    assert_eq!(r.status(), 200, "second upload is cached");
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        f.target_glb.clone(),
        None,
    )
    .await;
    let target = r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    let r = reqwest::get(format!("{h}/v1/scenes/{target}"))
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    assert!(
        r.json::<serde_json::Value>().await.unwrap()["triangles"]
            .as_u64()
            .unwrap()
            > 0
    );

    let n_in = interfacerays::motion::json::read(&f.clip_json)
        .unwrap()
        .poses
        .len();
    let url = format!("{h}/v1/retarget?source={source}&target={target}");
    // JSON in, JSON out.
    let r = post(
        url.clone(),
        "application/json",
        f.clip_json.clone().into_bytes(),
        None,
    )
    .await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let out =
        interfacerays::motion::json::read(&r.text().await.unwrap()).expect("motion JSON back");
    assert_eq!(out.poses.len(), n_in);
    // JSON in, BVH out.
    let r = post(
        url.clone(),
        "application/json",
        f.clip_json.clone().into_bytes(),
        Some("application/x-bvh"),
    )
    .await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "application/x-bvh");
    let bvh =
        interfacerays::motion::bvh::parse("response", &r.text().await.unwrap()).expect("BVH back");
    assert_eq!(bvh.frames.len(), n_in);
    // JSON in, skinned GLB out (docs/FORMATS.md); that GLB in, JSON out.
    let r = post(
        url.clone(),
        "application/json",
        f.clip_json.clone().into_bytes(),
        Some("model/gltf-binary"),
    )
    .await;
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "model/gltf-binary");
    let glb = r.bytes().await.unwrap().to_vec();
    let clip = interfacerays::motion::gltf_in::read("response", &glb).expect("GLB back");
    assert_eq!(clip.len(), n_in);
    // That GLB in, GLB out: on its own character (`rig=input`, the default: its nodes and mesh,
    // the target furniture added) or on the canonical skeleton (`rig=canonical`).
    let node_count = |glb: &[u8]| gltf::Gltf::from_slice(glb).unwrap().nodes().count();
    let glb_answer = async |url: String| {
        let r = post(
            url,
            "model/gltf-binary",
            glb.clone(),
            Some("model/gltf-binary"),
        )
        .await;
        assert_eq!(r.status(), 200);
        r.bytes().await.unwrap().to_vec()
    };
    let own = glb_answer(url.clone()).await;
    let back = interfacerays::motion::gltf_in::read("response", &own).expect("own GLB back");
    assert_eq!((back.len(), &back.joint_names), (n_in, &clip.joint_names));
    let canonical = glb_answer(format!("{url}&rig=canonical")).await;
    assert_eq!(node_count(&canonical), node_count(&glb));
    assert!(node_count(&own) > node_count(&glb));
    let r = post(url.clone(), "model/gltf-binary", glb, None).await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let out = interfacerays::motion::json::read(&r.text().await.unwrap()).unwrap();
    assert_eq!(out.poses.len(), n_in);
    // BVH in, JSON out.
    let r = post(
        url,
        "application/x-bvh",
        f.clip_bvh.clone().into_bytes(),
        None,
    )
    .await;
    assert_eq!(r.status(), 200);
    let out = interfacerays::motion::json::read(&r.text().await.unwrap()).unwrap();
    assert_eq!(out.poses.len(), n_in);
    let hips = out.poses[n_in / 2].hips;
    assert!(hips.is_finite() && hips.y > 0.2 && hips.y < 1.5, "{hips}");

    let info: serde_json::Value = reqwest::get(format!("{h}/v1/info"))
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert!(
        info["backend"].is_string() && info["limits"]["max_sessions"].is_u64(),
        "{info}"
    );
    // The method's numbers, as a session runs them (they parse back into the defaults).
    let tuning: interfacerays::retarget::Tuning =
        serde_json::from_value(info["tuning"].clone()).unwrap();
    assert_eq!(tuning, interfacerays::retarget::Tuning::default());
    assert_eq!(
        reqwest::get(format!("{h}/healthz")).await.unwrap().status(),
        200
    );
    assert_eq!(
        reqwest::get(format!("{h}/readyz")).await.unwrap().status(),
        200
    );
    let metrics = reqwest::get(format!("{h}/metrics"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    for name in [
        "interfacerays_frame_stage_seconds_count{stage=\"solve\"}",
        "interfacerays_batch_size_bucket",
        "interfacerays_scene_cache_hits_total",
        "interfacerays_sessions_active",
    ] {
        assert!(metrics.contains(name), "metrics lack {name}");
    }
    let yaml = reqwest::get(format!("{h}/openapi.yaml"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(yaml.contains("/v1/retarget"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_inputs_get_clear_statuses_and_the_server_stays_healthy() {
    let f = fixtures();
    let server = Server::start(&["--max-message-bytes", "4MiB"]);
    let h = &server.http;
    let mut c = server.client().await;

    // Malformed meshes: HTTP problem+json, gRPC INVALID_ARGUMENT naming the field.
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        b"glTF\x02\0\0\0broken".to_vec(),
        None,
    )
    .await;
    assert_eq!(r.status(), 400);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let p: serde_json::Value = r.json().await.unwrap();
    assert_eq!(p["field"], "body", "{p}");
    let doc = serde_json::json!({"meshes": [{"label": "chair", "positions": [[0,0,0],[1,0,0],[0,0,1]], "triangles": [[0,1,9]]}]});
    let r = post(
        format!("{h}/v1/scenes"),
        "application/json",
        doc.to_string().into_bytes(),
        None,
    )
    .await;
    assert_eq!(r.status(), 400);
    let e = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(proto::SceneUpload {
                content: Some(proto::scene_upload::Content::Meshes(proto::SceneMeshes {
                    meshes: vec![proto::Mesh {
                        name: "seat".into(),
                        label: proto::Label::Chair as i32,
                        positions: vec![0.0, 0.0, 0.0, 1.0, f32::NAN, 0.0, 0.0, 0.0, 1.0],
                        indices: vec![0, 1, 2],
                    }],
                })),
                ..Default::default()
            }),
        })
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument);
    assert!(
        e.message().contains("seat") && e.message().contains("scene"),
        "{}",
        e.message()
    );

    // Oversize message.
    let e = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(glb_upload(&vec![0u8; 5 << 20])),
        })
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(e.message().contains("too large"), "{}", e.message());

    let source = put(&mut c, &f.source_glb).await;
    let target = put(&mut c, &f.target_glb).await;
    let (fps, height, frames) = source_frames();

    // Unknown scene id: NOT_FOUND, saying to upload again.
    let mut s = open(&mut c, start_msg(&"0".repeat(64), &target, fps, height)).await;
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::NotFound);
    assert!(e.message().contains("upload it again"), "{}", e.message());

    // Wrong coordinate system enum.
    let mut start = start_msg(&source, &target, fps, height);
    if let Some(proto::retarget_request::Message::Start(s)) = &mut start.message {
        s.coordinate_system = 42;
    }
    let mut s = open(&mut c, start).await;
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument);
    assert!(
        e.message().contains("start.coordinate_system"),
        "{}",
        e.message()
    );

    // A frame before `start`.
    let mut s = open(&mut c, frame_msg(0, frames[0].clone())).await;
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument);

    // NaN joint.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    let mut bad = frames[0].clone();
    bad[10].position.as_mut().unwrap().x = f32::NAN;
    s.tx.send(frame_msg(0, bad)).await.unwrap();
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument);
    assert!(
        e.message().contains("frame.joints[10].position"),
        "{}",
        e.message()
    );

    // Skipped and repeated frame indices: the good frames are answered, then the status.
    for (second, what) in [(2u64, "skipped"), (0u64, "repeated")] {
        let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
        s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
        s.tx.send(frame_msg(second, frames[1].clone()))
            .await
            .unwrap();
        let first = next_frame(&mut s).await.unwrap().unwrap();
        assert_eq!(first.index, 0);
        let e = next_frame(&mut s).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument, "{what}");
        assert!(
            e.message().contains("frame.index"),
            "{what}: {}",
            e.message()
        );
    }

    // Unknown id over HTTP.
    let r = post(
        format!("{h}/v1/retarget?source={}&target={target}", "1".repeat(64)),
        "application/json",
        f.clip_json.clone().into_bytes(),
        None,
    )
    .await;
    assert_eq!(r.status(), 404);
    let p: serde_json::Value = r.json().await.unwrap();
    assert_eq!(p["field"], "source");

    // Still healthy, and a good stream still works.
    assert_eq!(
        reqwest::get(format!("{h}/healthz")).await.unwrap().status(),
        200
    );
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    for i in 0..5 {
        s.tx.send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
    }
    for i in 0..5 {
        assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, i);
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn client_disconnect_mid_stream_frees_the_session() {
    let f = fixtures();
    let server = Server::start(&["--max-sessions", "1"]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    {
        let mut c2 = server.client().await;
        let mut s = open(&mut c2, start_msg(&source, &target, fps, height)).await;
        for i in 0..10 {
            s.tx.send(frame_msg(i, frames[i as usize].clone()))
                .await
                .unwrap();
        }
        for _ in 0..3 {
            next_frame(&mut s).await.unwrap().unwrap();
        }
        assert_eq!(server.metric("interfacerays_sessions_active").await, 1.0);
        // The only session slot is taken: the next stream is shed, with a retry hint.
        let (_tx, rx) = mpsc::channel::<proto::RetargetRequest>(1);
        let e = c.retarget(ReceiverStream::new(rx)).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
        assert!(e.metadata().get("retry-after").is_some());
        let shed = server.metric("interfacerays_shed_total{transport=\"grpc\"}");
        assert_eq!(shed.await, 1.0, "a refused stream is counted as shed");
        // Dropping the stream and its channel resets it mid-stream.
    }
    let t = Instant::now();
    while server.metric("interfacerays_sessions_active").await != 0.0 {
        assert!(t.elapsed() < Duration::from_secs(10), "session not freed");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    // The freed slot serves a new stream.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
    assert_eq!(
        reqwest::get(format!("{}/healthz", server.http))
            .await
            .unwrap()
            .status(),
        200
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn api_key_is_required_on_both_transports() {
    let f = fixtures();
    let server = Server::start(&["--api-key", "s3cret"]);
    let h = &server.http;
    let mut c = server.client().await;
    let e = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(glb_upload(&f.source_glb)),
        })
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated);
    let mut req = tonic::Request::new(proto::PutSceneRequest {
        scene: Some(glb_upload(&f.source_glb)),
    });
    req.metadata_mut()
        .insert("authorization", "Bearer s3cret".parse().unwrap());
    assert!(c.put_scene(req).await.is_ok());
    // gRPC health stays open for probes.
    let mut health = tonic_health::pb::health_client::HealthClient::new(
        Channel::from_shared(server.grpc.clone())
            .unwrap()
            .connect()
            .await
            .unwrap(),
    );
    let r = health
        .check(tonic_health::pb::HealthCheckRequest {
            service: "interfacerays.v1.Retargeter".into(),
        })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        r.status,
        tonic_health::pb::health_check_response::ServingStatus::Serving as i32
    );

    // The key in the stream's first message (TurboLink cannot set metadata before the call
    // starts): a wrong one is UNAUTHENTICATED, the right one opens the session.
    let mut req = tonic::Request::new(proto::PutSceneRequest {
        scene: Some(glb_upload(&f.target_glb)),
    });
    req.metadata_mut()
        .insert("x-api-key", "s3cret".parse().unwrap());
    let target = c.put_scene(req).await.unwrap().into_inner().id;
    let (fps, height, frames) = source_frames();
    let keyed = |key: &str| {
        let mut m = start_msg(&target, &target, fps, height);
        if let Some(proto::retarget_request::Message::Start(s)) = &mut m.message {
            s.api_key = key.to_string();
        }
        m
    };
    let mut s = open(&mut c, keyed("wrong")).await;
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated, "{e:?}");
    let mut s = open(&mut c, keyed("s3cret")).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
    // The same for RetargetClip.
    let clip = |key: &str| proto::RetargetClipRequest {
        start: match keyed(key).message {
            Some(proto::retarget_request::Message::Start(s)) => Some(s),
            _ => None,
        },
        frames: vec![proto::SourceFrame {
            index: 0,
            joints: frames[0].clone(),
        }],
    };
    let e = c.retarget_clip(clip("")).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated);
    assert_eq!(
        c.retarget_clip(clip("s3cret"))
            .await
            .unwrap()
            .into_inner()
            .frames
            .len(),
        1
    );
    // A wrong key in the metadata is refused even with the right one in the message.
    let (tx, rx) = mpsc::channel(1);
    tx.send(keyed("s3cret")).await.unwrap();
    let mut req = tonic::Request::new(ReceiverStream::new(rx));
    req.metadata_mut()
        .insert("x-api-key", "wrong".parse().unwrap());
    let e = c.retarget(req).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated);

    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        f.source_glb.clone(),
        None,
    )
    .await;
    assert_eq!(r.status(), 401);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let r = reqwest::Client::new()
        .get(format!("{h}/v1/info"))
        .header("x-api-key", "s3cret")
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    assert_eq!(
        reqwest::get(format!("{h}/healthz")).await.unwrap().status(),
        200
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_drains_without_losing_a_received_frame() {
    let f = fixtures();
    let mut server = Server::start(&["--drain-grace", "10s"]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let period = Duration::from_secs_f32(1.0 / 30.0);

    // A: a finite clip of 45 frames that ends inside the grace period (generous: debug
    // builds on a shared machine answer slower than 30 FPS).
    // B: streams until the server ends it.
    let mut a = open(&mut c, start_msg(&source, &target, fps, height)).await;
    let mut b = open(&mut c, start_msg(&source, &target, fps, height)).await;
    let a_tx = std::mem::replace(&mut a.tx, mpsc::channel(1).0);
    let b_tx = std::mem::replace(&mut b.tx, mpsc::channel(1).0);
    let fa = frames.clone();
    let send_a = tokio::spawn(async move {
        for i in 0..45u64 {
            a_tx.send(frame_msg(i, fa[i as usize % fa.len()].clone()))
                .await
                .unwrap();
            tokio::time::sleep(period).await;
        }
    });
    let fb = frames.clone();
    let send_b = tokio::spawn(async move {
        let mut i = 0u64;
        while b_tx
            .send(frame_msg(i, fb[i as usize % fb.len()].clone()))
            .await
            .is_ok()
        {
            i += 1;
            tokio::time::sleep(period).await;
            if i > 10_000 {
                break;
            }
        }
    });
    let recv_b = tokio::spawn(async move {
        let mut got = Vec::new();
        let end = loop {
            match next_frame(&mut b).await {
                Ok(Some(f)) => got.push(f.index),
                Ok(None) => break None,
                Err(e) => break Some(e),
            }
        };
        (got, end)
    });
    // SIGTERM after A's 15th answer.
    let mut a_got = Vec::new();
    for _ in 0..15 {
        a_got.push(next_frame(&mut a).await.unwrap().unwrap().index);
    }
    server.sigterm();
    loop {
        match next_frame(&mut a).await {
            Ok(Some(f)) => a_got.push(f.index),
            Ok(None) => break,
            Err(e) => panic!("stream A ended with {e:?} after {} frames", a_got.len()),
        }
    }
    send_a.await.unwrap();
    assert_eq!(
        a_got,
        (0..45).collect::<Vec<_>>(),
        "every frame of A answered, in order"
    );

    let (b_got, b_end) = recv_b.await.unwrap();
    send_b.abort();
    assert!(
        b_got.len() > 15,
        "B went on during the grace period: {}",
        b_got.len()
    );
    assert_eq!(
        b_got,
        (0..b_got.len() as u64).collect::<Vec<_>>(),
        "B answered in order"
    );
    let e = b_end.expect("B ends with a status");
    assert_eq!(e.code(), tonic::Code::Unavailable, "{e:?}");
    assert!(
        e.message().contains("every frame received was answered"),
        "{}",
        e.message()
    );
    let status = server.wait_exit(Duration::from_secs(30));
    assert!(status.success(), "drained server exits 0: {status:?}");
}

/// The BadRequest field of a status, if it carries one.
fn violated_field(e: &tonic::Status) -> Option<String> {
    use tonic_types::StatusExt;
    e.get_details_bad_request()
        .and_then(|b| b.field_violations.first().map(|v| v.field.clone()))
}

/// A frame of `n` identity joints: over any message limit when `n` is large.
fn huge_frame(index: u64, n: usize) -> proto::RetargetRequest {
    let t = proto::Transform {
        position: Some(proto::Vec3 {
            x: 1.0,
            y: 1.0,
            z: 1.0,
        }),
        rotation: Some(proto::Quat {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }),
    };
    frame_msg(index, vec![t; n])
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn frame_over_the_message_limit_ends_the_stream_resource_exhausted() {
    let f = fixtures();
    let server = Server::start(&["--max-message-bytes", "4MiB"]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    // start, frame 0, a frame over the limit, frame 2.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    s.tx.send(huge_frame(1, 200_000)).await.unwrap();
    let _ = s.tx.send(frame_msg(2, frames[2].clone())).await;
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
    let e = next_frame(&mut s)
        .await
        .expect_err("a non-OK status, never OK after an unanswered frame");
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(e.message().contains("too large"), "{}", e.message());
    assert_eq!(violated_field(&e).as_deref(), Some("frame"));
    // The server is fine and serves the next stream.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn put_scene_over_the_message_limit_is_resource_exhausted_naming_scene() {
    let server = Server::start(&["--max-message-bytes", "4MiB"]);
    let mut c = server.client().await;
    let e = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(glb_upload(&vec![0u8; 5 << 20])),
        })
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(e.message().contains("too large"), "{}", e.message());
    assert_eq!(violated_field(&e).as_deref(), Some("scene"));
    // RetargetClip, as every unary call.
    let frames = match huge_frame(0, 200_000).message {
        Some(proto::retarget_request::Message::Frame(f)) => vec![f],
        _ => unreachable!(),
    };
    let e = c
        .retarget_clip(proto::RetargetClipRequest {
            start: None,
            frames,
        })
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert_eq!(violated_field(&e).as_deref(), Some("frames"));
}

/// Asserts a problem+json answer with `status` naming `field`.
async fn assert_problem(r: reqwest::Response, status: u16, field: &str) {
    assert_eq!(r.status(), status, "{:?}", r.url().to_string());
    assert_eq!(
        r.headers()["content-type"],
        "application/problem+json",
        "{}",
        r.url()
    );
    let p: serde_json::Value = r.json().await.unwrap();
    assert_eq!(p["field"], field, "{p}");
    assert_eq!(p["status"], status, "{p}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn http_errors_are_problem_json_naming_the_field() {
    let f = fixtures();
    let server = Server::start(&["--max-message-bytes", "1MiB"]);
    let h = &server.http;
    let glb = || f.source_glb.clone();
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        vec![0u8; 2 << 20],
        None,
    )
    .await;
    assert_problem(r, 413, "body").await;
    let r = post(
        format!("{h}/v1/scenes?unit_scale=abc"),
        "model/gltf-binary",
        glb(),
        None,
    )
    .await;
    assert_problem(r, 400, "unit_scale").await;
    let r = post(format!("{h}/v1/scenes"), "model/gltf-binary", glb(), None).await;
    let id = r.json::<serde_json::Value>().await.unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    let clip = || f.clip_json.clone().into_bytes();
    for (query, field) in [
        (format!("source={id}&target={id}&seed=-1"), "seed"),
        (format!("source={id}&target={id}&height=abc"), "height"),
        (
            format!("source={id}&target={id}&foot_lock=maybe"),
            "foot_lock",
        ),
        (format!("source={id}"), "target"),
    ] {
        let r = post(
            format!("{h}/v1/retarget?{query}"),
            "application/json",
            clip(),
            None,
        )
        .await;
        assert_problem(r, 400, field).await;
    }
    // A method a route does not serve.
    let r = reqwest::get(format!("{h}/v1/retarget")).await.unwrap();
    assert_eq!(r.status(), 405);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn spec_and_server_agree_on_edge_cases() {
    let server = Server::start(&[]);
    let h = &server.http;
    let spec = reqwest::get(format!("{h}/openapi.yaml"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    // GET /v1/scenes/0: 400, and documented.
    let r = reqwest::get(format!("{h}/v1/scenes/0")).await.unwrap();
    assert_problem(r, 400, "id").await;
    let get_scene = spec.split("/v1/scenes/{id}:").nth(1).unwrap();
    let get_scene = get_scene.split("\n  /").next().unwrap();
    assert!(get_scene.contains("'400':"), "{get_scene}");
    // {"meshes": []}: refused, and the spec asks for at least one mesh.
    let r = post(
        format!("{h}/v1/scenes"),
        "application/json",
        br#"{"meshes": []}"#.to_vec(),
        None,
    )
    .await;
    assert_eq!(r.status(), 400);
    let doc = spec.split("    MeshDocument:").nth(1).unwrap();
    assert!(
        doc.split("\n    M").next().unwrap().contains("minItems: 1"),
        "{doc}"
    );
    // Body `null` for /v1/retarget: refused, and the spec's JSON body is a motion clip object.
    let r = post(
        format!("{h}/v1/retarget?source={0}&target={0}", "0".repeat(64)),
        "application/json",
        b"null".to_vec(),
        None,
    )
    .await;
    assert_problem(r, 400, "body").await;
    assert!(spec.contains("$ref: '#/components/schemas/MotionJson'"));
}

/// Sets one joint of a frame.
fn with_joint(
    mut joints: Vec<proto::Transform>,
    i: usize,
    edit: impl FnOnce(&mut proto::Transform),
) -> Vec<proto::Transform> {
    edit(&mut joints[i]);
    joints
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn absurd_input_is_refused_naming_the_field() {
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    // A clean stream's first two answers, to compare with.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    for i in 0..2 {
        s.tx.send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
    }
    let clean: Vec<_> = [
        next_frame(&mut s).await.unwrap().unwrap(),
        next_frame(&mut s).await.unwrap().unwrap(),
    ]
    .to_vec();
    drop(s);
    let far = |t: &mut proto::Transform| t.position.as_mut().unwrap().x = 1e30;
    let hundred_km = |t: &mut proto::Transform| t.position.as_mut().unwrap().x = 1e5;
    let not_unit = |t: &mut proto::Transform| t.rotation.as_mut().unwrap().w = 2.0;
    let cases: [(Vec<proto::Transform>, &str); 3] = [
        (
            with_joint(frames[1].clone(), 0, far),
            "frame.joints[0].position",
        ),
        (
            with_joint(frames[1].clone(), 0, hundred_km),
            "frame.joints[0].position",
        ),
        (
            with_joint(frames[1].clone(), 3, not_unit),
            "frame.joints[3].rotation",
        ),
    ];
    for (bad, field) in cases {
        // frame 0 good, frame 1 bad: frame 0 answered as on the clean stream, then the status.
        let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
        s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
        s.tx.send(frame_msg(1, bad)).await.unwrap();
        let first = next_frame(&mut s).await.unwrap().unwrap();
        assert_eq!(first.hips, clean[0].hips);
        let e = next_frame(&mut s).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e:?}");
        assert_eq!(violated_field(&e).as_deref(), Some(field), "{e:?}");
    }
    // A refused frame left nothing behind: a new session answers as the clean one did.
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    for i in 0..2 {
        s.tx.send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
    }
    for want in &clean {
        assert_eq!(next_frame(&mut s).await.unwrap().unwrap().hips, want.hips);
    }

    // REST: a JSON clip whose hips are 1e30 on frame 0.
    let mut clip: serde_json::Value = serde_json::from_str(&f.clip_json).unwrap();
    clip["frames"][0]["hips"][0] = serde_json::json!(1e30);
    let r = post(
        format!("{h}/v1/retarget?source={source}&target={target}"),
        "application/json",
        clip.to_string().into_bytes(),
        None,
    )
    .await;
    assert_problem(r, 400, "frames[0].hips").await;
    // An OBJ with 1e38 coordinates.
    let obj = b"o chair\nv 0 0 0\nv 1e38 0 0\nv 0 0 1\nf 1 2 3\n".to_vec();
    let r = post(format!("{h}/v1/scenes"), "model/obj", obj, None).await;
    assert_eq!(r.status(), 400);
    let p: serde_json::Value = r.json().await.unwrap();
    assert!(p["detail"].as_str().unwrap().contains("world bound"), "{p}");
}

/// The canonical rig as a client skeleton: names, parents, bind.
fn canonical_skeleton() -> proto::Skeleton {
    use interfacerays::skeleton::{Joint, Skeleton};
    let skel = Skeleton::default();
    let g = skel.forward(&skel.rest_pose());
    proto::Skeleton {
        joint_names: Joint::NAMES.iter().map(|s| s.to_string()).collect(),
        parents: Joint::ALL
            .iter()
            .map(|j| j.parent().map_or(-1, |p| p.index() as i32))
            .collect(),
        bind: g
            .positions
            .iter()
            .map(|p| proto::Transform {
                position: Some(proto::Vec3 {
                    x: p.x,
                    y: p.y,
                    z: p.z,
                }),
                rotation: Some(proto::Quat {
                    x: 0.0,
                    y: 0.0,
                    z: 0.0,
                    w: 1.0,
                }),
            })
            .collect(),
        joint_map: Default::default(),
        bvh_header: String::new(),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn skeleton_hierarchies_are_validated() {
    let f = fixtures();
    let server = Server::start(&[]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let start = |skeleton: proto::Skeleton| {
        let mut m = start_msg(&source, &target, fps, height);
        if let Some(proto::retarget_request::Message::Start(s)) = &mut m.message {
            s.skeleton = Some(skeleton);
        }
        m
    };
    let mut cycle = canonical_skeleton();
    cycle.parents[2] = 3;
    cycle.parents[3] = 2;
    let mut two_roots = canonical_skeleton();
    two_roots.parents[5] = -1;
    let mut zero_bone = canonical_skeleton();
    // LeftForeArm onto LeftArm: a zero-length canonical bone.
    let arm = zero_bone.joint_names.iter().position(|n| n == "LeftArm");
    let fore = zero_bone
        .joint_names
        .iter()
        .position(|n| n == "LeftForeArm");
    let (arm, fore) = (arm.unwrap(), fore.unwrap());
    zero_bone.bind[fore] = zero_bone.bind[arm];
    for (skeleton, field) in [
        (cycle, "start.skeleton.parents[2]".to_string()),
        (two_roots, "start.skeleton.parents[5]".to_string()),
        (zero_bone, format!("start.skeleton.bind[{fore}].position")),
    ] {
        let mut s = open(&mut c, start(skeleton)).await;
        let e = next_frame(&mut s).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e:?}");
        assert_eq!(violated_field(&e).as_deref(), Some(field.as_str()), "{e:?}");
    }
    // The canonical rig given explicitly is fine.
    let mut s = open(&mut c, start(canonical_skeleton())).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn gzip_uploads_are_decoded_other_encodings_refused() {
    use std::io::Write;
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    z.write_all(&f.source_glb).unwrap();
    let gz = z.finish().unwrap();
    let send = |encoding: &'static str, body: Vec<u8>| {
        reqwest::Client::new()
            .post(format!("{h}/v1/scenes"))
            .header("content-type", "model/gltf-binary")
            .header("content-encoding", encoding)
            .body(body)
            .send()
    };
    let r = send("gzip", gz.clone()).await.unwrap();
    assert_eq!(r.status(), 201);
    let zipped: serde_json::Value = r.json().await.unwrap();
    let r = post(
        format!("{h}/v1/scenes"),
        "model/gltf-binary",
        f.source_glb.clone(),
        None,
    )
    .await;
    let plain: serde_json::Value = r.json().await.unwrap();
    assert_eq!(zipped["id"], plain["id"]);
    assert_eq!(plain["cached"], true);
    let r = send("br", gz).await.unwrap();
    assert_problem(r, 415, "content-encoding").await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn same_bytes_over_http_and_grpc_share_one_cache_entry() {
    let f = fixtures();
    let server = Server::start(&[]);
    let r = post(
        format!("{}/v1/scenes", server.http),
        "model/gltf-binary",
        f.source_glb.clone(),
        None,
    )
    .await;
    assert_eq!(r.status(), 201);
    let http: serde_json::Value = r.json().await.unwrap();
    let mut c = server.client().await;
    // Format left unspecified: sniffed, the same cache key.
    let r = c
        .put_scene(proto::PutSceneRequest {
            scene: Some(glb_upload(&f.source_glb)),
        })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(r.id, http["id"].as_str().unwrap());
    assert!(r.cached, "the HTTP upload's entry is hit");
    assert_eq!(
        server
            .metric("interfacerays_scene_cache_builds_total")
            .await,
        1.0
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn readyz_answers_503_during_the_drain_delay() {
    // The delay leaves a wide margin over the 503's deadline: with the other tests' servers
    // starting beside it, one probe can take long enough to meet the closed listener.
    let mut server = Server::start(&["--drain-delay", "6s", "--drain-grace", "1s"]);
    let ready = format!("{}/readyz", server.http);
    assert_eq!(reqwest::get(&ready).await.unwrap().status(), 200);
    server.sigterm();
    let t = Instant::now();
    let r = loop {
        let r = reqwest::get(&ready).await.expect("still listening");
        if r.status() != 200 {
            break r;
        }
        assert!(t.elapsed() < Duration::from_secs(3), "never 503");
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert_eq!(r.status(), 503);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    assert!(t.elapsed() < Duration::from_secs(3));
    let status = server.wait_exit(Duration::from_secs(30));
    assert!(status.success(), "{status:?}");
    assert!(t.elapsed() >= Duration::from_secs(6), "listener held open");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn reflection_serves_v1_and_v1alpha() {
    let server = Server::start(&[]);
    let ch = Channel::from_shared(server.grpc.clone())
        .unwrap()
        .connect()
        .await
        .unwrap();
    macro_rules! list_services {
        ($v:ident) => {{
            use tonic_reflection::pb::$v::{
                ServerReflectionRequest, server_reflection_client::ServerReflectionClient,
                server_reflection_request::MessageRequest,
                server_reflection_response::MessageResponse,
            };
            let req = ServerReflectionRequest {
                host: String::new(),
                message_request: Some(MessageRequest::ListServices(String::new())),
            };
            let mut answers = ServerReflectionClient::new(ch.clone())
                .server_reflection_info(tokio_stream::iter([req]))
                .await
                .unwrap()
                .into_inner();
            match answers.message().await.unwrap().unwrap().message_response {
                Some(MessageResponse::ListServicesResponse(l)) => {
                    l.service.into_iter().map(|s| s.name).collect::<Vec<_>>()
                }
                other => panic!("{other:?}"),
            }
        }};
    }
    for names in [list_services!(v1), list_services!(v1alpha)] {
        assert!(
            names.iter().any(|n| n == "interfacerays.v1.Retargeter"),
            "{names:?}"
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn overload_is_refused_fast_not_answered_late() {
    let f = fixtures();
    // One compute thread and no queueing: any frame that finds it busy is refused.
    let server = Server::start(&["--compute-threads", "1", "--max-queue-delay", "0s"]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let mut streams = Vec::new();
    for _ in 0..16 {
        let s = open(&mut c, start_msg(&source, &target, fps, height)).await;
        for i in 0..30u64 {
            // A stream refused early has dropped its request half: the rest need not go.
            if s.tx
                .send(frame_msg(i, frames[i as usize].clone()))
                .await
                .is_err()
            {
                break;
            }
        }
        streams.push(s);
    }
    let mut refused = 0;
    for mut s in streams {
        let mut got = Vec::new();
        let end = loop {
            match next_frame(&mut s).await {
                Ok(Some(f)) => got.push(f.index),
                Ok(None) => break None,
                Err(e) => break Some(e),
            }
            if got.len() == 30 {
                break None;
            }
        };
        assert_eq!(got, (0..got.len() as u64).collect::<Vec<_>>(), "in order");
        if let Some(e) = end {
            assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
            assert!(e.message().contains("overloaded"), "{}", e.message());
            assert!(e.metadata().get("retry-after").is_some());
            refused += 1;
        }
    }
    assert!(refused > 0, "16 bursting streams on one compute thread");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn malformed_messages_at_each_position_end_the_stream_naming_them() {
    let f = fixtures();
    let server = Server::start(&[]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let empty = proto::RetargetRequest { message: None };
    // First position: an empty message.
    let mut s = open(&mut c, empty.clone()).await;
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e:?}");
    assert_eq!(violated_field(&e).as_deref(), Some("start"));
    // Later positions: a second `start`, an empty message; each after frame 0's answer.
    let second_start = start_msg(&source, &target, fps, height);
    for (bad, field) in [(second_start, "start"), (empty, "frame")] {
        let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
        s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
        s.tx.send(bad).await.unwrap();
        assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
        let e = next_frame(&mut s).await.unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e:?}");
        assert_eq!(violated_field(&e).as_deref(), Some(field), "{e:?}");
    }
}

/// A client codec that sends its messages as given bytes, to put bytes that are not protobuf
/// on a stream.
#[derive(Default)]
struct RawCodec;

struct RawEncoder;

impl tonic::codec::Encoder for RawEncoder {
    type Item = bytes::Bytes;
    type Error = tonic::Status;
    fn encode(
        &mut self,
        item: bytes::Bytes,
        buf: &mut tonic::codec::EncodeBuf<'_>,
    ) -> Result<(), tonic::Status> {
        bytes::BufMut::put(buf, item);
        Ok(())
    }
}

impl tonic::codec::Codec for RawCodec {
    type Encode = bytes::Bytes;
    type Decode = proto::RetargetResponse;
    type Encoder = RawEncoder;
    type Decoder = tonic_prost::ProstDecoder<proto::RetargetResponse>;
    fn encoder(&mut self) -> RawEncoder {
        RawEncoder
    }
    fn decoder(&mut self) -> Self::Decoder {
        Default::default()
    }
}

/// A stream message that is not protobuf (a field whose length runs past the message): the
/// earlier frames answered, then INVALID_ARGUMENT naming `frame`, not INTERNAL, which a client
/// would read as the server's fault.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_message_that_is_not_protobuf_is_invalid_argument_naming_it() {
    use prost::Message;
    let f = fixtures();
    let server = Server::start(&[]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let channel = Channel::from_shared(server.grpc.clone())
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut grpc = tonic::client::Grpc::new(channel);
    grpc.ready().await.unwrap();
    let (tx, rx) = mpsc::channel::<bytes::Bytes>(8);
    let start = start_msg(&source, &target, fps, height);
    tx.send(start.encode_to_vec().into()).await.unwrap();
    tx.send(frame_msg(0, frames[0].clone()).encode_to_vec().into())
        .await
        .unwrap();
    // Field 2 (frame), length 5, one byte of it.
    tx.send(bytes::Bytes::from_static(&[0x12, 0x05, 0x01]))
        .await
        .unwrap();
    let path = http::uri::PathAndQuery::from_static("/interfacerays.v1.Retargeter/Retarget");
    let rx = grpc
        .streaming(tonic::Request::new(ReceiverStream::new(rx)), path, RawCodec)
        .await
        .expect("stream opens")
        .into_inner();
    let mut s = Stream {
        tx: mpsc::channel(1).0,
        rx,
    };
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e:?}");
    assert_eq!(violated_field(&e).as_deref(), Some("frame"), "{e:?}");
    assert!(e.message().contains("not valid protobuf"), "{e:?}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_stalled_client_is_ended_deadline_exceeded_after_its_answers() {
    let f = fixtures();
    let server = Server::start(&["--idle-timeout", "1s"]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let mut s = open(&mut c, start_msg(&source, &target, fps, height)).await;
    s.tx.send(frame_msg(0, frames[0].clone())).await.unwrap();
    assert_eq!(next_frame(&mut s).await.unwrap().unwrap().index, 0);
    // Then nothing, with the stream left open.
    let t = Instant::now();
    let e = next_frame(&mut s).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::DeadlineExceeded, "{e:?}");
    assert!(t.elapsed() < Duration::from_secs(5), "{:?}", t.elapsed());
    let t = Instant::now();
    while server.metric("interfacerays_sessions_active").await != 0.0 {
        assert!(t.elapsed() < Duration::from_secs(5), "session not freed");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// A slow reader: a client that sends 40 frames and then reads nothing for 2 s. The stream's
/// task waits once its answer buffer (and the connection's flow-control window) is full, so
/// the slow client holds no compute and costs no other stream anything; when it reads, every
/// answer is there, in order, and the stream ends OK.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_slow_reader_gets_every_answer_in_order_and_slows_no_other_stream() {
    let f = fixtures();
    let server = Server::start(&[]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (fps, height, frames) = source_frames();
    let n = 40.min(frames.len()) as u64;
    let mut slow = open(&mut c, start_msg(&source, &target, fps, height)).await;
    for i in 0..n {
        slow.tx
            .send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
    }
    // Meanwhile another client on its own connection is answered frame by frame.
    let mut c2 = server.client().await;
    let mut other = open(&mut c2, start_msg(&source, &target, fps, height)).await;
    let t = Instant::now();
    for i in 0..5 {
        other
            .tx
            .send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
        assert_eq!(next_frame(&mut other).await.unwrap().unwrap().index, i);
    }
    let other_took = t.elapsed();
    tokio::time::sleep(Duration::from_secs(2)).await;
    for i in 0..n {
        let fr = next_frame(&mut slow).await.unwrap().expect("an answer");
        assert_eq!(fr.index, i, "answers in order, none lost");
    }
    let answered = n;
    let Stream { tx, mut rx } = slow;
    drop(tx);
    assert!(
        rx.message()
            .await
            .expect("the slow stream ends OK")
            .is_none(),
        "no answer past the frames sent"
    );
    eprintln!("slow reader: {answered} answers; the other stream's 5 frames took {other_took:?}");
    assert!(
        other_took < Duration::from_secs(30),
        "the other stream waited {other_took:?}"
    );
}

/// A committed FBX file (tests/data/).
fn fbx_sample(name: &str) -> Vec<u8> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The problem document of a 400 answer naming `field`; its detail.
async fn problem_detail(r: reqwest::Response, field: &str) -> String {
    let url = r.url().to_string();
    assert_eq!(r.status(), 400, "{url}");
    let p: serde_json::Value = r.json().await.unwrap();
    assert_eq!(p["field"], field, "{url}: {p}");
    p["detail"].as_str().unwrap_or_default().to_string()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn fbx_scenes_over_rest_by_type_or_by_their_header() {
    let server = Server::start(&[]);
    let h = &server.http;
    // Binary FBX 7.x from Blender (a 2 m cube), as the chair.
    let blender = fbx_sample("ufbx/blender_default.fbx");
    let put = |ct: &'static str, bytes: Vec<u8>, query: &'static str| {
        post(format!("{h}/v1/scenes{query}"), ct, bytes, None)
    };
    let r = put("model/vnd.fbx", blender.clone(), "?label=chair").await;
    assert_eq!(r.status(), 201, "{:?}", r.text().await);
    let v: serde_json::Value = r.json().await.unwrap();
    let id = v["id"].as_str().unwrap().to_string();
    assert_eq!(v["scene"]["meshes"], 1, "{v}");
    assert_eq!(v["scene"]["triangles"], 12, "{v}");
    // Untyped, the header says FBX: the same scene.
    let r = put("application/octet-stream", blender.clone(), "?label=chair").await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let v: serde_json::Value = r.json().await.unwrap();
    assert_eq!(v["id"], id.as_str());
    // Its units and axes are its own: other ones are refused, not ignored; the defaults pass.
    let r = put(
        "model/vnd.fbx",
        blender.clone(),
        "?label=chair&unit_scale=0.01",
    )
    .await;
    assert!(problem_detail(r, "unit_scale").await.contains("FBX"));
    let r = put(
        "application/octet-stream",
        blender.clone(),
        "?label=chair&up_axis=z",
    )
    .await;
    assert!(problem_detail(r, "up_axis").await.contains("FBX"));
    let r = put(
        "model/vnd.fbx",
        blender.clone(),
        "?label=chair&unit_scale=1&up_axis=Y",
    )
    .await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    // ASCII FBX from Maya (`; FBX` header), in centimetres: a 1 cm cube.
    let maya = fbx_sample("ufbx/cube_anim.fbx");
    let r = put("application/octet-stream", maya.clone(), "?label=desk").await;
    assert_eq!(r.status(), 201, "{:?}", r.text().await);
    let v: serde_json::Value = r.json().await.unwrap();
    // Sent as text, it is still FBX by its header (read as OBJ, it would have no triangles).
    let r = put("text/plain", maya.clone(), "?label=desk").await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let t: serde_json::Value = r.json().await.unwrap();
    assert_eq!(t["id"], v["id"], "{t}");
    // Without a label, the error names the node; truncated or not FBX, the body.
    let detail = problem_detail(put("model/vnd.fbx", maya, "").await, "body").await;
    assert!(detail.contains("pCube1"), "{detail}");
    let detail = problem_detail(
        put("model/vnd.fbx", blender[..9000].to_vec(), "?label=chair").await,
        "body",
    )
    .await;
    assert!(detail.contains("FBX"), "{detail}");
    let detail = problem_detail(
        put("model/vnd.fbx", b"not an fbx".to_vec(), "?label=chair").await,
        "body",
    )
    .await;
    assert!(detail.contains("FBX"), "{detail}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn fbx_clips_over_rest_by_type_or_by_their_header() {
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let source = rest_scene(h, &f.source_glb).await;
    let target = rest_scene(h, &f.target_glb).await;
    let url = format!("{h}/v1/retarget?source={source}&target={target}");
    // The canonical skeleton in centimetres, Z up (binary FBX 7.4): over 1 s at 30 FPS the
    // hips move 50 cm to the left and the left arm turns down.
    let rig = fbx_sample("fbx/rig_z_up.bin.fbx");
    let mut answers = Vec::new();
    for ct in ["model/vnd.fbx", "application/octet-stream"] {
        let r = post(url.clone(), ct, rig.clone(), None).await;
        assert_eq!(r.status(), 200, "{ct}: {:?}", r.text().await);
        let clip = interfacerays::motion::json::read(&r.text().await.unwrap()).unwrap();
        assert_eq!(clip.fps, 30.0, "{ct}");
        assert_eq!(clip.poses.len(), 31, "{ct}");
        // Metres and Y up: the pelvis stands about a metre high and moves sideways, not up.
        let (first, last) = (clip.poses[0].hips, clip.poses[30].hips);
        assert!((0.7..1.2).contains(&first.y), "{ct}: hips at {first}");
        assert!((last.y - first.y).abs() < 0.1, "{ct}: {first} → {last}");
        assert!(
            ((last - first).length() - 0.5).abs() < 0.1,
            "{ct}: {first} → {last}"
        );
        answers.push(clip.poses);
    }
    assert_eq!(answers[0], answers[1], "typed and untyped answers differ");
    // An animated mesh without a skeleton, a truncated file, and bytes that are no FBX.
    let post_clip = |ct: &'static str, body: Vec<u8>| post(url.clone(), ct, body, None);
    let cube = fbx_sample("ufbx/cube_anim.fbx");
    for ct in ["application/octet-stream", "text/plain"] {
        let detail = problem_detail(post_clip(ct, cube.clone()).await, "body").await;
        assert!(detail.starts_with("body: "), "{ct}: {detail}");
        assert!(detail.contains("skeleton"), "{ct}: {detail}");
    }
    let cut = rig[..rig.len() / 2].to_vec();
    let detail = problem_detail(post_clip("model/vnd.fbx", cut).await, "body").await;
    assert!(detail.starts_with("body: "), "{detail}");
    let detail = problem_detail(
        post_clip("application/octet-stream", b"\x00\x01junk".to_vec()).await,
        "body",
    )
    .await;
    assert!(detail.contains("FBX"), "{detail}");
    // The server is still healthy.
    let r = reqwest::get(format!("{h}/readyz")).await.unwrap();
    assert_eq!(r.status(), 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn annotated_answers_carry_the_target_rays_coloured_by_iiw() {
    let f = fixtures();
    let server = Server::start(&[]);
    let h = &server.http;
    let source = rest_scene(h, &f.source_glb).await;
    let target = rest_scene(h, &f.target_glb).await;
    let url = format!("{h}/v1/retarget?source={source}&target={target}&annotate=true");
    let r = post(
        url,
        "application/json",
        f.clip_json.clone().into_bytes(),
        None,
    )
    .await;
    assert_eq!(r.status(), 200, "{:?}", r.text().await);
    let v: serde_json::Value = r.json().await.unwrap();
    // The test models have an IIW generator.
    assert_eq!(v["rays_iiw"], "generated", "{}", v["rays_iiw"]);
    let frames = v["frames"].as_array().unwrap();
    let (mut seat_rays, mut seated) = (0usize, 0usize);
    for (i, fr) in frames.iter().enumerate() {
        let rays = &fr["rays"];
        let points = rays["points"].as_array().expect("points");
        let iiw = rays["iiw"].as_array().expect("iiw");
        let effector = rays["effector"].as_array().expect("effector");
        assert!(
            !points.is_empty() && points.len() <= 540,
            "frame {i}: {} rays",
            points.len()
        );
        assert_eq!(iiw.len(), points.len(), "frame {i}");
        assert_eq!(effector.len(), points.len(), "frame {i}");
        for ((p, w), e) in points.iter().zip(iiw).zip(effector) {
            let p: [f64; 3] = serde_json::from_value(p.clone()).unwrap();
            // Millimetres: three decimals at most.
            for c in p {
                assert!(
                    ((c * 1000.0).round() - c * 1000.0).abs() < 1e-6,
                    "frame {i}: {p:?}"
                );
                assert!(c.abs() < 20.0, "frame {i}: {p:?}");
            }
            let w = w.as_f64().unwrap();
            assert!((0.0..=1.0).contains(&w), "frame {i}: {w}");
            assert!(e.as_u64().unwrap() < 6, "frame {i}: {e}");
        }
        // Seated on the target chair: some ray on it serves the base, strongly.
        if base_label(fr, "remapped_contacts") == "chair" {
            seated += 1;
            let base = iiw
                .iter()
                .zip(effector)
                .any(|(w, e)| e == 0 && w.as_f64().unwrap() > 0.3);
            seat_rays += usize::from(base);
        }
    }
    assert!(seated > 0);
    assert!(
        seat_rays * 10 >= seated * 9,
        "{seat_rays} of {seated} seated frames weight the seat for the base"
    );
}

/// Overload that queues in the stream itself, not in the compute queue: every inference waits
/// 100 ms for rows that never come (`--batch-wait`), so a 30 FPS stream is answered at 10 FPS
/// whatever the machine, and its frames wait behind each other ever longer (time-scaled: the
/// 96-stream soak of BENCHMARKS.md reached 7 s). Past `--max-frame-lag` the stream ends
/// RESOURCE_EXHAUSTED with Retry-After, after in-order answers for every earlier frame.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_stream_falling_behind_real_time_is_refused_after_its_earlier_answers() {
    let f = fixtures();
    let server = Server::start(&[
        "--batch-wait",
        "100ms",
        "--max-queue-delay",
        "60s",
        "--max-frame-lag",
        "300ms",
    ]);
    let mut c = server.client().await;
    let (source, target) = (
        put(&mut c, &f.source_glb).await,
        put(&mut c, &f.target_glb).await,
    );
    let (_, height, frames) = source_frames();
    let n = 40u64;
    let mut s = open(&mut c, start_msg(&source, &target, 30.0, height)).await;
    for i in 0..n {
        s.tx.send(frame_msg(i, frames[i as usize].clone()))
            .await
            .unwrap();
    }
    drop(std::mem::replace(&mut s.tx, mpsc::channel(1).0));
    let t = Instant::now();
    let mut got = Vec::new();
    let e = loop {
        match next_frame(&mut s).await {
            Ok(Some(f)) => got.push(f.index),
            Ok(None) => panic!("the stream ended OK after {} of {n} answers", got.len()),
            Err(e) => break e,
        }
    };
    let took = t.elapsed();
    assert_eq!(got, (0..got.len() as u64).collect::<Vec<_>>(), "in order");
    // Frame k waits ≈ k · (100 − 33) ms: refused near frame 5, not after all 40 (4 s).
    assert!(!got.is_empty() && got.len() < 20, "{} answers", got.len());
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(
        e.message().contains("server is overloaded"),
        "{}",
        e.message()
    );
    assert!(e.message().contains("--max-frame-lag"), "{}", e.message());
    let frame = format!("frame {}:", got.len());
    assert!(e.message().starts_with(&frame), "{}", e.message());
    assert!(e.metadata().get("retry-after").is_some(), "{e:?}");
    eprintln!(
        "falling behind: {} answers, then refused after {took:?}",
        got.len()
    );
    let t = Instant::now();
    while server.metric("interfacerays_sessions_active").await != 0.0 {
        assert!(t.elapsed() < Duration::from_secs(5), "session not freed");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}
