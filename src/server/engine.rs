//! The compute side shared by every session: the loaded generators behind the cross-session
//! batcher, and the permits that bound the CPU work beside it: a streamed frame's sensing and
//! solve (about 0.1 ms each) run on the calling task's thread, whole clips on the blocking pool.
//!
//! Its failures are [`EngineError`]s, domain errors that say nothing of a transport: each
//! transport maps them once (docs/ARCHITECTURE.md "Errors").

use super::metrics::Metrics;
use crate::infer::batcher::{BatchConfig, BatchError, BatchObserver, Batcher, RunBatch};
use crate::infer::{Condition, Generated, Generator, InferError, ModelInfo, Row};
use crate::retarget::{RetargetError, Session, StepOutput};
use crate::skeleton::Pose;
use smallvec::SmallVec;
use std::panic::AssertUnwindSafe;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

struct Observe(Arc<Metrics>);

impl BatchObserver for Observe {
    fn batch(&self, rows: usize, run: Duration) {
        self.0.batch_size.observe(rows as f64);
        self.0.batch_run_seconds.observe(run.as_secs_f64());
    }
    fn queued(&self, delay: Duration) {
        self.0.batch_queue_seconds.observe(delay.as_secs_f64());
    }
    fn dropped(&self, rows: usize) {
        self.0.batch_dropped.inc_by(rows as u64);
    }
}

/// What the server ran out of when it refuses work to stay responsive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overload {
    /// No compute thread came free within `max_queue_delay` (`--max-queue-delay`).
    Compute { max_queue_delay: Duration },
    /// The cross-session inference queue is full (`--batch-queue`).
    InferenceQueue,
    /// Every session slot is taken (`--max-sessions`).
    Sessions,
    /// A stream's next frame has waited longer than `max_frame_lag` (`--max-frame-lag`)
    /// behind the stream's earlier frames: it falls further behind real time with every frame.
    FrameLag {
        waited: Duration,
        max_frame_lag: Duration,
    },
}

impl std::fmt::Display for Overload {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Overload::Compute { max_queue_delay } => write!(
                f,
                "server is overloaded: no compute thread free within {max_queue_delay:?} \
                 (--max-queue-delay); retry later or on another replica"
            ),
            Overload::InferenceQueue => {
                f.write_str("server is at its inference queue limit; retry later")
            }
            Overload::Sessions => f.write_str("server is at its session limit; retry later"),
            Overload::FrameLag {
                waited,
                max_frame_lag,
            } => write!(
                f,
                "server is overloaded: this frame waited {} ms behind the stream's earlier \
                 frames, longer than {max_frame_lag:?} (--max-frame-lag); every earlier frame \
                 was answered: resume later or on another replica",
                waited.as_millis()
            ),
        }
    }
}

/// Why the shared compute side could not answer: the transports map it to their own status
/// (gRPC code, HTTP status) and name the request field the retargeting error carries.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// Refused to stay responsive; waiting `retry_after` helps.
    #[error("{what}")]
    Overloaded {
        what: Overload,
        retry_after: Duration,
    },
    /// Shutting down (or a pool closed): another replica can serve.
    #[error("{0}")]
    Unavailable(String),
    /// A bug or an inference backend failure, not the caller's input.
    #[error("{0}")]
    Internal(String),
    /// The session refused the frame or the clip (its field, relative, in the error).
    #[error(transparent)]
    Retarget(#[from] RetargetError),
}

impl EngineError {
    /// How long to wait before retrying, when waiting helps.
    pub fn retry_after(&self) -> Option<Duration> {
        match self {
            EngineError::Overloaded { retry_after, .. } => Some(*retry_after),
            _ => None,
        }
    }
}

fn batch_error(e: BatchError, retry_after: Duration) -> EngineError {
    match e {
        BatchError::Full(_) => EngineError::Overloaded {
            what: Overload::InferenceQueue,
            retry_after,
        },
        BatchError::Stopped => EngineError::Unavailable(e.to_string()),
        BatchError::Failed(m) => EngineError::Internal(format!("inference failed: {m}")),
    }
}

