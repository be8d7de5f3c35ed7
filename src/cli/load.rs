//! `load`: a gRPC load generator. N concurrent Retarget streams, each sending F frames per
//! second for T seconds over one scene pair, measuring every frame's latency (send → its
//! answer) — what ghz cannot, as it only times whole streams. `--sweep` runs one step per
//! stream count against the same server and reads, around each step, the server's batch sizes,
//! CPU and RSS (its `/metrics`, or `/proc/<pid>`) and the generator's own CPU. `--ghz` runs a
//! ghz config file (deploy/ghz) and prints ghz's summary beside the per-frame percentiles.

mod ghz;
mod probe;
mod stream;

use crate::server::proto::{self, retargeter_client::RetargeterClient};
use crate::skeleton::{JOINT_COUNT, Pose, Skeleton};
use anyhow::{Context, bail};
use bytes::Bytes;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use stream::{Outgoing, StreamResult};
use tonic::metadata::MetadataValue;
use tonic::transport::{Channel, Endpoint};

const DEFAULT_ADDR: &str = "http://127.0.0.1:50051";
const DEFAULT_METRICS: &str = "http://127.0.0.1:8080/metrics";

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Server gRPC address [default: http://127.0.0.1:50051, or the ghz config's host].
    #[arg(long, env = "IR_LOAD_ADDR")]
    pub addr: Option<String>,
    /// Concurrent sessions (streams).
    #[arg(long, default_value_t = 8)]
    pub sessions: usize,
    /// Frames per second each session sends.
    #[arg(long, default_value_t = 30.0)]
    pub fps: f32,
    /// How long each session streams, in seconds.
    #[arg(long, default_value_t = 10.0)]
    pub seconds: f32,
    /// Source clip: motion JSON or BVH (canonical-compatible rig, centimetres). Default: a
    /// synthesized clip of --kind.
    #[arg(long)]
    pub clip: Option<PathBuf>,
    /// Source scene file (GLB/glTF/OBJ). Default: the synthesized layout of the clip.
    #[arg(long)]
    pub source: Option<PathBuf>,
    /// Target scene file. Default: a layout of --target-kind.
    #[arg(long)]
    pub target: Option<PathBuf>,
    /// Layout kind of the synthesized source clip and scene.
    #[arg(long, default_value = "chair_desk")]
    pub kind: String,
    /// Layout kind of the synthesized target scene.
    #[arg(long, default_value = "chair_desk")]
    pub target_kind: String,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// API key sent as `authorization: Bearer`.
    #[arg(long, env = "IR_API_KEY", hide_env_values = true)]
    pub api_key: Option<String>,
    /// Write the report as JSON here too.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Stream counts to run one after the other against the same server, e.g.
    /// `16,32,64,128,160,192` (each step --seconds long); replaces --sessions.
    #[arg(long, value_delimiter = ',', conflicts_with = "ghz")]
    pub sweep: Vec<usize>,
    /// Seconds between sweep steps, for the previous step's streams to close.
    #[arg(long, default_value_t = 2.0)]
    pub pause: f32,
    /// The server's Prometheus endpoint (plain HTTP), read around each step for the mean
    /// batch size, its CPU and RSS; `none` to read nothing. [default: http://127.0.0.1:8080/metrics]
    #[arg(long)]
    pub metrics: Option<String>,
    /// The server's process id, when it runs on this machine: its CPU and RSS from /proc.
    #[arg(long)]
    pub server_pid: Option<u32>,
    /// Streams per HTTP/2 connection (separate game clients would each have their own).
    #[arg(long, default_value_t = 8)]
    pub streams_per_connection: usize,
    /// Worker threads of the generator's own runtime; one keeps it off the server's core.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Fail unless every frame sent was answered and no stream ended with an error.
    #[arg(long)]
    pub require_all: bool,
    /// Fail if the server's RSS after the last step exceeds its RSS after the warm-up steps
    /// by more than this many percent.
    #[arg(long)]
    pub max_rss_growth: Option<f64>,
    /// Steps that only warm the server up: `--max-rss-growth` counts from its RSS after the
    /// last of them (allocator arenas and caches take more than a minute to reach their size
    /// at a high stream count; BENCHMARKS.md).
    #[arg(long, default_value_t = 1)]
    pub warm_up_steps: usize,
    /// Run a ghz config file (deploy/ghz/*.json): its data file, stream interval, concurrency,
    /// connections and total or duration. Prints ghz's summary and the per-frame latencies.
    #[arg(long)]
    pub ghz: Option<PathBuf>,
}

