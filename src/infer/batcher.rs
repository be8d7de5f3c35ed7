//! The cross-session dynamic batcher: rows (one `Condition` per frame) from many sessions go
//! into one bounded queue; a single owner thread takes what is queued — up to `max_batch`,
//! waiting at most `max_wait` for more once it has one — runs the generator once on the whole
//! batch, in place, and hands every row back on its own `oneshot`. While a batch runs, the next
//! one queues, so batches grow with load and a lone session pays no wait. A row is filled where
//! it is and returned, so its buffers (a condition in, the generated answer out) are reused
//! frame after frame instead of allocated per frame.
//!
//! Shaped like text-embeddings-inference's queue: one owner, per-row responders, rows whose
//! stream went away are skipped (and counted), the tracing span travels with the row, and the
//! decision points report to a [`BatchObserver`] (batch size, queue delay, run time, drops).
//! The batcher is generic over the row and result types so it is tested without a model;
//! The service builds its instance over a [`super::Generator`] with [`Batcher::new`]
//! (`server::engine`).

use std::sync::Arc;
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use tokio::sync::oneshot;

/// How rows are grouped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatchConfig {
    /// Most rows per generator call.
    pub max_batch: usize,
    /// Longest the owner waits for more rows once it holds one (0: take what is queued).
    pub max_wait: Duration,
    /// Rows that may wait; beyond it `submit` fails with [`BatchError::Full`].
    pub queue_capacity: usize,
}

impl Default for BatchConfig {
    fn default() -> Self {
        BatchConfig {
            max_batch: 64,
            max_wait: Duration::from_micros(500),
            queue_capacity: 1024,
        }
    }
}

/// Why a row got no result.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum BatchError {
    #[error("inference queue is full ({0} rows waiting)")]
    Full(usize),
    #[error("inference batcher has stopped")]
    Stopped,
    #[error("inference failed: {0}")]
    Failed(String),
}

/// Callbacks at the batcher's decision points (metrics).
pub trait BatchObserver: Send + Sync + 'static {
    fn batch(&self, _rows: usize, _run: Duration) {}
    fn queued(&self, _delay: Duration) {}
    fn dropped(&self, _rows: usize) {}
}

/// An observer that records nothing.
pub struct NoObserver;
impl BatchObserver for NoObserver {}

/// What the owner thread runs on each batch: answer every row in place.
pub type RunBatch<R> = Box<dyn FnMut(&mut [R]) -> Result<(), String> + Send>;

/// Where a queued row's answer goes.
struct Reply<R> {
    enqueued: Instant,
    to: oneshot::Sender<Result<R, BatchError>>,
    span: tracing::Span,
}

struct Entry<R> {
    row: R,
    reply: Reply<R>,
}

/// Handle to the batcher; cheap to clone. The owner thread stops when every handle is gone.
pub struct Batcher<R> {
    tx: SyncSender<Entry<R>>,
    capacity: usize,
    _owner: Arc<OwnerThread>,
}

impl<R> Clone for Batcher<R> {
    fn clone(&self) -> Self {
        Batcher {
            tx: self.tx.clone(),
            capacity: self.capacity,
            _owner: self._owner.clone(),
        }
    }
}

struct OwnerThread(Option<JoinHandle<()>>);

impl Drop for OwnerThread {
    fn drop(&mut self) {
        // The thread ends by itself once the channel closes; do not join from an async
        // context that may be the last holder.
        let _ = self.0.take();
    }
}

impl<R: Send + 'static> Batcher<R> {
    /// Start the owner thread.
    pub fn new(cfg: BatchConfig, run: RunBatch<R>, observer: Arc<dyn BatchObserver>) -> Self {
        let cfg = BatchConfig {
            max_batch: cfg.max_batch.max(1),
            queue_capacity: cfg.queue_capacity.max(1),
            ..cfg
        };
        let (tx, rx) = sync_channel(cfg.queue_capacity);
        let handle = std::thread::Builder::new()
            .name("ir-batcher".into())
            .spawn(move || owner_loop(rx, cfg, run, observer))
            .expect("spawn batcher thread");
        Batcher {
            tx,
            capacity: cfg.queue_capacity,
            _owner: Arc::new(OwnerThread(Some(handle))),
        }
    }

    /// Queue a row; the receiver yields it answered. Fails at once when the queue is full
    /// (load shedding, never an unbounded queue).
    pub fn submit(&self, row: R) -> Result<oneshot::Receiver<Result<R, BatchError>>, BatchError> {
        let (to, rx) = oneshot::channel();
        let entry = Entry {
            row,
            reply: Reply {
                enqueued: Instant::now(),
                to,
                span: tracing::Span::current(),
            },
        };
        match self.tx.try_send(entry) {
            Ok(()) => Ok(rx),
            Err(TrySendError::Full(_)) => Err(BatchError::Full(self.capacity)),
            Err(TrySendError::Disconnected(_)) => Err(BatchError::Stopped),
        }
    }

    /// Queue a row and wait for it answered.
    pub async fn run(&self, row: R) -> Result<R, BatchError> {
        self.submit(row)?.await.unwrap_or(Err(BatchError::Stopped))
    }

    /// Queue a row and block this (non-async) thread until it is answered.
    pub fn run_blocking(&self, row: R) -> Result<R, BatchError> {
        self.submit(row)?
            .blocking_recv()
            .unwrap_or(Err(BatchError::Stopped))
    }
}

/// The rows of one batch and where each goes, side by side so that the rows are one slice.
struct Batch<R> {
    rows: Vec<R>,
    replies: Vec<Reply<R>>,
}

impl<R> Batch<R> {
    fn push(&mut self, e: Entry<R>) {
        self.rows.push(e.row);
        self.replies.push(e.reply);
    }

