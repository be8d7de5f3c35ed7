//! The service (docs/ARCHITECTURE.md "A streamed frame through the server"): gRPC (tonic) and
//! HTTP (axum) transports over one shared core — the scene cache, the cross-session inference
//! batcher and `retarget::Session`.
//! Transports only translate wire types to domain types, enforce limits and schedule work;
//! neither calls the other, and each owns its listener (`grpc::serve`, `http::serve`).
//!
//! - [`grpc`], [`http`]: the transports, each with its own request types and its one mapping
//!   of domain errors (`grpc::errors`, `http::errors`); [`wire`]: proto ↔ domain (gRPC);
//!   [`coords`]: client coordinate systems; [`input`]: client-input checks both share.
//! - [`cache`]: scenes by content id; [`engine`]: batcher + compute pool. Both return domain
//!   errors ([`cache::CacheError`], [`engine::EngineError`]) that know no transport.
//! - [`layers`]: auth and load shedding (both transports); [`metrics`]; [`error`]: the wire
//!   error both transports render (gRPC status or problem+json).
//! - [`viewer`]: the browser viewer's embedded static files, served by the HTTP router.
//!
//! Shutdown ([`serve`]'s `shutdown` future, SIGTERM in the CLI): readiness turns false
//! (`/readyz` 503) and gRPC health NOT_SERVING, new streams are refused UNAVAILABLE; after
//! `drain_delay` both listeners stop accepting, live streams go on for `drain_grace`, then
//! each answers the frame it holds and ends with UNAVAILABLE; the function returns when every
//! connection is closed.

pub mod cache;
pub mod config;
pub mod coords;
pub mod engine;
pub mod error;
#[cfg(test)]
mod error_cases;
pub mod extract;
pub mod grpc;
pub mod http;
pub mod input;
pub mod layers;
pub mod metrics;
pub mod proto;
pub mod resume;
pub mod viewer;
pub mod wire;

use crate::infer::Generator;
use crate::retarget::{SessionConfig, StepOutput};
use crate::skeleton::Pose;
use anyhow::Context;
use cache::SceneCache;
use config::ServerConfig;
use engine::{Engine, EngineError, FrameTimes};
use error::ApiError;
use metrics::{Metrics, TransportLabel};
use std::future::Future;
use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};
use tokio::sync::{OwnedSemaphorePermit, Semaphore, watch};

/// Shutdown state, watched by readiness and by every stream.
pub struct Drain {
    draining: AtomicBool,
    stop_streams: watch::Sender<bool>,
}

impl Drain {
    fn new() -> Drain {
        Drain {
            draining: AtomicBool::new(false),
            stop_streams: watch::channel(false).0,
        }
    }

    pub fn is_draining(&self) -> bool {
        self.draining.load(Ordering::SeqCst)
    }

    /// Becomes true when live streams must end.
    pub fn stop_streams(&self) -> watch::Receiver<bool> {
        self.stop_streams.subscribe()
    }
}

/// What every handler shares.
pub struct AppState {
    pub cfg: ServerConfig,
    pub cache: SceneCache,
    pub metrics: Arc<Metrics>,
    pub engine: Engine,
    pub drain: Drain,
    pub tokens: resume::Tokens,
    sessions: Arc<Semaphore>,
    started: Instant,
}

/// An open stream's claim on a session slot; frees it (and the gauge) when dropped.
pub struct SessionGuard {
    pub id: String,
    _permit: OwnedSemaphorePermit,
    metrics: Arc<Metrics>,
}

impl Drop for SessionGuard {
    fn drop(&mut self) {
        self.metrics.sessions_active.dec();
    }
}

static SESSION_COUNTER: AtomicU64 = AtomicU64::new(0);

/// A short unique id for logs: process-random prefix + counter.
pub fn new_session_id() -> String {
    static PREFIX: std::sync::OnceLock<u32> = std::sync::OnceLock::new();
    let p = PREFIX.get_or_init(rand::random::<u32>);
    let n = SESSION_COUNTER.fetch_add(1, Ordering::Relaxed);
    format!("{p:08x}-{n}")
}

impl AppState {
    pub fn new(cfg: ServerConfig, model: Arc<dyn Generator>) -> AppState {
        let metrics = Arc::new(Metrics::new());
        let cache = SceneCache::new(
            cfg.scene_cache_bytes,
            cfg.scene_limits,
            cfg.motion_limits,
            metrics.clone(),
        );
        let tokens = resume::Tokens::new(
            cfg.resume_secret.as_deref().map(str::as_bytes),
            cfg.resume_max_age,
        );
        let compute = engine::ComputeConfig {
            threads: cfg.compute_threads,
            max_queue_delay: cfg.max_queue_delay,
            retry_after: cfg.retry_after,
        };
        let engine = Engine::new(model, cfg.batch, compute, metrics.clone());
        AppState {
            tokens,
            sessions: Arc::new(Semaphore::new(cfg.max_sessions.max(1))),
            cfg,
            cache,
            metrics,
            engine,
            drain: Drain::new(),
            started: Instant::now(),
        }
    }

    /// Claim a session slot for a stream: unavailable while draining, overloaded when full
    /// (the caller counts that as shed, under its transport).
    pub fn open_session(&self) -> Result<SessionGuard, EngineError> {
        if self.drain.is_draining() {
            return Err(EngineError::Unavailable(
                "server is shutting down; connect to another replica".into(),
            ));
        }
        let permit =
            self.sessions
                .clone()
                .try_acquire_owned()
                .map_err(|_| EngineError::Overloaded {
                    what: engine::Overload::Sessions,
                    retry_after: self.cfg.retry_after,
                })?;
        self.metrics.sessions_active.inc();
        self.metrics.sessions_total.inc();
        Ok(SessionGuard {
            id: new_session_id(),
            _permit: permit,
            metrics: self.metrics.clone(),
        })
    }