/// A source clip as world transforms per canonical joint.
struct Frames {
    fps: f32,
    height: f32,
    frames: Vec<Vec<proto::Transform>>,
}

fn transforms(skel: &Skeleton, pose: &Pose) -> Vec<proto::Transform> {
    let g = skel.forward(pose);
    (0..JOINT_COUNT)
        .map(|i| {
            let (p, q) = (g.positions[i], g.rotations[i]);
            proto::Transform {
                position: Some(proto::Vec3 {
                    x: p.x,
                    y: p.y,
                    z: p.z,
                }),
                rotation: Some(proto::Quat {
                    x: q.x,
                    y: q.y,
                    z: q.z,
                    w: q.w,
                }),
            }
        })
        .collect()
}

fn frames_of(skel: &Skeleton, fps: f32, poses: &[Pose]) -> Frames {
    Frames {
        fps,
        height: skel.height,
        frames: poses.iter().map(|p| transforms(skel, p)).collect(),
    }
}

fn load_clip(path: &std::path::Path) -> anyhow::Result<Frames> {
    let text = std::fs::read_to_string(path).with_context(|| path.display().to_string())?;
    if text.trim_start().starts_with("HIERARCHY") {
        let file = crate::motion::bvh::parse(&path.display().to_string(), &text)?;
        let clip = crate::motion::clip::MotionClip::from_bvh(
            &file,
            &crate::motion::bvh::BvhImport::CENTIMETRES,
        );
        let map = clip.joint_map(&Default::default())?;
        let skel = Skeleton::default();
        Ok(frames_of(&skel, clip.fps, &clip.to_canonical_poses(&map)))
    } else {
        let c = crate::motion::json::read(&text)
            .with_context(|| format!("{}: motion JSON", path.display()))?;
        Ok(frames_of(&c.skeleton, c.fps, &c.poses))
    }
}

/// A plausible synthesized clip and its furniture as GLB (as `synth-clip` makes them).
fn synth_clip(kind: &str, seed: u64) -> anyhow::Result<(Frames, Vec<u8>)> {
    use crate::synth::furniture::{Layout, LayoutKind, Split};
    use rand::SeedableRng;
    let Some(kind) = LayoutKind::ALL.into_iter().find(|k| k.name() == kind) else {
        bail!("--kind: unknown layout kind '{kind}'");
    };
    for attempt in 0..crate::synth::dataset::MAX_ATTEMPTS as u64 {
        let mut rng =
            rand_chacha::ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1000).wrapping_add(attempt));
        let layout = Layout::sample(kind, Split::Train, &mut rng);
        let scene = layout.scene()?;
        let script = crate::synth::catalog::sample_script(kind, Split::Train, &mut rng);
        let Ok(bound) = crate::synth::script::bind(&script, &layout, &scene) else {
            continue;
        };
        let clip = crate::synth::motion::perform::perform(&bound.plan);
        let (report, _) = crate::synth::check::check(&clip, &scene);
        if !report.failures().is_empty() {
            continue;
        }
        let glb = crate::scene::export::to_glb_bytes(&layout.meshes)?;
        return Ok((frames_of(&clip.skeleton, clip.fps, &clip.poses), glb));
    }
    bail!("no plausible {} clip for seed {seed}", kind.name())
}

