//! Memory held per frame: a session stepped for many frames on the shipped models must end with
//! the heap it had after warming up. A counting global allocator (this test binary only) tracks
//! the bytes live; a leak of even one small allocation per inference run shows as tens of kB
//! here, and as unbounded RSS growth on a server that runs for days. It also counts each
//! thread's allocations, for the paths that must allocate nothing per frame.

mod common;

use common::counting::{Counting, LIVE, thread_allocations};
use common::models_dir;
use common::rig::fixture_session;
use interfacerays::infer::{Backend, Models};
use interfacerays::retarget::Session;
use std::sync::atomic::Ordering;

#[global_allocator]
static COUNTING: Counting = Counting;

/// Frames of the fixture clip, fed round and round.
const CLIP_FRAMES: usize = 60;
/// Frames stepped before the baseline (buffers reach their working size).
const WARM_UP: usize = 120;
/// Frames measured: 1,200 key-pose and IIW runs (the leak this guards against was ≈ 70 B per
/// run, ≈ 80 kB here).
const MEASURED: usize = 1200;
/// Allowed growth of the live heap over the measured frames, bytes (allocator-independent:
/// counted, not RSS).
const MAX_GROWTH: isize = 8 * 1024;

#[test]
fn a_session_holds_no_more_heap_after_a_thousand_frames() {
    let dir = tempfile::tempdir().unwrap();
    let (cfg, poses) = fixture_session(dir.path(), CLIP_FRAMES);
    let models = Models::load(&models_dir(), &Backend::Tract).unwrap();
    let mut s = Session::new(cfg, interfacerays::infer::Generator::info(&models)).unwrap();
    let mut step = |n: usize| {
        for i in 0..n {
            s.step(&poses[i % poses.len()], &models).unwrap();
        }
    };
    step(WARM_UP);
    let before = LIVE.load(Ordering::Relaxed);
    step(MEASURED);
    let growth = LIVE.load(Ordering::Relaxed) - before;
    assert!(
        growth <= MAX_GROWTH,
        "the live heap grew {growth} bytes over {MEASURED} frames (at most {MAX_GROWTH})"
    );
}

/// A stream frame is decoded (client joints → the canonical pose) with no allocation: its
/// buffers are the decoder's own, and a joint's field path is written only for an error.
#[test]
fn decoding_a_stream_frame_allocates_nothing() {
    use interfacerays::server::coords::CoordinateSystem;
    use interfacerays::server::proto;
    use interfacerays::server::wire::FrameDecoder;
    let skeleton = interfacerays::skeleton::Skeleton::default();
    let rest = skeleton.forward(&skeleton.rest_pose());
    let joints: Vec<proto::Transform> = rest
        .positions
        .iter()
        .zip(&rest.rotations)
        .map(|(p, q)| common::rig::transform(*p, *q))
        .collect();
    let mut decoder =
        FrameDecoder::new(None, CoordinateSystem::Gltf, Default::default(), "start").unwrap();
    decoder.decode(&joints, "frame").unwrap();
    let before = thread_allocations();
    for _ in 0..100 {
        std::hint::black_box(decoder.decode(&joints, "frame").unwrap());
    }
    assert_eq!(thread_allocations() - before, 0);
}
