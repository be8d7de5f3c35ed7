//! The gRPC transport (tonic): `interfacerays.v1.Retargeter`. One `retarget::Session` per
//! stream, owned by the stream's task; frames are answered one by one, in order. [`serve`]
//! runs the listener; [`errors`] is the one mapping of domain errors to gRPC errors.

pub mod codec;
pub mod errors;
mod lag;
pub mod serve;

use super::engine::{EngineError, FrameTimes};
use super::error::{ApiError, ErrorKind};
use super::layers::KeyPending;
use super::metrics::TransportLabel;
use super::proto::{self, retargeter_server::Retargeter};
use super::wire::{self, FrameDecoder};
use super::{AppState, SessionGuard};
use crate::retarget::{Session, SessionConfig};
use errors::Frames;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Instant;
use tokio::sync::mpsc;
use tokio::sync::mpsc::error::TrySendError;
use tokio_stream::Stream;
use tokio_stream::wrappers::ReceiverStream;
use tonic::{Request, Response, Status, Streaming};
use tracing::Instrument;

/// Responses buffered per stream before the stream task waits for the client to read.
const STREAM_BUFFER: usize = 16;

pub struct GrpcService {
    state: Arc<AppState>,
}

impl GrpcService {
    pub fn new(state: Arc<AppState>) -> GrpcService {
        GrpcService { state }
    }
}

/// Render an error as a status, counting it.
fn status(st: &AppState, e: ApiError) -> Status {
    st.metrics.error("grpc", e.grpc_code());
    e.to_status()
}

type ResponseStream =
    Pin<Box<dyn tokio_stream::Stream<Item = Result<proto::RetargetResponse, Status>> + Send>>;

/// A checked start message: the session's config, its frame decoder and acknowledgement.
pub struct Opened {
    pub cfg: SessionConfig,
    pub decoder: FrameDecoder,
    pub started: proto::SessionStarted,
    pub to_client: super::coords::Conversion,
}

/// Validate a start message (at `field`) and resolve its scenes; `frames` says which call.
pub async fn open(
    state: &AppState,
    s: &proto::RetargetStart,
    field: &str,
    frames: Frames,
    session_id: &str,
) -> Result<Opened, ApiError> {
    let coords =
        wire::coordinate_system(s.coordinate_system, &format!("{field}.coordinate_system"))?;
    let decoder = FrameDecoder::new(
        s.skeleton.as_ref(),
        coords,
        state.cfg.motion_limits,
        &format!("{field}.skeleton"),
    )?;
    let source = wire::scene(&state.cache, s.source.as_ref(), &format!("{field}.source")).await?;
    let target = wire::scene(&state.cache, s.target.as_ref(), &format!("{field}.target")).await?;
    // As REST and the CLI do for a BVH: an unset height is measured from the rig's bind pose.
    let measured = s.skeleton.as_ref().and_then(|_| decoder.bind_height());
    let cfg = wire::session_config(
        source.clone(),
        target.clone(),
        s.fps,
        s.options.as_ref(),
        measured,
    )
    .map_err(|e| errors::retarget(&e, frames))?;
    let info = state.engine.info();
    Ok(Opened {
        cfg,
        decoder,
        started: proto::SessionStarted {
            session_id: session_id.to_string(),
            source_scene_id: source.id().to_string(),
            target_scene_id: target.id().to_string(),
            model_variant: info.variant.clone(),
            backend: info.backend.to_string(),
            joint_names: crate::skeleton::Joint::NAMES
                .iter()
                .map(|s| s.to_string())
                .collect(),
            next_index: 0,
        },
        to_client: coords.from_server(),
    })
}

#[tonic::async_trait]
impl Retargeter for GrpcService {
    async fn put_scene(
        &self,
        req: Request<proto::PutSceneRequest>,
    ) -> Result<Response<proto::PutSceneResponse>, Status> {
        let st = &self.state;
        let result = async {
            let up = req
                .get_ref()
                .scene
                .as_ref()
                .ok_or_else(|| ApiError::invalid("scene", "missing"))?;
            let upload = wire::upload(up, "scene")?;
            let (scene, cached) = st.cache.put(upload, "scene").await.map_err(errors::cache)?;
            Ok::<_, ApiError>(proto::PutSceneResponse {
                id: scene.id().to_string(),
                info: Some(wire::scene_info(&scene)),
                cached,
            })
        }
        .await;
        result.map(Response::new).map_err(|e| status(st, e))
    }