fn synth_scene(kind: &str, seed: u64) -> anyhow::Result<Vec<u8>> {
    use crate::synth::furniture::{Layout, LayoutKind, Split};
    use rand::SeedableRng;
    let Some(kind) = LayoutKind::ALL.into_iter().find(|k| k.name() == kind) else {
        bail!("--target-kind: unknown layout kind '{kind}'");
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let layout = Layout::sample(kind, Split::Test, &mut rng);
    Ok(crate::scene::export::to_glb_bytes(&layout.meshes)?)
}

/// One step of a run: what its streams measured and what the server and generator used.
#[derive(Debug, Default, serde::Serialize)]
struct Step {
    streams: usize,
    frames_sent: u64,
    frames_answered: u64,
    /// Answered / sent.
    answered_share: f64,
    achieved_fps_total: f64,
    achieved_fps_per_stream: f64,
    latency_ms: Percentiles,
    errors: BTreeMap<String, u64>,
    /// Rows per generator call during the step (server `/metrics`).
    mean_batch: Option<f64>,
    /// Cores the server used on average during the step.
    server_cpu_cores: Option<f64>,
    server_rss_mb: Option<f64>,
    /// Cores the load generator itself used.
    load_cpu_cores: f64,
    seconds: f64,
}

#[derive(Debug, Default, serde::Serialize)]
struct Percentiles {
    p50: f64,
    p90: f64,
    p99: f64,
    max: f64,
}

/// Nearest-rank percentiles of microsecond latencies, in milliseconds.
fn percentiles(us: &mut [u32]) -> Percentiles {
    us.sort_unstable();
    let at = |p: f64| -> f64 {
        if us.is_empty() {
            return 0.0;
        }
        let i = ((us.len() as f64 - 1.0) * p).round() as usize;
        us[i.min(us.len() - 1)] as f64 / 1e3
    };
    Percentiles {
        p50: at(0.50),
        p90: at(0.90),
        p99: at(0.99),
        max: at(1.0),
    }
}

/// Where the server's counters come from.
struct Probe {
    metrics: Option<String>,
    pid: Option<u32>,
}

impl Probe {
    /// A reading, or none (said once) when the server exposes nothing we can reach.
    async fn read(&mut self) -> probe::Snapshot {
        match probe::snapshot(self.metrics.as_deref(), self.pid).await {
            Ok(s) => s,
            Err(e) => {
                eprintln!(
                    "load: {e:#}; server batch, CPU and RSS not reported (--metrics none to silence)"
                );
                self.metrics = None;
                probe::snapshot(None, self.pid).await.unwrap_or_default()
            }
        }
    }
}

fn delta(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    Some(b? - a?)
}

/// Channels for `streams` streams, `per` streams to a connection.
async fn connect(
    addr: &str,
    streams: usize,
    per: usize,
    connect_timeout: Option<Duration>,
) -> anyhow::Result<Vec<Channel>> {
    let n = streams.div_ceil(per.max(1)).max(1);
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let mut e = Endpoint::from_shared(addr.to_string())
            .with_context(|| format!("--addr {addr}"))?
            .tcp_nodelay(true);
        if let Some(t) = connect_timeout {
            e = e.connect_timeout(t);
        }
        out.push(
            e.connect()
                .await
                .with_context(|| format!("connecting to {addr}"))?,
        );
    }
    Ok(out)
}

fn with_key<T>(msg: T, key: &Option<String>) -> anyhow::Result<tonic::Request<T>> {
    let mut r = tonic::Request::new(msg);
    if let Some(k) = key {
        let v: MetadataValue<_> = format!("Bearer {k}").parse()?;
        r.metadata_mut().insert("authorization", v);
    }
    Ok(r)
}

async fn put_scene(
    client: &mut RetargeterClient<Channel>,
    bytes: Vec<u8>,
    key: &Option<String>,
) -> anyhow::Result<String> {
    let req = proto::PutSceneRequest {
        scene: Some(proto::SceneUpload {
            content: Some(proto::scene_upload::Content::File(proto::SceneFile {
                data: bytes.into(),
                ..Default::default()
            })),
            ..Default::default()
        }),
    };
    Ok(client.put_scene(with_key(req, key)?).await?.into_inner().id)
}

/// What every stream of a step sends.
struct Workload {
    start: Arc<Vec<Outgoing>>,
    clip: Arc<Vec<Bytes>>,
    interval: Duration,
    frames: usize,
}