/// Per-frame server timings (inference measured by the caller: it includes the batch wait).
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameTimes {
    pub sensing: Duration,
    pub inference: Duration,
    pub solve: Duration,
    pub total: Duration,
}

impl FrameTimes {
    /// The per-stage timings of a frame the session timed itself (a clip frame).
    pub fn of(o: &StepOutput) -> FrameTimes {
        let t = &o.timings;
        FrameTimes {
            sensing: t.sensing,
            inference: t.inference,
            solve: t.solve,
            total: t.sensing + t.inference + t.solve,
        }
    }
}

/// Batch rows not in flight, for the calls of a [`BatchedGenerator`] (a streamed session lends
/// its own, [`Session::take_row`]).
///
/// Boxed: rows move through the batcher's bounded channel, one pointer per slot.
#[allow(clippy::vec_box)]
#[derive(Default)]
struct Spare(Mutex<Vec<Box<Row>>>);

impl Spare {
    fn take(&self) -> Box<Row> {
        self.0
            .lock()
            .ok()
            .and_then(|mut v| v.pop())
            .unwrap_or_default()
    }

    fn give(&self, row: Box<Row>) {
        if let Ok(mut v) = self.0.lock() {
            v.push(row);
        }
    }
}

/// The batcher's work: both generators on the batch's conditions, each answer swapped into its
/// row (the buffers change hands, nothing is copied or allocated once they are at size).
fn run_rows(model: Arc<dyn Generator>) -> RunBatch<Box<Row>> {
    let mut out: Vec<Generated> = Vec::new();
    Box::new(move |rows: &mut [Box<Row>]| {
        let conditions: SmallVec<[&Condition; 64]> = rows.iter().map(|r| &r.condition).collect();
        model
            .generate(&conditions, &mut out)
            .map_err(|e| e.to_string())?;
        drop(conditions);
        if out.len() != rows.len() {
            return Err(format!(
                "generator returned {} results for {} rows",
                out.len(),
                rows.len()
            ));
        }
        for (row, g) in rows.iter_mut().zip(out.iter_mut()) {
            std::mem::swap(&mut row.generated, g);
        }
        Ok(())
    })
}

/// How a tick failed: with the session still whole (`Kept`), or without it (`Lost`: a stage
/// panicked, or found no compute permit; either way the stream ends with the error).
enum TickError {
    Kept(EngineError),
    Lost(EngineError),
}
use TickError::{Kept, Lost};

/// Generators + batcher + compute pool.
pub struct Engine {
    model: Arc<dyn Generator>,
    batcher: Batcher<Box<Row>>,
    compute: Arc<Semaphore>,
    /// Longest wait for a compute thread; beyond it the frame is refused, not answered late.
    max_queue_delay: Duration,
    retry_after: Duration,
}

/// Sizing of the compute side: threads, how long a frame may wait for one, Retry-After.
#[derive(Clone, Copy, Debug)]
pub struct ComputeConfig {
    pub threads: usize,
    pub max_queue_delay: Duration,
    pub retry_after: Duration,
}

impl Engine {
    pub fn new(
        model: Arc<dyn Generator>,
        batch: BatchConfig,
        compute: ComputeConfig,
        metrics: Arc<Metrics>,
    ) -> Engine {
        let batcher = Batcher::new(batch, run_rows(model.clone()), Arc::new(Observe(metrics)));
        Engine {
            model,
            batcher,
            compute: Arc::new(Semaphore::new(compute.threads.max(1))),
            max_queue_delay: compute.max_queue_delay,
            retry_after: compute.retry_after,
        }
    }

    pub fn info(&self) -> &ModelInfo {
        self.model.info()
    }

    /// The refusal of a stream whose next frame `waited` past `max_frame_lag`.
    pub fn lagging(&self, waited: Duration, max_frame_lag: Duration) -> EngineError {
        EngineError::Overloaded {
            what: Overload::FrameLag {
                waited,
                max_frame_lag,
            },
            retry_after: self.retry_after,
        }
    }