    type RetargetStream = ResponseStream;

    async fn retarget(
        &self,
        req: Request<Streaming<proto::RetargetRequest>>,
    ) -> Result<Response<Self::RetargetStream>, Status> {
        let st = self.state.clone();
        let guard = st.open_session().map_err(|e| {
            if matches!(e, EngineError::Overloaded { .. }) {
                st.metrics
                    .shed
                    .get_or_create(&TransportLabel { transport: "grpc" })
                    .inc();
            }
            status(&st, errors::engine(e, Frames::Stream))
        })?;
        let pending = req.extensions().get::<KeyPending>().cloned();
        let inbound = req.into_inner();
        let (tx, rx) = mpsc::channel(STREAM_BUFFER);
        let span = tracing::info_span!("session", session = %guard.id, transport = "grpc");
        tokio::spawn(run_stream(st, guard, pending, inbound, tx).instrument(span));
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }

    async fn retarget_clip(
        &self,
        req: Request<proto::RetargetClipRequest>,
    ) -> Result<Response<proto::RetargetClipResponse>, Status> {
        let st = self.state.clone();
        let id = super::new_session_id();
        let span = tracing::info_span!("clip", session = %id, transport = "grpc");
        let pending = req.extensions().get::<KeyPending>().cloned();
        let result = clip(&st, pending, req.into_inner(), &id)
            .instrument(span)
            .await;
        result.map(Response::new).map_err(|e| status(&st, e))
    }
}

async fn clip(
    st: &Arc<AppState>,
    pending: Option<KeyPending>,
    req: proto::RetargetClipRequest,
    id: &str,
) -> Result<proto::RetargetClipResponse, ApiError> {
    let start = req.start.as_ref();
    if let Some(p) = &pending {
        p.check(start.map_or("", |s| s.api_key.as_str()), "start.api_key")?;
    }
    let start = start.ok_or_else(|| ApiError::invalid("start", "missing"))?;
    if req.frames.is_empty() {
        return Err(ApiError::invalid("frames", "at least one frame is needed"));
    }
    if req.frames.len() > st.cfg.max_clip_frames {
        return Err(ApiError::new(
            ErrorKind::ResourceExhausted,
            format!(
                "{} frames is over the limit of {} per clip: stream them with Retarget",
                req.frames.len(),
                st.cfg.max_clip_frames
            ),
        )
        .with_field("frames"));
    }
    let Opened {
        cfg,
        mut decoder,
        started,
        to_client,
    } = open(st, start, "start", Frames::Clip, id).await?;
    let mut poses = Vec::with_capacity(req.frames.len());
    // The client's own frames, to answer on its skeleton.
    let mut client_frames = Vec::new();
    for (i, f) in req.frames.iter().enumerate() {
        let field = format!("frames[{i}]");
        if f.index != i as u64 {
            return Err(ApiError::invalid(
                format!("{field}.index"),
                format!("expected {i}, got {}", f.index),
            ));
        }
        poses.push(decoder.decode(&f.joints, &field)?);
        if start.skeleton.is_some() {
            client_frames.push(decoder.frame().to_vec());
        }
    }
    let warnings =
        crate::retarget::seat_warning(&crate::retarget::seated_without_seat(&cfg, &poses));
    let outputs = super::run_clip(st, cfg, poses)
        .await
        .map_err(|e| errors::engine(e, Frames::Clip))?;
    let frames = outputs
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let mut f = wire::encode_frame(o, &to_client, FrameTimes::of(o));
            if let Some(frame) = client_frames.get(i) {
                f.rig = decoder.rig_pose_of(&o.global, frame, &to_client);
            }
            f
        })
        .collect();
    Ok(proto::RetargetClipResponse {
        session: Some(started),
        frames,
        warnings: warnings.into_iter().collect(),
    })
}

/// Why a stream's loop ended.
enum End {
    /// The client half-closed after its last frame: end with OK.
    ClientDone,
    /// The client went away (reset, disconnect) or stopped reading.
    ClientGone,
    /// Drain grace is over: every received frame was answered.
    Drained,
    Error(ApiError),
}