/// One step: `streams` streams for the workload, staggered over one frame interval, with the
/// server and the generator measured around it.
async fn step(
    a: &Args,
    addr: &str,
    work: &Workload,
    streams: usize,
    probe: &mut Probe,
) -> anyhow::Result<Step> {
    let channels = connect(addr, streams, a.streams_per_connection, None).await?;
    let before = probe.read().await;
    let own0 = probe::own_cpu_seconds();
    let t0 = Instant::now();
    let tasks: Vec<_> = (0..streams)
        .map(|i| {
            let plan = stream::Plan {
                messages: work.start.clone(),
                clip: work.clip.clone(),
                frames: work.frames,
                interval: work.interval,
                offset: work.interval.mul_f64(i as f64 / streams as f64),
                api_key: a.api_key.clone(),
                timeout: None,
            };
            tokio::spawn(stream::run(channels[i % channels.len()].clone(), plan))
        })
        .collect();
    let mut results = Vec::with_capacity(streams);
    for t in tasks {
        results.push(t.await?);
    }
    let wall = t0.elapsed().as_secs_f64();
    let own = probe::own_cpu_seconds() - own0;
    let after = probe.read().await;
    Ok(summarize(streams, &results, wall, own, &before, &after))
}

fn summarize(
    streams: usize,
    results: &[StreamResult],
    wall: f64,
    own_cpu: f64,
    before: &probe::Snapshot,
    after: &probe::Snapshot,
) -> Step {
    let sent: u64 = results.iter().map(|r| r.sent).sum();
    let mut all: Vec<u32> = Vec::with_capacity(results.iter().map(|r| r.latencies_us.len()).sum());
    for r in results.iter() {
        all.extend_from_slice(&r.latencies_us);
    }
    let answered = all.len() as u64;
    let rows = delta(before.batch_rows, after.batch_rows);
    let batches = delta(before.batches, after.batches).filter(|&b| b > 0.0);
    Step {
        streams,
        frames_sent: sent,
        frames_answered: answered,
        answered_share: if sent == 0 {
            0.0
        } else {
            answered as f64 / sent as f64
        },
        achieved_fps_total: answered as f64 / wall,
        achieved_fps_per_stream: answered as f64 / wall / streams.max(1) as f64,
        latency_ms: percentiles(&mut all),
        errors: stream::count_errors(results.iter()),
        mean_batch: rows.zip(batches).map(|(r, b)| r / b),
        server_cpu_cores: delta(before.cpu_seconds, after.cpu_seconds).map(|c| c / wall),
        server_rss_mb: after.rss_bytes.map(|b| b / 1e6),
        load_cpu_cores: own_cpu / wall,
        seconds: wall,
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.digits$}"))
}

const HEADER: &str = "streams     sent answered  share  FPS total  FPS/stream   p50 ms   p90 ms   p99 ms   max ms  batch  srv CPU  srv RSS MB  load CPU  errors";

fn row(s: &Step) -> String {
    format!(
        "{:>7} {:>8} {:>8} {:>5.1}% {:>10.1} {:>11.1} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>6} {:>8} {:>11} {:>9.2}  {}",
        s.streams,
        s.frames_sent,
        s.frames_answered,
        s.answered_share * 100.0,
        s.achieved_fps_total,
        s.achieved_fps_per_stream,
        s.latency_ms.p50,
        s.latency_ms.p90,
        s.latency_ms.p99,
        s.latency_ms.max,
        opt(s.mean_batch, 1),
        opt(s.server_cpu_cores, 2),
        opt(s.server_rss_mb, 1),
        s.load_cpu_cores,
        if s.errors.is_empty() {
            "none".to_string()
        } else {
            format!("{:?}", s.errors)
        }
    )
}

