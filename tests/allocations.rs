//! Heap traffic per streamed frame on the server's compute path (`server::engine::Engine::step`:
//! sensing, the cross-session batcher, both decoders, the solve). The session's condition and
//! the generated answer travel through the batcher in a row the session owns, and the
//! decoders' batch buffers are their own, so a frame allocates only in its dependencies: `ort`'s
//! wrapper (a value per decoder input and output) and tokio (a oneshot per row). A counting
//! global allocator (this test binary only, one test, so nothing else allocates meanwhile)
//! counts every thread's allocations.
//!
//! It runs on ONNX Runtime, whose own allocations are C++ and not counted here: tract's
//! activations are Rust allocations and would be measured instead. `.ci/run` sets
//! IR_ORT_DYLIB and IR_REQUIRE_ORT; without them the test says it was skipped.

mod common;

use common::counting::{ALLOCATIONS, BYTES, Counting};
use common::models_dir;
use common::rig::fixture_session;
use interfacerays::infer::batcher::BatchConfig;
use interfacerays::infer::{Backend, Generator, Models};
use interfacerays::retarget::Session;
use interfacerays::server::engine::{ComputeConfig, Engine};
use interfacerays::server::metrics::Metrics;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Duration;

#[global_allocator]
static COUNTING: Counting = Counting;

const CLIP_FRAMES: usize = 60;
/// Frames before counting: every reused buffer reaches its working size.
const WARM_UP: usize = 60;
const MEASURED: usize = 300;
/// Bounds per frame. Measured: 26 allocations, 4,480 bytes, all in `ort`'s wrapper (a value
/// per decoder input and output, two runs) and tokio (a oneshot); 28 and 4,992 while sensing
/// and the solve were blocking-pool tasks. Before the rows were reused: 54 allocations, 54,428
/// bytes (a condition clone, an Ê^IIW, the decoders' output buffers), and one such buffer alone
/// is over 13 kB.
const MAX_ALLOCATIONS: f64 = 30.0;
const MAX_BYTES: f64 = 8.0 * 1024.0;

#[test]
fn a_streamed_frame_allocates_only_in_its_dependencies() {
    let Some(dylib) = common::ort_dylib("count allocations") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let (cfg, poses) = fixture_session(dir.path(), CLIP_FRAMES);
    let backend = Backend::OnnxRuntime {
        dylib: Some(dylib.into()),
        threads: 1,
    };
    let models: Arc<dyn Generator> = Arc::new(Models::load(&models_dir(), &backend).unwrap());
    let session = Box::new(Session::new(cfg, models.info()).unwrap());
    let engine = Engine::new(
        models,
        BatchConfig::default(),
        ComputeConfig {
            threads: 2,
            max_queue_delay: Duration::from_secs(10),
            retry_after: Duration::from_secs(1),
        },
        Arc::new(Metrics::new()),
    );
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    let mut session = Some(session);
    let mut step = |n: usize| {
        for i in 0..n {
            let s = session.take().unwrap();
            let pose = poses[i % poses.len()];
            let (s, out) = rt.block_on(engine.step(s, pose));
            std::hint::black_box(out.unwrap());
            session = s;
        }
    };
    step(WARM_UP);
    let (a0, b0) = (
        ALLOCATIONS.load(Ordering::Relaxed),
        BYTES.load(Ordering::Relaxed),
    );
    step(MEASURED);
    let allocations = (ALLOCATIONS.load(Ordering::Relaxed) - a0) as f64 / MEASURED as f64;
    let bytes = (BYTES.load(Ordering::Relaxed) - b0) as f64 / MEASURED as f64;
    eprintln!("per frame: {allocations:.1} allocations, {bytes:.0} bytes");
    assert!(
        allocations <= MAX_ALLOCATIONS && bytes <= MAX_BYTES,
        "a frame made {allocations:.1} allocations of {bytes:.0} bytes \
         (at most {MAX_ALLOCATIONS} and {MAX_BYTES})"
    );
}
