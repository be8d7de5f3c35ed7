//! The compute side shared by every session: the loaded generators behind the cross-session
//! batcher, and a bounded pool for the per-frame CPU work (sensing, solving). Nothing here
//! runs on the async runtime's threads.

use super::error::{ApiError, ErrorKind};
use super::metrics::Metrics;
use super::wire::FrameTimes;
use crate::infer::batcher::{BatchConfig, BatchError, BatchObserver, Batcher};
use crate::infer::{Condition, Generated, Generator, InferError, ModelInfo};
use crate::retarget::{Session, StepOutput};
use crate::skeleton::Pose;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::sync::Semaphore;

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

fn batch_error(e: BatchError, retry_after: Duration) -> ApiError {
    match e {
        BatchError::Full(_) => ApiError::overloaded("inference queue", retry_after),
        BatchError::Stopped => ApiError::new(ErrorKind::Unavailable, e.to_string()),
        BatchError::Failed(m) => ApiError::internal(format!("inference failed: {m}")),
    }
}

/// Generators + batcher + compute pool.
pub struct Engine {
    model: Arc<dyn Generator>,
    batcher: Batcher<Condition, Generated>,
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
        let m = model.clone();
        let batcher = Batcher::new(
            batch,
            Box::new(move |rows: &[&Condition], out: &mut Vec<Generated>| {
                m.generate(rows, out).map_err(|e| e.to_string())
            }),
            Arc::new(Observe(metrics)),
        );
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

    /// Run `f` on the blocking pool, at most `compute_threads` at a time. A frame that would
    /// wait longer than `max_queue_delay` for a thread is refused (RESOURCE_EXHAUSTED with
    /// Retry-After): under overload a real-time client gets a fast, clear answer instead of
    /// ever later ones.
    pub async fn compute<T: Send + 'static>(
        &self,
        f: impl FnOnce() -> T + Send + 'static,
    ) -> Result<T, ApiError> {
        let wait = tokio::time::timeout(self.max_queue_delay, self.compute.clone().acquire_owned());
        let _permit = wait
            .await
            .map_err(|_| {
                ApiError::new(
                    ErrorKind::ResourceExhausted,
                    format!(
                        "server is overloaded: no compute thread free within {:?} \
                         (--max-queue-delay); retry later or on another replica",
                        self.max_queue_delay
                    ),
                )
                .with_retry_after(self.retry_after)
            })?
            .map_err(|_| ApiError::new(ErrorKind::Unavailable, "compute pool closed"))?;
        tokio::task::spawn_blocking(f)
            .await
            .map_err(|e| ApiError::internal(format!("compute task failed: {e}")))
    }

    /// One streamed frame: sensing on the compute pool, the generators through the batcher
    /// (awaited, no thread held), hand targets and the solve on the compute pool. The session
    /// travels into each stage and back; `None` when a stage lost it (a panic).
    pub async fn step(
        &self,
        mut session: Session,
        pose: Pose,
    ) -> (Option<Session>, Result<(StepOutput, FrameTimes), ApiError>) {
        let t0 = Instant::now();
        let ticks = match session.push(&pose) {
            Ok(n) => n,
            Err(e) => {
                let e = super::retarget_error(&e, super::ErrorContext::Stream);
                return (Some(session), Err(e));
            }
        };
        let mut times = FrameTimes::default();
        for i in 0..ticks {
            let (s, r) = self.tick(session, i).await;
            match (s, r) {
                (Some(s), Ok(t)) => {
                    session = s;
                    times.sensing += t.sensing;
                    times.inference += t.inference;
                    times.solve += t.solve;
                }
                (s, Err(e)) => return (s, Err(e)),
                (None, Ok(_)) => return (None, Err(ApiError::internal("session lost"))),
            }
        }
        times.total = t0.elapsed();
        let answer = session
            .answer()
            .map(|out| (out, times))
            .map_err(|e| super::retarget_error(&e, super::ErrorContext::Stream));
        (Some(session), answer)
    }

    /// One model tick of the last pushed frame ([`Session::push`]).
    async fn tick(
        &self,
        mut session: Session,
        tick: usize,
    ) -> (Option<Session>, Result<FrameTimes, ApiError>) {
        let t0 = Instant::now();
        let prepared = self
            .compute(move || {
                let c = match session.tick(tick) {
                    Some(pose) => session.prepare(&pose).cloned(),
                    None => Err(crate::retarget::RetargetError::Order),
                };
                (session, c)
            })
            .await;
        let (mut session, condition) = match prepared {
            Ok((s, Ok(c))) => (s, c),
            Ok((s, Err(e))) => {
                return (
                    Some(s),
                    Err(super::retarget_error(&e, super::ErrorContext::Stream)),
                );
            }
            Err(e) => return (None, Err(e)),
        };
        let t1 = Instant::now();
        let generated = match self.batcher.run(condition).await {
            Ok(g) => g,
            Err(e) => return (Some(session), Err(batch_error(e, self.retry_after))),
        };
        let t2 = Instant::now();
        let finished = self
            .compute(move || {
                let out = session.finish(&generated).map(drop);
                (session, out)
            })
            .await;
        match finished {
            Ok((s, Ok(()))) => {
                let t3 = Instant::now();
                let times = FrameTimes {
                    sensing: t1 - t0,
                    inference: t2 - t1,
                    solve: t3 - t2,
                    total: t3 - t0,
                };
                (Some(s), Ok(times))
            }
            Ok((s, Err(e))) => (
                Some(s),
                Err(super::retarget_error(&e, super::ErrorContext::Stream)),
            ),
            Err(e) => (None, Err(e)),
        }
    }

    /// A [`Generator`] whose calls go through the batcher, for whole clips run on a blocking
    /// thread (`retarget::retarget_clip`): their rows batch with the live sessions'.
    pub fn batched(&self) -> BatchedGenerator {
        BatchedGenerator {
            model: self.model.clone(),
            batcher: self.batcher.clone(),
        }
    }
}

/// See [`Engine::batched`].
pub struct BatchedGenerator {
    model: Arc<dyn Generator>,
    batcher: Batcher<Condition, Generated>,
}

impl Generator for BatchedGenerator {
    fn info(&self) -> &ModelInfo {
        self.model.info()
    }

    fn generate(&self, rows: &[&Condition], out: &mut Vec<Generated>) -> Result<(), InferError> {
        out.clear();
        let pending: Vec<_> = rows
            .iter()
            .map(|&r| self.batcher.submit(r.clone()))
            .collect();
        for p in pending {
            let g = p
                .map_err(|e| InferError::Backend(e.to_string()))?
                .blocking_recv()
                .map_err(|_| InferError::Backend("inference batcher stopped".into()))?
                .map_err(|e| InferError::Backend(e.to_string()))?;
            out.push(g);
        }
        Ok(())
    }
}