/// `--require-all` and `--max-rss-growth` over the steps; the reasons a run fails.
fn checks(a: &Args, steps: &[Step]) -> Vec<String> {
    let mut fails = Vec::new();
    if a.require_all {
        for s in steps {
            if s.frames_answered < s.frames_sent || !s.errors.is_empty() {
                fails.push(format!(
                    "{} streams: {} of {} frames answered, errors {:?}",
                    s.streams, s.frames_answered, s.frames_sent, s.errors
                ));
            }
        }
    }
    if let Some(max) = a.max_rss_growth {
        let w = a.warm_up_steps;
        let rss = |s: Option<&Step>| s.and_then(|s| s.server_rss_mb);
        match (rss(steps.get(w.wrapping_sub(1))), rss(steps.last())) {
            (Some(first), Some(last)) if steps.len() > w => {
                let growth = (last / first - 1.0) * 100.0;
                eprintln!(
                    "load: server RSS {first:.1} MB after {w} warm-up step(s), {last:.1} MB \
                     after the last: {growth:+.1} %"
                );
                if growth > max {
                    fails.push(format!("server RSS grew {growth:.1} % (more than {max} %)"));
                }
            }
            _ => fails.push(format!(
                "--max-rss-growth needs more steps than --warm-up-steps ({w}) and the server's \
                 RSS (--server-pid or --metrics)"
            )),
        }
    }
    fails
}

fn validate(a: &Args) -> anyhow::Result<()> {
    if a.sessions == 0 || a.sweep.contains(&0) {
        bail!("--sessions and every --sweep count must be positive");
    }
    if !(a.fps.is_finite() && a.fps > 0.0) {
        bail!("--fps must be a positive number, got {}", a.fps);
    }
    if !(a.seconds.is_finite() && a.seconds > 0.0) {
        bail!("--seconds must be a positive number, got {}", a.seconds);
    }
    if !(a.pause.is_finite() && a.pause >= 0.0) {
        bail!("--pause must be zero or more seconds, got {}", a.pause);
    }
    if a.threads == 0 || a.streams_per_connection == 0 || a.warm_up_steps == 0 {
        bail!("--threads, --streams-per-connection and --warm-up-steps must be positive");
    }
    if a.max_rss_growth
        .is_some_and(|g| !(g.is_finite() && g >= 0.0))
    {
        bail!("--max-rss-growth must be a percentage of zero or more");
    }
    Ok(())
}

pub fn run(a: Args) -> anyhow::Result<()> {
    validate(&a)?;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(a.threads)
        .enable_all()
        .build()?;
    let metrics = match a.metrics.as_deref() {
        Some("none") => None,
        Some(u) => {
            probe::split_url(u)?;
            Some(u.to_string())
        }
        None => Some(DEFAULT_METRICS.to_string()),
    };
    let mut probe = Probe {
        metrics,
        pid: a.server_pid,
    };
    let steps = if let Some(cfg) = &a.ghz {
        rt.block_on(run_ghz(&a, cfg, &mut probe))?
    } else {
        rt.block_on(run_sweep(&a, &mut probe))?
    };
    if let Some(p) = &a.json {
        let report = serde_json::json!({
            "target_fps_per_stream": a.fps,
            "seconds_per_step": a.seconds,
            "steps": steps,
        });
        std::fs::write(p, serde_json::to_string_pretty(&report)?)
            .with_context(|| format!("--json {}", p.display()))?;
    }
    let fails = checks(&a, &steps);
    if !fails.is_empty() {
        bail!("{}", fails.join("; "));
    }
    Ok(())
}

