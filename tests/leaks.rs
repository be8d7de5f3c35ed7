//! Memory held per frame: a session stepped for many frames on the shipped models must end with
//! the heap it had after warming up. A counting global allocator (this test binary only) tracks
//! the bytes live; a leak of even one small allocation per inference run shows as tens of kB
//! here, and as unbounded RSS growth on a server that runs for days. It also counts each
//! thread's allocations, for the paths that must allocate nothing per frame.

mod common;

use common::models_dir;
use common::rig::fixture;
use interfacerays::infer::{Backend, Models};
use interfacerays::motion::bvh::{self, BvhImport};
use interfacerays::motion::clip::MotionClip;
use interfacerays::retarget::{Session, SessionOptions};
use interfacerays::scene::import::{Format, ImportOptions, load_bytes};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;
use std::sync::atomic::{AtomicIsize, Ordering};

struct Counting;

static LIVE: AtomicIsize = AtomicIsize::new(0);

thread_local! {
    /// Allocations (and reallocations) made by this thread; per thread, as the tests run in
    /// parallel.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_allocation() {
    ALLOCATIONS.with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        LIVE.fetch_add(l.size() as isize, Ordering::Relaxed);
        count_allocation();
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        LIVE.fetch_add(new as isize - l.size() as isize, Ordering::Relaxed);
        count_allocation();
        unsafe { System.realloc(p, l, new) }
    }
}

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
    let fx = fixture(dir.path(), CLIP_FRAMES);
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
    let before = ALLOCATIONS.with(Cell::get);
    for _ in 0..100 {
        std::hint::black_box(decoder.decode(&joints, "frame").unwrap());
    }
    assert_eq!(ALLOCATIONS.with(Cell::get) - before, 0);
}