    pub fn sessions_active(&self) -> usize {
        self.cfg.max_sessions.max(1) - self.sessions.available_permits()
    }

    pub fn uptime(&self) -> Duration {
        self.started.elapsed()
    }

    /// Render an error as a status, counting it.
    pub fn status(&self, e: ApiError) -> tonic::Status {
        self.metrics.error("grpc", e.grpc_code());
        e.to_status()
    }

    pub fn record_frame(&self, transport: &'static str, t: &FrameTimes) {
        self.metrics
            .frames
            .get_or_create(&TransportLabel { transport })
            .inc();
        self.metrics.stage("sensing", t.sensing);
        self.metrics.stage("inference", t.inference);
        self.metrics.stage("solve", t.solve);
        self.metrics.stage("total", t.total);
    }
}

/// A whole clip through `retarget::retarget_clip` on a blocking thread, its generator calls
/// batched with the live sessions'.
pub async fn run_clip(
    st: &AppState,
    cfg: SessionConfig,
    poses: Vec<Pose>,
) -> Result<Vec<StepOutput>, EngineError> {
    Ok(run_clip_observed(st, cfg, poses, |_, _| ()).await?.0)
}

/// [`run_clip`], and per frame what `look` reads off the session after the frame
/// (`retarget::retarget_clip_observed`).
pub async fn run_clip_observed<T: Send + 'static>(
    st: &AppState,
    cfg: SessionConfig,
    poses: Vec<Pose>,
    look: impl Fn(&crate::retarget::Session, &StepOutput) -> T + Send + 'static,
) -> Result<(Vec<StepOutput>, Vec<T>), EngineError> {
    let generator = st.engine.batched();
    let (out, seen) = tokio::task::spawn_blocking(move || {
        let mut seen = Vec::with_capacity(poses.len());
        crate::retarget::retarget_clip_observed(cfg, &poses, &generator, |s, o| {
            seen.push(look(s, o))
        })
        .map(|out| (out, seen))
    })
    .await
    .map_err(|e| EngineError::Internal(format!("clip task failed: {e}")))??;
    for o in &out {
        st.record_frame("clip", &FrameTimes::of(o));
    }
    Ok((out, seen))
}

/// TCP_NODELAY on an accepted socket: a stream's small frames go out at once instead of
/// waiting for the previous segment's ACK (Nagle), which costs a round trip per frame. Set on
/// the socket itself because `serve_with_incoming*` bypasses tonic's `tcp_nodelay(true)`;
/// both listeners ([`grpc::serve`], [`http::serve`]) set it.
pub fn set_nodelay(tcp: &mut tokio::net::TcpStream) {
    if let Err(e) = tcp.set_nodelay(true) {
        tracing::debug!(error = %e, "could not set TCP_NODELAY on an accepted connection");
    }
}

/// Addresses the listeners are bound to (port 0 resolved).
#[derive(Clone, Copy, Debug)]
pub struct Bound {
    pub grpc: SocketAddr,
    pub http: SocketAddr,
}

/// Run both transports until `shutdown` resolves, then drain (module doc). `on_bound` is
/// called once both listeners are bound.
pub async fn serve(
    cfg: ServerConfig,
    model: Arc<dyn Generator>,
    shutdown: impl Future<Output = ()> + Send + 'static,
    on_bound: impl FnOnce(Bound) + Send,
) -> anyhow::Result<()> {
    let state = Arc::new(AppState::new(cfg.clone(), model));

    let grpc_listener = tokio::net::TcpListener::bind(cfg.grpc_addr)
        .await
        .with_context(|| format!("binding the gRPC address {}", cfg.grpc_addr))?;
    let http_listener = tokio::net::TcpListener::bind(cfg.http_addr)
        .await
        .with_context(|| format!("binding the HTTP address {}", cfg.http_addr))?;
    let bound = Bound {
        grpc: grpc_listener.local_addr()?,
        http: http_listener.local_addr()?,
    };

    // Stop accepting: one signal for both listeners.
    let (accepting_tx, accepting_rx) = watch::channel(true);
    let stopped = |mut rx: watch::Receiver<bool>| async move {
        let _ = rx.wait_for(|a| !*a).await;
    };

    let grpc =
        grpc::serve::run(state.clone(), grpc_listener, stopped(accepting_rx.clone())).await?;
    let http = http::serve::run(state.clone(), http_listener, stopped(accepting_rx)).await?;

    on_bound(bound);
    tracing::info!(grpc = %bound.grpc, http = %bound.http, "listening");
    shutdown.await;

    tracing::info!(
        sessions = state.sessions_active(),
        grace = ?cfg.drain_grace,
        "draining: not ready, no new connections or streams"
    );
    state.drain.draining.store(true, Ordering::SeqCst);
    grpc.not_serving().await;
    // Probes see 503 for a while before the listeners close and they see connection refused.
    tokio::time::sleep(cfg.drain_delay).await;
    let _ = accepting_tx.send(false);
    // Live streams continue for the grace period (or until they all end).
    let deadline = Instant::now() + cfg.drain_grace;
    while state.sessions_active() > 0 && Instant::now() < deadline {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let _ = state.drain.stop_streams.send(true);
    let hard = Duration::from_secs(10) + cfg.frame_timeout;
    let joined = tokio::time::timeout(hard, async {
        let g = grpc.join().await;
        let h = http.await;
        (g, h)
    })
    .await;
    match joined {
        Ok((g, h)) => {
            g?;
            h.context("HTTP task")??;
        }
        Err(_) => tracing::warn!("connections still open after the drain; exiting anyway"),
    }
    tracing::info!("drained");
    Ok(())
}