async fn run_sweep(a: &Args, probe: &mut Probe) -> anyhow::Result<Vec<Step>> {
    let addr = a.addr.clone().unwrap_or_else(|| DEFAULT_ADDR.into());
    let (frames, synth_glb) = match &a.clip {
        Some(p) => (load_clip(p)?, None),
        None => {
            let (f, glb) = synth_clip(&a.kind, a.seed)?;
            (f, Some(glb))
        }
    };
    let source_bytes = match (&a.source, synth_glb) {
        (Some(p), _) => std::fs::read(p).with_context(|| p.display().to_string())?,
        (None, Some(glb)) => glb,
        (None, None) => bail!("--source is needed with --clip"),
    };
    let target_bytes = match &a.target {
        Some(p) => std::fs::read(p).with_context(|| p.display().to_string())?,
        None => synth_scene(&a.target_kind, a.seed.wrapping_add(7))?,
    };
    let channel = connect(&addr, 1, 1, None).await?.remove(0);
    let max = 256 << 20;
    let mut client = RetargeterClient::new(channel)
        .max_decoding_message_size(max)
        .max_encoding_message_size(max);
    let source = put_scene(&mut client, source_bytes, &a.api_key).await?;
    let target = put_scene(&mut client, target_bytes, &a.api_key).await?;
    let start = proto::RetargetStart {
        source: Some(proto::SceneRef {
            scene: Some(proto::scene_ref::Scene::Id(source)),
        }),
        target: Some(proto::SceneRef {
            scene: Some(proto::scene_ref::Scene::Id(target)),
        }),
        skeleton: None,
        coordinate_system: proto::CoordinateSystem::Gltf as i32,
        fps: frames.fps,
        options: Some(proto::RetargetOptions {
            height: frames.height,
            ..Default::default()
        }),
        ..Default::default()
    };
    let start = Outgoing::encoded(&proto::RetargetRequest {
        message: Some(proto::retarget_request::Message::Start(start)),
    });
    let clip_len = frames.frames.len();
    let work = Workload {
        start: Arc::new(vec![start]),
        clip: Arc::new(
            frames
                .frames
                .into_iter()
                .map(stream::encoded_joints)
                .collect(),
        ),
        interval: Duration::from_secs_f64(1.0 / a.fps as f64),
        frames: (a.seconds as f64 * a.fps as f64).round().max(1.0) as usize,
    };
    let counts = if a.sweep.is_empty() {
        vec![a.sessions]
    } else {
        a.sweep.clone()
    };
    eprintln!(
        "load: {counts:?} streams × {} FPS × {} s against {addr} ({clip_len} clip frames, {} streams per connection, {} generator thread(s))",
        a.fps, a.seconds, a.streams_per_connection, a.threads
    );
    println!("{HEADER}");
    let mut steps = Vec::with_capacity(counts.len());
    for (i, &n) in counts.iter().enumerate() {
        if i > 0 {
            tokio::time::sleep(Duration::from_secs_f32(a.pause)).await;
        }
        let s = step(a, &addr, &work, n, probe).await?;
        println!("{}", row(&s));
        steps.push(s);
    }
    Ok(steps)
}