    /// Wait for a compute permit: at most `compute_threads` stages run at a time, and a frame
    /// that would wait longer than `max_queue_delay` is refused (RESOURCE_EXHAUSTED with
    /// Retry-After), so under overload a real-time client gets a fast, clear answer instead of
    /// ever later ones.
    async fn permit(&self) -> Result<OwnedSemaphorePermit, EngineError> {
        if let Ok(p) = self.compute.clone().try_acquire_owned() {
            return Ok(p);
        }
        tokio::time::timeout(self.max_queue_delay, self.compute.clone().acquire_owned())
            .await
            .map_err(|_| EngineError::Overloaded {
                what: Overload::Compute {
                    max_queue_delay: self.max_queue_delay,
                },
                retry_after: self.retry_after,
            })?
            .map_err(|_| EngineError::Unavailable("compute pool closed".into()))
    }

    /// Run `f` (a whole clip: seconds of work) on the blocking pool, under a compute permit.
    pub async fn compute<T: Send + 'static>(
        &self,
        f: impl FnOnce() -> T + Send + 'static,
    ) -> Result<T, EngineError> {
        let _permit = self.permit().await?;
        tokio::task::spawn_blocking(f)
            .await
            .map_err(|e| EngineError::Internal(format!("compute task failed: {e}")))
    }

    /// Run `f` (one frame's stage: sensing or the solve, about 0.1 ms) under a compute permit
    /// on the calling task's own thread. Handing a stage this short to the blocking pool and
    /// back cost more thread wake-ups than the stage itself (BENCHMARKS.md, "Server CPU per
    /// answered frame"). A panic is caught, as the blocking pool would: the caller drops the
    /// session it was working on.
    async fn stage<T>(&self, f: impl FnOnce() -> T) -> Result<T, EngineError> {
        let _permit = self.permit().await?;
        std::panic::catch_unwind(AssertUnwindSafe(f))
            .map_err(|_| EngineError::Internal("compute stage panicked".into()))
    }

    /// One streamed frame: sensing, the generators through the batcher (awaited, no thread
    /// held), hand targets and the solve. The session is boxed: moved by value it was several
    /// memcpys of the whole session per tick (7 % of the server's CPU at 64 streams,
    /// BENCHMARKS.md); `None` when a stage lost it (it panicked, or found no compute permit).
    pub async fn step(
        &self,
        mut session: Box<Session>,
        pose: Pose,
    ) -> (
        Option<Box<Session>>,
        Result<(StepOutput, FrameTimes), EngineError>,
    ) {
        let t0 = Instant::now();
        let ticks = match session.push(&pose) {
            Ok(n) => n,
            Err(e) => return (Some(session), Err(e.into())),
        };
        let mut times = FrameTimes::default();
        for i in 0..ticks {
            match self.tick(&mut session, i).await {
                Ok(t) => {
                    times.sensing += t.sensing;
                    times.inference += t.inference;
                    times.solve += t.solve;
                }
                Err(Lost(e)) => return (None, Err(e)),
                Err(Kept(e)) => return (Some(session), Err(e)),
            }
        }
        times.total = t0.elapsed();
        let answer = session
            .answer()
            .map(|out| (out, times))
            .map_err(EngineError::from);
        (Some(session), answer)
    }

    /// One model tick of the last pushed frame ([`Session::push`]).
    async fn tick(&self, session: &mut Session, tick: usize) -> Result<FrameTimes, TickError> {
        let t0 = Instant::now();
        self.stage(|| match session.tick(tick) {
            Some(pose) => session.prepare(&pose).map(drop),
            None => Err(RetargetError::Order),
        })
        .await
        .map_err(Lost)?
        .map_err(|e| Kept(e.into()))?;
        let t1 = Instant::now();
        // The prepared condition travels in the session's own row, and comes back answered.
        let row = self
            .batcher
            .run(session.take_row())
            .await
            .map_err(|e| Kept(batch_error(e, self.retry_after)))?;
        let t2 = Instant::now();
        let out = self
            .stage(|| {
                let out = session.finish(&row.generated).map(drop);
                session.give_row(row);
                out
            })
            .await
            .map_err(Lost)?;
        out.map_err(|e| Kept(e.into()))?;
        let t3 = Instant::now();
        Ok(FrameTimes {
            sensing: t1 - t0,
            inference: t2 - t1,
            solve: t3 - t2,
            total: t3 - t0,
        })
    }

    /// A [`Generator`] whose calls go through the batcher, for whole clips run on a blocking
    /// thread (`retarget::retarget_clip`): their rows batch with the live sessions'.
    pub fn batched(&self) -> BatchedGenerator {
        BatchedGenerator {
            model: self.model.clone(),
            batcher: self.batcher.clone(),
            spare: Spare::default(),
        }
    }
}

