//! `serve`: run the gRPC and HTTP service with the shipped models until SIGTERM / Ctrl-C,
//! then drain (see `server`). Every flag has an environment fallback (shown in `--help`).

use crate::infer::batcher::BatchConfig;
use crate::infer::{Backend, Generator, Models};
use crate::motion::limits::MotionLimits;
use crate::scene::SceneLimits;
use crate::server::config::{LogFormat, ServerConfig, TlsFiles};
use anyhow::{Context, bail};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

/// Inference backends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BackendArg {
    /// Pure Rust (tract), built in: needs nothing else.
    Tract,
    /// ONNX Runtime, loaded at run time from --ort-dylib / ORT_DYLIB_PATH.
    Onnxruntime,
}

/// A duration: `250ms`, `30s`, `5m`, `1h`, or plain seconds (`2.5`).
pub fn parse_duration(s: &str) -> Result<Duration, String> {
    let s = s.trim();
    let (num, unit) = match s.find(|c: char| c.is_ascii_alphabetic()) {
        Some(i) => s.split_at(i),
        None => (s, "s"),
    };
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a duration (e.g. 500ms, 30s, 5m)"))?;
    let secs = match unit.trim() {
        "ms" => v / 1000.0,
        "s" => v,
        "m" | "min" => v * 60.0,
        "h" => v * 3600.0,
        u => return Err(format!("'{u}' is not a unit: use ms, s, m or h")),
    };
    if !(secs.is_finite() && secs >= 0.0) {
        return Err(format!("'{s}' is not a non-negative duration"));
    }
    Ok(Duration::from_secs_f64(secs))
}

/// A byte size: `512`, `64KiB`, `100MiB`, `2GiB` (also KB/MB/GB as powers of 1000).
pub fn parse_bytes(s: &str) -> Result<u64, String> {
    let s = s.trim();
    let (num, unit) = match s.find(|c: char| c.is_ascii_alphabetic()) {
        Some(i) => s.split_at(i),
        None => (s, ""),
    };
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a size (e.g. 64MiB)"))?;
    let mult: f64 = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "b" => 1.0,
        "k" | "kib" => 1024.0,
        "m" | "mib" => 1024.0 * 1024.0,
        "g" | "gib" => 1024.0 * 1024.0 * 1024.0,
        "kb" => 1e3,
        "mb" => 1e6,
        "gb" => 1e9,
        u => return Err(format!("'{u}' is not a size unit: use KiB, MiB or GiB")),
    };
    let b = v * mult;
    if !(b.is_finite() && b >= 0.0) {
        return Err(format!("'{s}' is not a non-negative size"));
    }
    Ok(b as u64)
}

