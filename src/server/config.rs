//! Server settings: what `serve`'s flags fill in (`serve --help`; docs/ARCHITECTURE.md "Module
//! map").

use crate::infer::batcher::BatchConfig;
use crate::motion::limits::MotionLimits;
use crate::scene::SceneLimits;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

/// PEM certificate chain and private key for TLS on both listeners.
#[derive(Clone, Debug)]
pub struct TlsFiles {
    pub cert: PathBuf,
    pub key: PathBuf,
}

/// Log line format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum LogFormat {
    /// One JSON object per line (span fields such as `session` included).
    #[default]
    Json,
    /// Human-readable lines.
    Text,
}

#[derive(Clone, Debug)]
pub struct ServerConfig {
    pub http_addr: SocketAddr,
    pub grpc_addr: SocketAddr,
    /// Required on every request except probes, metrics and the API description.
    pub api_key: Option<String>,
    pub tls: Option<TlsFiles>,
    /// Open Retarget streams at most; the next is RESOURCE_EXHAUSTED.
    pub max_sessions: usize,
    /// Unary requests (both transports) in flight at most; the next is shed.
    pub max_requests: usize,
    /// Whole-request deadline of unary calls (PutScene, RetargetClip, REST).
    pub request_timeout: Duration,
    /// Deadline of one streamed frame, from receipt to response.
    pub frame_timeout: Duration,
    /// A stream with no message for this long is ended (DEADLINE_EXCEEDED).
    pub idle_timeout: Duration,
    /// Largest gRPC message and HTTP body, in bytes.
    pub max_message_bytes: usize,
    /// Most frames in one RetargetClip / POST /v1/retarget.
    pub max_clip_frames: usize,
    pub scene_cache_bytes: u64,
    pub scene_limits: SceneLimits,
    pub batch: BatchConfig,
    /// Compute permits: how many frame stages (sensing, solving: the per-frame CPU work outside
    /// inference) and whole clips run at once.
    pub compute_threads: usize,
    /// Longest a frame waits for a compute permit before it is refused RESOURCE_EXHAUSTED.
    pub max_queue_delay: Duration,
    /// Longest a stream's next frame may have waited behind its earlier frames (counted from
    /// its arrival, or its place in real time when sent ahead) before the stream is ended
    /// RESOURCE_EXHAUSTED, after the answers of every earlier frame.
    pub max_frame_lag: Duration,
    /// GOAWAY after this age: new calls go elsewhere, open streams continue.
    pub max_connection_age: Duration,
    /// Hard close this long after the GOAWAY; long (24 h) so no live stream is cut.
    pub max_connection_age_grace: Duration,
    pub keepalive_interval: Duration,
    pub keepalive_timeout: Duration,
    /// After SIGTERM: how long live streams may continue before they are ended.
    pub drain_grace: Duration,
    /// After SIGTERM: how long `/readyz` answers 503 (and gRPC health NOT_SERVING) before the
    /// listeners close, so probes and load balancers see the drain instead of a refused
    /// connection.
    pub drain_delay: Duration,
    /// Retry-After sent with load-shedding refusals.
    pub retry_after: Duration,
    /// A resume token every this many stream frames; 0: none.
    pub resume_every: u64,
    /// Signs resume tokens; `None`: a random per-process secret.
    pub resume_secret: Option<String>,
    /// Oldest resume token accepted.
    pub resume_max_age: Duration,
    /// Plausibility limits on client motion (world bound of positions, quaternion norms).
    pub motion_limits: MotionLimits,
}

impl Default for ServerConfig {
    fn default() -> Self {
        ServerConfig {
            http_addr: "0.0.0.0:8080".parse().expect("literal address"),
            grpc_addr: "0.0.0.0:50051".parse().expect("literal address"),
            api_key: None,
            tls: None,
            max_sessions: 256,
            max_requests: 64,
            request_timeout: Duration::from_secs(120),
            frame_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(120),
            max_message_bytes: 64 << 20,
            max_clip_frames: 100_000,
            scene_cache_bytes: 1 << 30,
            scene_limits: SceneLimits::default(),
            batch: BatchConfig::default(),
            compute_threads: std::thread::available_parallelism().map_or(2, |n| n.get()),
            max_queue_delay: Duration::from_millis(500),
            max_frame_lag: Duration::from_secs(1),
            max_connection_age: Duration::from_secs(600),
            max_connection_age_grace: Duration::from_secs(24 * 3600),
            keepalive_interval: Duration::from_secs(30),
            keepalive_timeout: Duration::from_secs(10),
            drain_grace: Duration::from_secs(20),
            drain_delay: Duration::from_secs(2),
            retry_after: Duration::from_secs(1),
            resume_every: 30,
            resume_secret: None,
            resume_max_age: Duration::from_secs(3600),
            motion_limits: MotionLimits::default(),
        }
    }
}