/// A ghz config: `concurrency` workers, each running one stream of the data file after
/// another, until `total` streams have started or `duration` has passed.
async fn run_ghz(a: &Args, path: &std::path::Path, probe: &mut Probe) -> anyhow::Result<Vec<Step>> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let cfg = ghz::Config::read(path)?;
    let addr = a
        .addr
        .clone()
        .unwrap_or_else(|| format!("http://{}", cfg.host));
    let data = ghz::read_data(&cfg.data_file)?;
    let messages: Vec<Outgoing> = data
        .into_iter()
        .map(|b| Outgoing::Encoded(b.into()))
        .collect();
    let frames_per_stream = messages.len() - 1;
    eprintln!(
        "load: ghz config {} ({}): {} workers over {} connections, {} messages per stream every {:?}, {} against {addr}",
        path.display(),
        cfg.name.as_deref().unwrap_or("unnamed"),
        cfg.concurrency,
        cfg.connections,
        messages.len(),
        cfg.stream_interval,
        match cfg.duration {
            Some(d) => format!("for {d:?}"),
            None => format!("{} streams", cfg.total.unwrap_or(0)),
        },
    );
    let mut api_key = a.api_key.clone();
    for (k, v) in &cfg.metadata {
        match k.to_ascii_lowercase().as_str() {
            "authorization" => api_key = Some(v.trim_start_matches("Bearer ").to_string()),
            "x-api-key" => api_key = Some(v.clone()),
            _ => bail!("ghz config metadata.{k}: only authorization and x-api-key are sent"),
        }
    }
    let channels = connect(&addr, cfg.connections, 1, cfg.connect_timeout).await?;
    let before = probe.read().await;
    let own0 = probe::own_cpu_seconds();
    let t0 = Instant::now();
    let deadline = cfg.duration.map(|d| t0 + d);
    let started = Arc::new(AtomicUsize::new(0));
    let messages = Arc::new(messages);
    let clip: Arc<Vec<Bytes>> = Arc::new(Vec::new());
    let workers: Vec<_> = (0..cfg.concurrency)
        .map(|w| {
            let (started, messages, clip) = (started.clone(), messages.clone(), clip.clone());
            let channel = channels[w % channels.len()].clone();
            let (cfg, api_key) = (cfg.clone(), api_key.clone());
            tokio::spawn(async move {
                let mut done = Vec::new();
                loop {
                    if deadline.is_some_and(|d| Instant::now() >= d) {
                        break;
                    }
                    let n = started.fetch_add(1, Ordering::Relaxed);
                    if cfg.total.is_some_and(|t| n >= t) {
                        break;
                    }
                    let plan = stream::Plan {
                        messages: messages.clone(),
                        clip: clip.clone(),
                        frames: 0,
                        interval: cfg.stream_interval,
                        offset: Duration::ZERO,
                        api_key: api_key.clone(),
                        timeout: cfg.timeout,
                    };
                    let run = stream::run(channel.clone(), plan);
                    let r = match (deadline, cfg.duration_stop) {
                        (Some(d), ghz::DurationStop::Close) => {
                            match tokio::time::timeout_at(tokio::time::Instant::from_std(d), run)
                                .await
                            {
                                Ok(r) => r,
                                Err(_) => StreamResult {
                                    error: Some("Canceled".into()),
                                    duration: t0.elapsed(),
                                    ..Default::default()
                                },
                            }
                        }
                        (Some(d), ghz::DurationStop::Ignore) => {
                            let r = run.await;
                            if Instant::now() > d {
                                continue;
                            }
                            r
                        }
                        _ => run.await,
                    };
                    done.push(r);
                }
                done
            })
        })
        .collect();
    let mut results = Vec::new();
    for w in workers {
        results.extend(w.await?);
    }
    let wall = t0.elapsed();
    let own = probe::own_cpu_seconds() - own0;
    let after = probe.read().await;
    let mut statuses: BTreeMap<String, u64> = stream::count_errors(results.iter());
    let ok = results.iter().filter(|r| r.error.is_none()).count() as u64;
    if ok > 0 {
        statuses.insert("OK".into(), ok);
    }
    let calls: Vec<Duration> = results.iter().map(|r| r.duration).collect();
    print!(
        "{}",
        ghz::summary(cfg.name.as_deref(), wall, &calls, &statuses)
    );
    let s = summarize(
        cfg.concurrency,
        &results,
        wall.as_secs_f64(),
        own,
        &before,
        &after,
    );
    println!(
        "\nPer-frame latency (send → answer, {} frames of {} streams, {frames_per_stream} per stream):",
        s.frames_answered,
        calls.len()
    );
    println!("{HEADER}");
    println!("{}", row(&s));
    Ok(vec![s])
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        load: Args,
    }

    fn args(flags: &[&str]) -> Args {
        let argv = std::iter::once("load").chain(flags.iter().copied());
        Cli::try_parse_from(argv).unwrap().load
    }

    fn steps(rss: &[f64]) -> Vec<Step> {
        rss.iter()
            .map(|&r| Step {
                server_rss_mb: Some(r),
                ..Default::default()
            })
            .collect()
    }

    #[test]
    fn rss_growth_counts_from_the_last_warm_up_step() {
        // A server still warming up over the first two steps, flat after.
        let rss = steps(&[100.0, 112.0, 115.0, 115.5, 116.0]);
        let one = checks(&args(&["--max-rss-growth", "5"]), &rss);
        assert_eq!(one.len(), 1, "{one:?}");
        assert!(one[0].contains("16.0 %"), "{one:?}");
        let three = args(&["--max-rss-growth", "5", "--warm-up-steps", "3"]);
        assert!(checks(&three, &rss).is_empty());
        let all = args(&["--max-rss-growth", "5", "--warm-up-steps", "5"]);
        let fails = checks(&all, &rss);
        assert!(
            fails[0].contains("more steps than --warm-up-steps (5)"),
            "{fails:?}"
        );
        assert!(validate(&args(&["--warm-up-steps", "0"])).is_err());
    }
}