/// A request message the stream could not read. A message the decoder refused (over the size
/// limit, not protobuf) ends the stream with a status, since the client is still there to read
/// it; a transport failure means the client went away.
fn inbound_error(e: &Status, field: &str, limit: usize) -> End {
    match e.code() {
        tonic::Code::OutOfRange | tonic::Code::ResourceExhausted => {
            End::Error(ApiError::message_too_large(e.message(), limit).with_field(field))
        }
        // Only the codec answers INVALID_ARGUMENT here: not protobuf.
        tonic::Code::InvalidArgument => End::Error(ApiError::invalid(
            field,
            format!("not a valid RetargetRequest: {}", e.message()),
        )),
        _ => End::ClientGone,
    }
}

type Inbound = Streaming<proto::RetargetRequest>;
type Outbound = mpsc::Sender<Result<proto::RetargetResponse, Status>>;

/// The next request if the stream has one buffered, without waiting; `None` when it must wait
/// for the client (it has caught up).
fn buffered(inbound: &mut Inbound) -> Option<Result<Option<proto::RetargetRequest>, Status>> {
    let mut cx = Context::from_waker(std::task::Waker::noop());
    match Pin::new(inbound).poll_next(&mut cx) {
        Poll::Ready(m) => Some(m.transpose()),
        Poll::Pending => None,
    }
}

/// Sends an answer; the time spent waiting for the client to make room (it did not read) is
/// the client's, not the server's lag. `false`: the client went away.
async fn answer(tx: &Outbound, msg: proto::RetargetResponse, lag: &mut lag::Lag) -> bool {
    match tx.try_send(Ok(msg)) {
        Ok(()) => true,
        Err(TrySendError::Closed(_)) => false,
        Err(TrySendError::Full(msg)) => {
            let t = Instant::now();
            let sent = tx.send(msg).await.is_ok();
            lag.client_held(t.elapsed());
            sent
        }
    }
}