#[derive(Debug, clap::Args)]
pub struct Args {
    #[arg(long, help = super::models::MODELS_HELP)]
    pub models: Option<PathBuf>,
    /// Inference backend.
    #[arg(long, env = "IR_BACKEND", value_enum, default_value = "tract")]
    pub backend: BackendArg,
    /// ONNX Runtime shared library (for --backend onnxruntime).
    #[arg(long, env = "ORT_DYLIB_PATH")]
    pub ort_dylib: Option<PathBuf>,
    /// ONNX Runtime intra-op threads per decoder (batching across sessions gives the
    /// throughput; 1 suits a busy machine).
    #[arg(long, env = "IR_ORT_THREADS", default_value_t = 1)]
    pub ort_threads: usize,
    /// HTTP listen address (REST, probes, /metrics, /openapi.yaml).
    #[arg(long, env = "IR_HTTP_ADDR", default_value = "0.0.0.0:8080")]
    pub http_addr: SocketAddr,
    /// gRPC listen address (interfacerays.v1.Retargeter, health, reflection).
    #[arg(long, env = "IR_GRPC_ADDR", default_value = "0.0.0.0:50051")]
    pub grpc_addr: SocketAddr,
    /// Require this API key (`Authorization: Bearer <key>` or `x-api-key`) on both
    /// transports; probes, metrics and /openapi.yaml stay open.
    #[arg(long, env = "IR_API_KEY", hide_env_values = true)]
    pub api_key: Option<String>,
    /// TLS certificate chain (PEM) for both listeners; needs --tls-key.
    #[arg(long, env = "IR_TLS_CERT", requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,
    /// TLS private key (PEM); needs --tls-cert.
    #[arg(long, env = "IR_TLS_KEY", requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,
    /// Log format: one JSON object per line, or text.
    #[arg(long, env = "IR_LOG", value_enum, default_value = "json")]
    pub log: LogFormat,
    /// Log filter (tracing EnvFilter syntax).
    #[arg(long, env = "IR_LOG_LEVEL", default_value = "info")]
    pub log_level: String,
    /// Most open Retarget streams; more are refused with RESOURCE_EXHAUSTED.
    #[arg(long, env = "IR_MAX_SESSIONS", default_value_t = 256)]
    pub max_sessions: usize,
    /// Most unary requests in flight per transport; more are shed (RESOURCE_EXHAUSTED / 503).
    #[arg(long, env = "IR_MAX_REQUESTS", default_value_t = 64)]
    pub max_requests: usize,
    /// Deadline of unary requests (PutScene, RetargetClip, REST).
    #[arg(long, env = "IR_REQUEST_TIMEOUT", default_value = "120s", value_parser = parse_duration)]
    pub request_timeout: Duration,
    /// Deadline of one streamed frame.
    #[arg(long, env = "IR_FRAME_TIMEOUT", default_value = "10s", value_parser = parse_duration)]
    pub frame_timeout: Duration,
    /// Close a stream that sends nothing for this long.
    #[arg(long, env = "IR_IDLE_TIMEOUT", default_value = "120s", value_parser = parse_duration)]
    pub idle_timeout: Duration,
    /// Largest gRPC message / HTTP body.
    #[arg(long, env = "IR_MAX_MESSAGE_BYTES", default_value = "64MiB", value_parser = parse_bytes)]
    pub max_message_bytes: u64,
    /// Most frames in one RetargetClip or POST /v1/retarget.
    #[arg(long, env = "IR_MAX_CLIP_FRAMES", default_value_t = 100_000)]
    pub max_clip_frames: usize,
    /// Scene cache budget (estimated bytes of parsed scenes + BVHs), evicted LRU.
    #[arg(long, env = "IR_SCENE_CACHE_BYTES", default_value = "1GiB", value_parser = parse_bytes)]
    pub scene_cache_bytes: u64,
    /// Largest scene upload.
    #[arg(long, env = "IR_MAX_SCENE_BYTES", default_value = "64MiB", value_parser = parse_bytes)]
    pub max_scene_bytes: u64,
    /// Most triangles per scene.
    #[arg(long, env = "IR_MAX_SCENE_TRIANGLES", default_value_t = 2_000_000)]
    pub max_scene_triangles: usize,
    /// Most rows (frames from any sessions) per generator call.
    #[arg(long, env = "IR_MAX_BATCH", default_value_t = 64)]
    pub max_batch: usize,
    /// Longest wait for more rows once a batch has one.
    #[arg(long, env = "IR_BATCH_WAIT", default_value = "500us", value_parser = parse_duration_us)]
    pub batch_wait: Duration,
    /// Rows that may queue for inference; beyond it frames are refused (RESOURCE_EXHAUSTED).
    #[arg(long, env = "IR_BATCH_QUEUE", default_value_t = 1024)]
    pub batch_queue: usize,
    /// How many frame stages (sensing, solving) and whole clips may compute at once (default:
    /// the CPU count).
    #[arg(long, env = "IR_COMPUTE_THREADS")]
    pub compute_threads: Option<usize>,
    /// Longest a frame may wait for a compute permit; beyond it the frame is refused
    /// (RESOURCE_EXHAUSTED, Retry-After) instead of answered late.
    #[arg(long, env = "IR_MAX_QUEUE_DELAY", default_value = "500ms", value_parser = parse_duration)]
    pub max_queue_delay: Duration,
    /// Longest a stream's next frame may wait behind the stream's earlier frames, counted from
    /// its arrival or, when the client sent it ahead, from its place in real time (`start.fps`);
    /// beyond it the stream ends RESOURCE_EXHAUSTED with Retry-After, after the answers of every
    /// earlier frame, instead of answering ever later (docs/RELIABILITY.md "Overload").
    #[arg(long, env = "IR_MAX_FRAME_LAG", default_value = "1s", value_parser = parse_duration)]
    pub max_frame_lag: Duration,
    /// Send GOAWAY to gRPC connections of this age, so new calls rebalance across replicas;
    /// streams already open on the connection go on (see --max-connection-age-grace).
    #[arg(long, env = "IR_MAX_CONNECTION_AGE", default_value = "10m", value_parser = parse_duration)]
    pub max_connection_age: Duration,
    /// How long streams may go on after the GOAWAY of --max-connection-age before the connection
    /// is closed hard. The default (24h) never cuts a live character's session; a short grace
    /// ends every stream older than age + grace mid-motion.
    #[arg(long, env = "IR_MAX_CONNECTION_AGE_GRACE", default_value = "24h", value_parser = parse_duration)]
    pub max_connection_age_grace: Duration,
    /// HTTP/2 keepalive ping interval.
    #[arg(long, env = "IR_KEEPALIVE", default_value = "30s", value_parser = parse_duration)]
    pub keepalive: Duration,
    /// After SIGTERM, how long live streams may go on before the server ends them (every
    /// received frame is answered first).
    #[arg(long, env = "IR_DRAIN_GRACE", default_value = "20s", value_parser = parse_duration)]
    pub drain_grace: Duration,
    /// Send a resume token (RetargetedFrame.resume_token) every this many frames of a stream,
    /// so a client can continue on a new connection where it left off; 0: never.
    #[arg(long, env = "IR_RESUME_EVERY", default_value_t = 30)]
    pub resume_every: u64,
    /// Secret that signs resume tokens. Give every replica the same one so a stream resumes
    /// on any of them; unset: a random secret, tokens only resume on this process.
    #[arg(long, env = "IR_RESUME_SECRET", hide_env_values = true)]
    pub resume_secret: Option<String>,
    /// Resume tokens older than this are refused.
    #[arg(long, env = "IR_RESUME_MAX_AGE", default_value = "1h", value_parser = parse_duration)]
    pub resume_max_age: Duration,
    /// After SIGTERM, how long /readyz answers 503 before the listeners close (so probes see
    /// the drain rather than a refused connection).
    #[arg(long, env = "IR_DRAIN_DELAY", default_value = "2s", value_parser = parse_duration)]
    pub drain_delay: Duration,
    /// Client positions (joints, hips, scene vertices) must lie within ±this many metres of
    /// the origin on every axis; beyond it they are refused as INVALID_ARGUMENT.
    #[arg(long, env = "IR_WORLD_BOUND", default_value_t = crate::motion::limits::DEFAULT_WORLD_BOUND)]
    pub world_bound: f32,
}

