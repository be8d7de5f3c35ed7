//! Domain errors as this transport's errors: the one place gRPC decides the code of a core
//! failure (scene cache, engine, session) and the request field it names
//! (docs/ARCHITECTURE.md "Errors"). Options and scenes sit under `start` in both calls that
//! open a session; a stream's frame is `frame`, a clip's frames are `frames[i]`.

use crate::retarget::RetargetError;
use crate::server::cache::CacheError;
use crate::server::engine::EngineError;
use crate::server::error::{ApiError, ErrorKind};

/// How the call carries its frames, for the field a frame error names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frames {
    /// `Retarget`: one `frame` per message.
    Stream,
    /// `RetargetClip`: every frame in `frames`.
    Clip,
}

/// A session's refusal. Its field, relative to the options (`height`, `weights.hands`), is
/// placed in `RetargetStart`: `fps` is `start.fps`, the others are in `start.options`.
pub fn retarget(e: &RetargetError, frames: Frames) -> ApiError {
    let field = match e {
        RetargetError::Config { field: "fps", .. } => Some("start.fps".to_string()),
        RetargetError::Config { field, .. } => Some(format!("start.options.{field}")),
        RetargetError::Rule { .. } => Some("start.options.label_rules".into()),
        RetargetError::NoSurface { .. } => Some("start.target".into()),
        RetargetError::Frame { index, .. } => Some(match frames {
            Frames::Stream => "frame".to_string(),
            Frames::Clip => format!("frames[{index}]"),
        }),
        RetargetError::Clip(_) => Some("frames".into()),
        RetargetError::Order | RetargetError::Model(_) | RetargetError::Infer(_) => None,
    };
    ApiError::domain(ErrorKind::of_retarget(e), field, e)
}

/// A failure of the shared compute side (overload, shutdown, the session's own refusal).
pub fn engine(e: EngineError, frames: Frames) -> ApiError {
    match e {
        EngineError::Retarget(e) => retarget(&e, frames),
        e => ApiError {
            retry_after: e.retry_after(),
            ..ApiError::domain(ErrorKind::of_engine(&e), None, &e)
        },
    }
}

/// A streamed frame the engine could not answer: as [`engine`], and a failure naming no field
/// says which frame it ended the stream on (a frame's own error already does, naming `frame`).
pub fn stream_frame(e: EngineError, index: u64) -> ApiError {
    let mut e = engine(e, Frames::Stream);
    if e.field.is_none() {
        e.message = format!("frame {index}: {}", e.message);
    }
    e
}

/// A scene the cache could not give, at the field the call named.
pub fn cache(e: CacheError) -> ApiError {
    ApiError::domain(ErrorKind::of_cache(&e), e.field().map(str::to_string), &e)
}