async fn run_stream(
    st: Arc<AppState>,
    guard: SessionGuard,
    pending: Option<KeyPending>,
    mut inbound: Inbound,
    tx: Outbound,
) {
    let mut stop = st.drain.stop_streams();
    let idle = st.cfg.idle_timeout;
    let end = async {
        // The first message: `start`.
        let first = tokio::select! {
            m = tokio::time::timeout(idle, inbound.message()) => m,
            _ = stop.wait_for(|s| *s) => return End::Drained,
        };
        let start = match first {
            Err(_) => {
                return End::Error(ApiError::new(
                    ErrorKind::DeadlineExceeded,
                    format!("no `start` message within {idle:?}"),
                ));
            }
            Ok(Err(e)) => return inbound_error(&e, "start", st.cfg.max_message_bytes),
            Ok(Ok(None)) => return End::ClientDone,
            Ok(Ok(Some(proto::RetargetRequest {
                message: Some(proto::retarget_request::Message::Start(s)),
            }))) => s,
            Ok(Ok(Some(_))) => {
                if pending.is_some() {
                    // Not authenticated yet: say no more than that.
                    return End::Error(KeyPending::refusal("start.api_key"));
                }
                return End::Error(ApiError::invalid(
                    "start",
                    "the first message of a stream must be `start`",
                ));
            }
        };
        // Metadata carried no key (the layer let the call on): the start message must.
        if let Some(p) = &pending
            && let Err(e) = p.check(&start.api_key, "start.api_key")
        {
            return End::Error(e);
        }
        let opened = match open(&st, &start, "start", Frames::Stream, &guard.id).await {
            Ok(o) => o,
            Err(e) => return End::Error(e),
        };
        let Opened {
            cfg,
            mut decoder,
            mut started,
            to_client,
        } = opened;
        let setup = super::resume::fingerprint(&cfg, &decoder);
        let mut lag = lag::Lag::new(cfg.fps);
        let max_lag = st.cfg.max_frame_lag;
        let mut session = match Session::new(cfg, st.engine.info()) {
            Ok(s) => s,
            Err(e) => return End::Error(errors::retarget(&e, Frames::Stream)),
        };
        if !start.resume_token.is_empty() {
            match st
                .tokens
                .redeem(&start.resume_token, &setup, "start.resume_token")
            {
                Ok(state) => session.restore(state),
                Err(e) => return End::Error(e),
            }
        }
        started.next_index = session.frames_pushed();
        let mut expected = started.next_index;
        tracing::info!(
            source = %started.source_scene_id,
            target = %started.target_scene_id,
            "session started"
        );
        let msg = proto::RetargetResponse {
            message: Some(proto::retarget_response::Message::Started(started)),
        };
        if tx.send(Ok(msg)).await.is_err() {
            return End::ClientGone;
        }
        let mut session = Some(Box::new(session));
        loop {
            if *stop.borrow() {
                return End::Drained;
            }
            let (next, waited) = match buffered(&mut inbound) {
                Some(m) => (Ok(m), false),
                None => {
                    let m = tokio::select! {
                        biased;
                        _ = stop.wait_for(|s| *s) => return End::Drained,
                        m = tokio::time::timeout(idle, inbound.message()) => m,
                    };
                    (m, true)
                }
            };
            let frame = match next {
                Err(_) => {
                    return End::Error(ApiError::new(
                        ErrorKind::DeadlineExceeded,
                        format!("no frame for {idle:?}; the session is closed"),
                    ));
                }
                Ok(Err(e)) => return inbound_error(&e, "frame", st.cfg.max_message_bytes),
                Ok(Ok(None)) => return End::ClientDone,
                Ok(Ok(Some(proto::RetargetRequest {
                    message: Some(proto::retarget_request::Message::Frame(f)),
                }))) => f,
                Ok(Ok(Some(proto::RetargetRequest {
                    message: Some(proto::retarget_request::Message::Start(_)),
                }))) => {
                    return End::Error(ApiError::invalid(
                        "start",
                        "only the first message of a stream may be `start`",
                    ));
                }
                Ok(Ok(Some(_))) => {
                    return End::Error(ApiError::invalid("frame", "empty message: set `frame`"));
                }
            };
            let received = Instant::now();
            if frame.index != expected {
                let what = if frame.index < expected {
                    "repeated or out of order"
                } else {
                    "frames were skipped"
                };
                return End::Error(ApiError::invalid(
                    "frame.index",
                    format!("expected {expected}, got {} ({what})", frame.index),
                ));
            }
            let waited_for = lag.frame(expected, received, waited);
            if waited_for > max_lag {
                let e = st.engine.lagging(waited_for, max_lag);
                return End::Error(errors::stream_frame(e, expected));
            }
            let pose = match decoder.decode(&frame.joints, "frame") {
                Ok(p) => p,
                Err(e) => return End::Error(e),
            };
            let Some(s) = session.take() else {
                return End::Error(ApiError::internal("session lost"));
            };
            let step = tokio::time::timeout(st.cfg.frame_timeout, st.engine.step(s, pose)).await;
            let (s, result) = match step {
                Ok(r) => r,
                Err(_) => {
                    return End::Error(ApiError::new(
                        ErrorKind::DeadlineExceeded,
                        format!(
                            "frame {expected} took longer than {:?}; the session is closed",
                            st.cfg.frame_timeout
                        ),
                    ));
                }
            };
            session = s;
            let (out, mut times) = match result {
                Ok(r) => r,
                Err(e) => return End::Error(errors::stream_frame(e, expected)),
            };
            times.total = received.elapsed();
            st.record_frame("grpc", &times);
            let mut encoded = wire::encode_frame(&out, &to_client, times);
            encoded.index = frame.index;
            encoded.rig = decoder.rig_pose(&out.global, &to_client);
            let every = st.cfg.resume_every;
            if let Some(s) = session
                .as_ref()
                .filter(|_| every > 0 && (expected + 1).is_multiple_of(every))
            {
                encoded.resume_token = st.tokens.issue(&setup, s.state());
            }
            let msg = proto::RetargetResponse {
                message: Some(proto::retarget_response::Message::Frame(encoded)),
            };
            if !answer(&tx, msg, &mut lag).await {
                return End::ClientGone;
            }
            expected += 1;
        }
    }
    .await;
    match end {
        End::ClientDone => tracing::info!("session ended by the client"),
        End::ClientGone => tracing::info!("client went away; session freed"),
        End::Drained => {
            tracing::info!("session ended by drain");
            let e = ApiError::new(
                ErrorKind::Unavailable,
                "server is shutting down: every frame received was answered; reconnect and continue",
            );
            st.metrics.error("grpc", e.grpc_code());
            let _ = tx.send(Err(e.to_status())).await;
        }
        End::Error(e) => {
            tracing::info!(error = %e, "session ended by an error");
            let _ = tx.send(Err(status(&st, e))).await;
        }
    }
    drop(guard);
}