    /// Drop the rows whose stream went away (they are not run); how many went.
    fn drop_closed(&mut self) -> usize {
        let before = self.rows.len();
        let mut i = 0;
        while i < self.rows.len() {
            if self.replies[i].to.is_closed() {
                self.rows.swap_remove(i);
                self.replies.swap_remove(i);
            } else {
                i += 1;
            }
        }
        before - self.rows.len()
    }

    fn fail(&mut self, e: BatchError) {
        self.rows.clear();
        for r in self.replies.drain(..) {
            let _ = r.to.send(Err(e.clone()));
        }
    }
}

fn owner_loop<R>(
    rx: Receiver<Entry<R>>,
    cfg: BatchConfig,
    mut run: RunBatch<R>,
    observer: Arc<dyn BatchObserver>,
) {
    let mut batch = Batch {
        rows: Vec::with_capacity(cfg.max_batch),
        replies: Vec::with_capacity(cfg.max_batch),
    };
    // Block for the first row; None when every handle is gone.
    while let Ok(first) = rx.recv() {
        batch.push(first);
        let deadline = Instant::now() + cfg.max_wait;
        while batch.rows.len() < cfg.max_batch {
            match rx.try_recv() {
                Ok(e) => batch.push(e),
                Err(_) if cfg.max_wait.is_zero() => break,
                Err(_) => {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() {
                        break;
                    }
                    match rx.recv_timeout(left) {
                        Ok(e) => batch.push(e),
                        Err(RecvTimeoutError::Timeout | RecvTimeoutError::Disconnected) => break,
                    }
                }
            }
        }
        let dropped = batch.drop_closed();
        if dropped > 0 {
            observer.dropped(dropped);
        }
        if batch.rows.is_empty() {
            continue;
        }
        let now = Instant::now();
        for r in &batch.replies {
            observer.queued(now - r.enqueued);
        }
        let span = tracing::debug_span!("batch", rows = batch.rows.len());
        for r in &batch.replies {
            span.follows_from(&r.span);
        }
        let result = span.in_scope(|| run(&mut batch.rows));
        observer.batch(batch.rows.len(), now.elapsed());
        match result {
            Ok(()) => {
                for (row, r) in batch.rows.drain(..).zip(batch.replies.drain(..)) {
                    let _ = r.to.send(Ok(row));
                }
            }
            Err(msg) => batch.fail(BatchError::Failed(msg)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[derive(Default)]
    struct Sizes(Mutex<Vec<usize>>, Mutex<usize>);
    impl BatchObserver for Sizes {
        fn batch(&self, rows: usize, _: Duration) {
            self.0.lock().unwrap().push(rows);
        }
        fn dropped(&self, rows: usize) {
            *self.1.lock().unwrap() += rows;
        }
    }

    fn doubler(delay: Duration) -> RunBatch<u32> {
        Box::new(move |rows: &mut [u32]| {
            std::thread::sleep(delay);
            rows.iter_mut().for_each(|r| *r *= 2);
            Ok(())
        })
    }

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn rows_from_many_callers_share_batches_and_keep_their_answers() {
        let obs = Arc::new(Sizes::default());
        let b = Batcher::new(
            BatchConfig {
                max_batch: 16,
                max_wait: Duration::from_millis(2),
                queue_capacity: 256,
            },
            doubler(Duration::from_millis(5)),
            obs.clone(),
        );
        let tasks: Vec<_> = (0..64u32)
            .map(|i| {
                let b = b.clone();
                tokio::spawn(async move { (i, b.run(i).await.unwrap()) })
            })
            .collect();
        for t in tasks {
            let (i, o) = t.await.unwrap();
            assert_eq!(o, 2 * i);
        }
        let sizes = obs.0.lock().unwrap().clone();
        assert_eq!(sizes.iter().sum::<usize>(), 64);
        assert!(sizes.iter().all(|&s| s <= 16), "{sizes:?}");
        assert!(sizes.len() < 64, "no batching happened: {sizes:?}");
    }

    #[test]
    fn full_queue_is_refused_not_grown() {
        let b = Batcher::new(
            BatchConfig {
                max_batch: 1,
                max_wait: Duration::ZERO,
                queue_capacity: 2,
            },
            doubler(Duration::from_millis(200)),
            Arc::new(NoObserver),
        );
        let mut receivers = Vec::new();
        let mut refused = 0;
        for i in 0..8 {
            match b.submit(i) {
                Ok(r) => receivers.push(r),
                Err(BatchError::Full(2)) => refused += 1,
                Err(e) => panic!("{e}"),
            }
        }
        assert!(refused >= 4, "refused {refused}");
        for r in receivers {
            assert!(r.blocking_recv().unwrap().is_ok());
        }
    }

    #[test]
    fn dropped_callers_are_skipped_and_counted() {
        let obs = Arc::new(Sizes::default());
        let b = Batcher::new(
            BatchConfig {
                max_batch: 1,
                max_wait: Duration::ZERO,
                queue_capacity: 16,
            },
            doubler(Duration::from_millis(50)),
            obs.clone(),
        );
        let first = b.submit(1).unwrap();
        for i in 0..4 {
            drop(b.submit(i).unwrap());
        }
        assert_eq!(first.blocking_recv().unwrap(), Ok(2));
        assert_eq!(b.run_blocking(5), Ok(10));
        assert_eq!(*obs.1.lock().unwrap(), 4);
    }

    #[test]
    fn generator_errors_reach_every_row() {
        let b: Batcher<u32> = Batcher::new(
            BatchConfig::default(),
            Box::new(|_: &mut [u32]| Err("boom".to_string())),
            Arc::new(NoObserver),
        );
        assert_eq!(b.run_blocking(1), Err(BatchError::Failed("boom".into())));
    }
}