/// `parse_duration`, with `us` (microseconds) too.
fn parse_duration_us(s: &str) -> Result<Duration, String> {
    match s.trim().strip_suffix("us") {
        Some(n) => n
            .trim()
            .parse::<u64>()
            .map(Duration::from_micros)
            .map_err(|_| format!("'{s}' is not a duration")),
        None => parse_duration(s),
    }
}

impl Args {
    pub fn config(&self) -> anyhow::Result<ServerConfig> {
        let d = ServerConfig::default();
        let tls = match (&self.tls_cert, &self.tls_key) {
            (Some(cert), Some(key)) => Some(TlsFiles {
                cert: cert.clone(),
                key: key.clone(),
            }),
            (None, None) => None,
            _ => bail!("--tls-cert and --tls-key go together"),
        };
        Ok(ServerConfig {
            http_addr: self.http_addr,
            grpc_addr: self.grpc_addr,
            api_key: self.api_key.clone().filter(|k| !k.is_empty()),
            tls,
            max_sessions: self.max_sessions,
            max_requests: self.max_requests,
            request_timeout: self.request_timeout,
            frame_timeout: self.frame_timeout,
            idle_timeout: self.idle_timeout,
            max_message_bytes: usize::try_from(self.max_message_bytes).unwrap_or(usize::MAX),
            max_clip_frames: self.max_clip_frames,
            scene_cache_bytes: self.scene_cache_bytes,
            scene_limits: SceneLimits {
                max_bytes: self.max_scene_bytes,
                max_triangles: self.max_scene_triangles,
            },
            batch: BatchConfig {
                max_batch: self.max_batch,
                max_wait: self.batch_wait,
                queue_capacity: self.batch_queue,
            },
            compute_threads: self.compute_threads.unwrap_or(d.compute_threads),
            max_queue_delay: self.max_queue_delay,
            max_frame_lag: self.max_frame_lag,
            max_connection_age: self.max_connection_age,
            max_connection_age_grace: self.max_connection_age_grace,
            keepalive_interval: self.keepalive,
            keepalive_timeout: d.keepalive_timeout,
            drain_grace: self.drain_grace,
            drain_delay: self.drain_delay,
            retry_after: d.retry_after,
            resume_every: self.resume_every,
            resume_secret: self.resume_secret.clone().filter(|s| !s.is_empty()),
            resume_max_age: self.resume_max_age,
            motion_limits: MotionLimits::new(self.world_bound)
                .map_err(|e| anyhow::anyhow!("--world-bound: {e}"))?,
        })
    }
}