/// See [`Engine::batched`].
pub struct BatchedGenerator {
    model: Arc<dyn Generator>,
    batcher: Batcher<Box<Row>>,
    spare: Spare,
}

impl Generator for BatchedGenerator {
    fn info(&self) -> &ModelInfo {
        self.model.info()
    }

    fn generate(&self, rows: &[&Condition], out: &mut Vec<Generated>) -> Result<(), InferError> {
        out.resize_with(rows.len(), Generated::default);
        let pending: Vec<_> = rows
            .iter()
            .map(|&c| {
                let mut row = self.spare.take();
                row.condition.copy_from(c);
                self.batcher.submit(row)
            })
            .collect();
        for (p, g) in pending.into_iter().zip(out.iter_mut()) {
            let mut row = p
                .map_err(|e| InferError::Backend(e.to_string()))?
                .blocking_recv()
                .map_err(|_| InferError::Backend("inference batcher stopped".into()))?
                .map_err(|e| InferError::Backend(e.to_string()))?;
            std::mem::swap(&mut row.generated, g);
            self.spare.give(row);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::retarget::SessionConfig;
    use crate::retarget::tests::shipped_models;
    use crate::synth::furniture::{LayoutKind, Split};
    use crate::synth::sample::sample_clip;

    /// The shipped models; less the last row's answer when `short`.
    struct Shipped {
        short: bool,
    }

    impl Generator for Shipped {
        fn info(&self) -> &ModelInfo {
            shipped_models().info()
        }
        fn generate(
            &self,
            rows: &[&Condition],
            out: &mut Vec<Generated>,
        ) -> Result<(), InferError> {
            shipped_models().generate(rows, out)?;
            if self.short {
                out.pop();
            }
            Ok(())
        }
    }

    #[allow(clippy::vec_box)] // the batcher's row type
    fn rows(n: usize) -> Vec<Box<Row>> {
        let s = sample_clip(LayoutKind::ChairDesk, Split::Train, 3).unwrap();
        let scene = Arc::new(s.scene);
        let cfg = SessionConfig::new(scene.clone(), scene);
        let mut session = Session::new(cfg, shipped_models().info()).unwrap();
        (0..n)
            .map(|i| {
                let mut row = Box::<Row>::default();
                row.condition
                    .copy_from(session.prepare(&s.clip.poses[i * 10]).unwrap());
                row
            })
            .collect()
    }

    #[test]
    fn rows_get_their_own_answers_in_buffers_that_stay_theirs() {
        let mut batch = rows(3);
        let conditions: Vec<&Condition> = batch.iter().map(|r| &r.condition).collect();
        let mut direct = Vec::new();
        shipped_models().generate(&conditions, &mut direct).unwrap();
        let mut run = run_rows(Arc::new(Shipped { short: false }));
        run(&mut batch).unwrap();
        for (row, want) in batch.iter().zip(&direct) {
            assert_eq!(row.generated.key_pose, want.key_pose);
            assert_eq!(row.generated.iiw, want.iiw);
        }
        // Run again: the answers are swapped between the rows and the runner's buffers, so
        // every buffer is one of those already there, none is new.
        let before: Vec<*const f32> = batch.iter().map(|r| r.generated.iiw.as_ptr()).collect();
        run(&mut batch).unwrap();
        run(&mut batch).unwrap();
        for row in &batch {
            let p = row.generated.iiw.as_ptr();
            assert!(before.contains(&p), "a new Ê^IIW buffer after two batches");
        }
        assert_eq!(batch[1].generated.key_pose, direct[1].key_pose);
    }

    /// A session stepped through the engine (its row lent to the batcher) answers as one stepped
    /// on its own, and shows the same Ê^IIW afterwards (the rays view reads it).
    #[test]
    fn a_streamed_session_answers_and_keeps_its_iiw_as_a_stepped_one() {
        let s = sample_clip(LayoutKind::ChairDesk, Split::Train, 3).unwrap();
        let scene = Arc::new(s.scene);
        let cfg = SessionConfig::new(scene.clone(), scene);
        let info = shipped_models().info();
        let mut alone = Session::new(cfg.clone(), info).unwrap();
        let mut streamed = Some(Box::new(Session::new(cfg, info).unwrap()));
        let engine = engine(Duration::from_secs(10));
        let rt = runtime();
        for pose in &s.clip.poses[..4] {
            let want = alone.step(pose, shipped_models()).unwrap();
            let (back, got) = rt.block_on(engine.step(streamed.take().unwrap(), *pose));
            let (got, _) = got.unwrap();
            let back = back.unwrap();
            assert_eq!(got.pose, want.pose);
            let (iiw, want_iiw) = (back.target_iiw().1, alone.target_iiw().1);
            assert_eq!(iiw.len(), 540 * 6);
            assert_eq!(iiw, want_iiw);
            streamed = Some(back);
        }
    }

    /// An engine over the shipped models with one compute permit.
    fn engine(max_queue_delay: Duration) -> Engine {
        let compute = ComputeConfig {
            threads: 1,
            max_queue_delay,
            retry_after: Duration::from_secs(1),
        };
        let model = Arc::new(Shipped { short: false });
        Engine::new(
            model,
            BatchConfig::default(),
            compute,
            Arc::new(Metrics::new()),
        )
    }

    fn runtime() -> tokio::runtime::Runtime {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap()
    }

    /// A stage runs on the caller's thread, so its panic must not unwind through the stream's
    /// task: it is an internal error, and the permit comes back.
    #[test]
    fn a_stage_that_panics_is_an_internal_error_and_gives_its_permit_back() {
        let engine = engine(Duration::from_millis(20));
        let rt = runtime();
        let r = rt.block_on(engine.stage(|| -> u32 { panic!("a bug in a stage (expected)") }));
        assert!(
            matches!(&r, Err(EngineError::Internal(m)) if m.contains("panicked")),
            "{r:?}"
        );
        assert_eq!(rt.block_on(engine.stage(|| 7)).unwrap(), 7);
    }

    /// With every permit taken, a stage waits at most `max_queue_delay`, then is refused.
    #[test]
    fn a_stage_finding_no_permit_within_the_queue_delay_is_refused() {
        let engine = engine(Duration::from_millis(20));
        let rt = runtime();
        let held = rt.block_on(engine.permit()).unwrap();
        let r = rt.block_on(engine.stage(|| 7));
        assert!(
            matches!(
                &r,
                Err(EngineError::Overloaded {
                    what: Overload::Compute { .. },
                    ..
                })
            ),
            "{r:?}"
        );
        drop(held);
        assert_eq!(rt.block_on(engine.stage(|| 7)).unwrap(), 7);
    }

    #[test]
    fn a_generator_short_of_answers_fails_the_batch() {
        let mut batch = rows(2);
        let err = run_rows(Arc::new(Shipped { short: true }))(&mut batch).unwrap_err();
        assert_eq!(err, "generator returned 1 results for 2 rows");
    }
}
