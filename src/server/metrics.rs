//! Prometheus metrics of the service, in one registry owned by the server state and rendered
//! at `GET /metrics` (OpenMetrics text).

use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{Histogram, exponential_buckets};
use prometheus_client::registry::Registry;
use std::sync::atomic::AtomicU64;
use std::time::Duration;

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct StageLabel {
    /// sensing, inference, solve, total.
    pub stage: &'static str,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct TransportLabel {
    /// grpc or http.
    pub transport: &'static str,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct ErrorLabel {
    pub transport: &'static str,
    /// gRPC code name.
    pub code: &'static str,
}

fn seconds_buckets() -> impl Iterator<Item = f64> {
    // 50 µs .. ~3.3 s.
    exponential_buckets(50e-6, 2.0, 17)
}

/// Every metric the server records.
pub struct Metrics {
    registry: Registry,
    pub stage_seconds: Family<StageLabel, Histogram>,
    pub frames: Family<TransportLabel, Counter>,
    pub errors: Family<ErrorLabel, Counter>,
    pub shed: Family<TransportLabel, Counter>,
    pub sessions_active: Gauge,
    pub sessions_total: Counter,
    pub batch_size: Histogram,
    pub batch_queue_seconds: Histogram,
    pub batch_run_seconds: Histogram,
    pub batch_dropped: Counter,
    pub cache_hits: Counter,
    pub cache_misses: Counter,
    pub cache_builds: Counter,
    pub cache_bytes: Gauge<u64, AtomicU64>,
    pub cache_entries: Gauge<u64, AtomicU64>,
}

impl Default for Metrics {
    fn default() -> Self {
        Metrics::new()
    }
}

impl Metrics {
    pub fn new() -> Metrics {
        let mut registry = Registry::with_prefix("interfacerays");
        let stage_seconds = Family::<StageLabel, Histogram>::new_with_constructor(|| {
            Histogram::new(seconds_buckets())
        });
        registry.register(
            "frame_stage_seconds",
            "Per-frame wall time by stage (sensing, inference incl. batch wait, solve, total)",
            stage_seconds.clone(),
        );
        let frames = Family::<TransportLabel, Counter>::default();
        registry.register("frames", "Frames retargeted", frames.clone());
        let errors = Family::<ErrorLabel, Counter>::default();
        registry.register(
            "errors",
            "Requests or streams ended by an error status",
            errors.clone(),
        );
        let shed = Family::<TransportLabel, Counter>::default();
        registry.register(
            "shed",
            "Requests refused by load shedding (RESOURCE_EXHAUSTED / 503)",
            shed.clone(),
        );
        let sessions_active = Gauge::default();
        registry.register(
            "sessions_active",
            "Open Retarget streams",
            sessions_active.clone(),
        );
        let sessions_total = Counter::default();
        registry.register(
            "sessions",
            "Retarget streams started",
            sessions_total.clone(),
        );
        let batch_size = Histogram::new(exponential_buckets(1.0, 2.0, 10));
        registry.register(
            "batch_size",
            "Rows per generator call (cross-session batch)",
            batch_size.clone(),
        );
        let batch_queue_seconds = Histogram::new(seconds_buckets());
        registry.register(
            "batch_queue_seconds",
            "Time a row waited in the batch queue",
            batch_queue_seconds.clone(),
        );
        let batch_run_seconds = Histogram::new(seconds_buckets());
        registry.register(
            "batch_run_seconds",
            "Wall time of one generator call",
            batch_run_seconds.clone(),
        );
        let batch_dropped = Counter::default();
        registry.register(
            "batch_dropped",
            "Queued rows skipped because their stream went away",
            batch_dropped.clone(),
        );
        let cache_hits = Counter::default();
        registry.register("scene_cache_hits", "Scene cache hits", cache_hits.clone());
        let cache_misses = Counter::default();
        registry.register(
            "scene_cache_misses",
            "Scene cache misses (id lookups that failed, uploads not yet cached)",
            cache_misses.clone(),
        );
        let cache_builds = Counter::default();
        registry.register(
            "scene_cache_builds",
            "Scenes parsed and BVH-built",
            cache_builds.clone(),
        );
        let cache_bytes = Gauge::<u64, AtomicU64>::default();
        registry.register(
            "scene_cache_bytes",
            "Estimated bytes held by cached scenes",
            cache_bytes.clone(),
        );
        let cache_entries = Gauge::<u64, AtomicU64>::default();
        registry.register(
            "scene_cache_entries",
            "Scenes cached",
            cache_entries.clone(),
        );
        Metrics {
            registry,
            stage_seconds,
            frames,
            errors,
            shed,
            sessions_active,
            sessions_total,
            batch_size,
            batch_queue_seconds,
            batch_run_seconds,
            batch_dropped,
            cache_hits,
            cache_misses,
            cache_builds,
            cache_bytes,
            cache_entries,
        }
    }

    pub fn stage(&self, stage: &'static str, d: Duration) {
        self.stage_seconds
            .get_or_create(&StageLabel { stage })
            .observe(d.as_secs_f64());
    }

    pub fn error(&self, transport: &'static str, code: tonic::Code) {
        let code = match code {
            tonic::Code::InvalidArgument => "INVALID_ARGUMENT",
            tonic::Code::FailedPrecondition => "FAILED_PRECONDITION",
            tonic::Code::NotFound => "NOT_FOUND",
            tonic::Code::ResourceExhausted => "RESOURCE_EXHAUSTED",
            tonic::Code::Unauthenticated => "UNAUTHENTICATED",
            tonic::Code::Unavailable => "UNAVAILABLE",
            tonic::Code::DeadlineExceeded => "DEADLINE_EXCEEDED",
            tonic::Code::Cancelled => "CANCELLED",
            _ => "INTERNAL",
        };
        self.errors
            .get_or_create(&ErrorLabel { transport, code })
            .inc();
    }

    /// OpenMetrics text of the registry.
    pub fn render(&self) -> String {
        let mut out = String::new();
        // Writing into a String cannot fail.
        let _ = prometheus_client::encoding::text::encode(&mut out, &self.registry);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_names() {
        let m = Metrics::new();
        m.stage("solve", Duration::from_millis(2));
        m.sessions_active.inc();
        m.cache_hits.inc();
        let text = m.render();
        assert!(
            text.contains("interfacerays_frame_stage_seconds_bucket{"),
            "{text}"
        );
        assert!(text.contains("interfacerays_sessions_active 1"), "{text}");
        assert!(
            text.contains("interfacerays_scene_cache_hits_total 1"),
            "{text}"
        );
        assert!(text.ends_with("# EOF\n"));
    }
}