/// As [`cache`], for the scene a `SceneRef` at `scene_ref` names by id: an unknown id also
/// says that the ref's `upload` may carry the scene inline instead, which works on any replica
/// behind a balancer (docs/KUBERNETES.md "The scene cache behind a balancer"), where an upload
/// and a retry by id may reach two.
pub fn scene_ref(e: CacheError, scene_ref: &str) -> ApiError {
    let unknown = matches!(e, CacheError::UnknownScene { .. });
    let mut e = cache(e);
    if unknown {
        e.message.push_str(&format!(
            ", or send it inline in `start` instead of the id (SceneRef.upload: \
             `{scene_ref}.upload`)"
        ));
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::server::error_cases::{self as cases, RETRY, expected};
    use tonic::Code;
    use tonic_types::StatusExt;

    /// Every session error: its code and the field of `RetargetStart` or the frames it names.
    #[test]
    fn every_retarget_error_has_its_code_and_field() {
        use Code::*;
        let table = [
            ("fps", (InvalidArgument, Some("start.fps"))),
            ("height", (InvalidArgument, Some("start.options.height"))),
            (
                "weights",
                (InvalidArgument, Some("start.options.weights.hands")),
            ),
            ("rule", (InvalidArgument, Some("start.options.label_rules"))),
            ("no surface", (FailedPrecondition, Some("start.target"))),
            ("frame", (InvalidArgument, Some("frames[7]"))),
            ("clip", (InvalidArgument, Some("frames"))),
            ("order", (Internal, None)),
            ("model", (Internal, None)),
            ("infer", (Internal, None)),
        ];
        for (name, e) in cases::retarget() {
            let (code, field) = expected(&table, name);
            let a = retarget(&e, Frames::Clip);
            assert_eq!((a.grpc_code(), a.field.as_deref()), (code, field), "{name}");
            if let Some(f) = field {
                let status = a.to_status();
                let v = status
                    .get_details_bad_request()
                    .expect("a BadRequest detail");
                assert_eq!(v.field_violations[0].field, f, "{name}");
            }
        }
        // A stream's frame is its one `frame`.
        let a = retarget(&cases::frame(), Frames::Stream);
        assert_eq!(a.field.as_deref(), Some("frame"));
    }

    #[test]
    fn every_engine_error_has_its_code() {
        use Code::*;
        let table = [
            ("compute", (ResourceExhausted, "overloaded")),
            ("queue", (ResourceExhausted, "inference queue limit")),
            ("sessions", (ResourceExhausted, "session limit")),
            ("unavailable", (Unavailable, "compute pool closed")),
            ("internal", (Internal, "session lost")),
            ("retarget", (Internal, "prepared frame")),
        ];
        for (name, e) in cases::engine() {
            let (code, text) = expected(&table, name);
            let overloaded = code == ResourceExhausted;
            let a = engine(e, Frames::Clip);
            assert_eq!(a.grpc_code(), code, "{name}");
            assert!(a.message.contains(text), "{name}: {a}");
            assert_eq!(a.field, None, "{name}");
            assert_eq!(a.retry_after, overloaded.then_some(RETRY), "{name}");
        }
    }

    /// A stream behind real time: overloaded, with Retry-After, naming the frame and the flag.
    #[test]
    fn a_lagging_stream_is_resource_exhausted_with_retry_after() {
        use crate::server::engine::Overload;
        use std::time::Duration;
        let what = Overload::FrameLag {
            waited: Duration::from_millis(1204),
            max_frame_lag: Duration::from_secs(1),
        };
        let e = EngineError::Overloaded {
            what,
            retry_after: RETRY,
        };
        let a = stream_frame(e, 41);
        assert_eq!(a.grpc_code(), Code::ResourceExhausted);
        assert!(
            a.message.starts_with("frame 41: server is overloaded"),
            "{a}"
        );
        assert!(
            a.message.contains("waited 1204 ms") && a.message.contains("--max-frame-lag"),
            "{a}"
        );
        assert_eq!((a.field, a.retry_after), (None, Some(RETRY)));
    }

    /// A failure naming no field says which streamed frame it ended on; a frame's own error
    /// already does, and names `frame`.
    #[test]
    fn stream_failures_name_the_frame() {
        let a = stream_frame(EngineError::Internal("session lost".into()), 12);
        assert_eq!(a.message, "frame 12: session lost");
        let a = stream_frame(EngineError::Retarget(RetargetError::Order), 12);
        assert!(a.message.starts_with("frame 12: finish()"), "{}", a.message);
        let a = stream_frame(EngineError::Retarget(cases::frame()), 7);
        assert_eq!(a.message, cases::frame().to_string());
        assert_eq!(a.field.as_deref(), Some("frame"));
        let a = engine(EngineError::Internal("session lost".into()), Frames::Clip);
        assert_eq!(a.message, "session lost");
    }

    #[test]
    fn every_cache_error_has_its_code_and_field() {
        use Code::*;
        let at = Some("start.source.id");
        let table = [
            ("bad id", (InvalidArgument, at)),
            ("unknown", (NotFound, at)),
            ("malformed", (InvalidArgument, at)),
            ("too large", (ResourceExhausted, at)),
            ("outside", (InvalidArgument, at)),
            ("larger than cache", (ResourceExhausted, at)),
            ("internal", (Internal, None)),
        ];
        for (name, e) in cases::cache("start.source.id") {
            let a = cache(e);
            let got = (a.grpc_code(), a.field.as_deref());
            assert_eq!(got, expected(&table, name), "{name}");
        }
    }

    /// An unknown id says to upload again, or to send the scene inline in its `SceneRef`.
    #[test]
    fn unknown_scene_ids_point_at_the_inline_upload() {
        for (name, e) in cases::cache("start.source.id") {
            let plain = cache(e.clone());
            let a = scene_ref(e, "start.source");
            if name != "unknown" {
                assert_eq!(a, plain, "{name}: as `cache` maps it");
                continue;
            }
            assert_eq!(a.kind, ErrorKind::NotFound);
            assert!(!plain.message.contains("inline"), "{}", plain.message);
            assert!(a.message.contains("upload it again"), "{}", a.message);
            assert!(a.message.contains("`start.source.upload`"), "{}", a.message);
            assert_eq!(a.field.as_deref(), Some("start.source.id"));
        }
    }
}