fn init_logging(format: LogFormat, level: &str) -> anyhow::Result<()> {
    let filter = tracing_subscriber::EnvFilter::try_new(level)
        .with_context(|| format!("--log-level '{level}'"))?;
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr);
    let result = match format {
        LogFormat::Json => builder
            .json()
            .flatten_event(true)
            .with_current_span(true)
            .with_span_list(false)
            .try_init(),
        LogFormat::Text => builder.try_init(),
    };
    result.map_err(|e| anyhow::anyhow!("logging: {e}"))
}

/// Resolves on SIGTERM or Ctrl-C.
async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => tracing::info!("Ctrl-C: shutting down"),
        _ = term => tracing::info!("SIGTERM: shutting down"),
    }
}

pub fn run(a: Args) -> anyhow::Result<()> {
    init_logging(a.log, &a.log_level)?;
    let cfg = a.config()?;
    let backend = match a.backend {
        BackendArg::Tract => Backend::Tract,
        BackendArg::Onnxruntime => Backend::OnnxRuntime {
            dylib: a.ort_dylib.clone(),
            threads: a.ort_threads,
        },
    };
    let dir = super::models::resolve(a.models.as_deref())?;
    let models = Models::load(&dir, &backend)
        .with_context(|| format!("loading models from {}", dir.display()))?;
    let model: Arc<dyn Generator> = Arc::new(models);
    tracing::info!(
        variant = %model.info().variant,
        backend = %model.info().backend,
        models = %dir.display(),
        "models loaded"
    );
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("ir-async")
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(crate::server::serve(cfg, model, shutdown_signal(), |b| {
        // One machine-readable line per listener on stdout (tests and scripts read it).
        println!("grpc listening on {}", b.grpc);
        println!("http listening on {}", b.http);
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_and_sizes() {
        assert_eq!(parse_duration("250ms"), Ok(Duration::from_millis(250)));
        assert_eq!(parse_duration("2"), Ok(Duration::from_secs(2)));
        assert_eq!(parse_duration("5m"), Ok(Duration::from_secs(300)));
        assert!(parse_duration("fast").is_err());
        assert_eq!(parse_duration_us("500us"), Ok(Duration::from_micros(500)));
        assert_eq!(parse_bytes("64MiB"), Ok(64 << 20));
        assert_eq!(parse_bytes("1GiB"), Ok(1 << 30));
        assert!(parse_bytes("3 parsecs").is_err());
    }
}
