//! The one error type of the transports: what went wrong, which field, rendered once at the
//! edge as a gRPC status (with a `google.rpc.BadRequest` naming the field) or as an
//! `application/problem+json` body (RFC 9457) with the same field. Transport-side checks
//! (wire decoding, auth, limits) build it directly; the core's domain errors reach it only
//! through each transport's one mapping (`grpc::errors`, `http::errors`).

use super::cache::CacheError;
use super::engine::EngineError;
use crate::retarget::RetargetError;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use std::time::Duration;
use tonic_types::{ErrorDetails, StatusExt};

/// What kind of failure, independent of the transport.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The request is malformed; `field` says where.
    InvalidArgument,
    /// The request is well formed but cannot be served as asked (e.g. the target scene lacks
    /// what the source touches).
    FailedPrecondition,
    /// An unknown scene id (evicted or uploaded elsewhere).
    NotFound,
    /// Over a size or rate limit; `retry_after` when waiting helps.
    ResourceExhausted,
    /// Missing or wrong API key.
    Unauthenticated,
    /// Shutting down or not ready.
    Unavailable,
    /// A frame or request ran past its deadline.
    DeadlineExceeded,
    /// An HTTP method a route does not serve (405; UNIMPLEMENTED on gRPC).
    MethodNotAllowed,
    /// An HTTP body in an encoding the server cannot read (415; INVALID_ARGUMENT on gRPC).
    UnsupportedMediaType,
    /// A bug or an inference backend failure.
    Internal,
}

/// The kind of each domain failure, the same on every transport; a transport's one mapping
/// (`grpc::errors`, `http::errors`) adds the request field.
impl ErrorKind {
    /// A target that cannot host the source's contacts is a precondition; other refusals of
    /// the caller's input are invalid; the rest (a bug, the model) is the server's.
    pub fn of_retarget(e: &RetargetError) -> ErrorKind {
        match e {
            RetargetError::NoSurface { .. } => ErrorKind::FailedPrecondition,
            e if e.is_input_error() => ErrorKind::InvalidArgument,
            _ => ErrorKind::Internal,
        }
    }

    pub fn of_engine(e: &EngineError) -> ErrorKind {
        match e {
            EngineError::Overloaded { .. } => ErrorKind::ResourceExhausted,
            EngineError::Unavailable(_) => ErrorKind::Unavailable,
            EngineError::Internal(_) => ErrorKind::Internal,
            EngineError::Retarget(e) => ErrorKind::of_retarget(e),
        }
    }

    /// An unknown id is not found; a scene over a size limit exhausts a resource.
    pub fn of_cache(e: &CacheError) -> ErrorKind {
        match e {
            CacheError::UnknownScene { .. } => ErrorKind::NotFound,
            CacheError::Internal(_) => ErrorKind::Internal,
            e if e.is_limit() => ErrorKind::ResourceExhausted,
            CacheError::BadId { .. }
            | CacheError::Scene { .. }
            | CacheError::OutsideWorld { .. }
            | CacheError::LargerThanCache { .. } => ErrorKind::InvalidArgument,
        }
    }
}

/// A failure to report to a client.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    pub kind: ErrorKind,
    /// The field at fault as a path (`start.fps`, `frame.joints[3].rotation`), if any.
    pub field: Option<String>,
    pub message: String,
    pub retry_after: Option<Duration>,
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.field {
            Some(field) if !self.message.contains(field.as_str()) => {
                write!(f, "{field}: {}", self.message)
            }
            _ => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ApiError {}

impl ApiError {
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> ApiError {
        ApiError {
            kind,
            field: None,
            message: message.into(),
            retry_after: None,
        }
    }

    /// An invalid field.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> ApiError {
        ApiError::new(ErrorKind::InvalidArgument, message).with_field(field)
    }

    /// A domain failure: its kind, the request field a transport placed it at, its own words.
    pub fn domain(kind: ErrorKind, field: Option<String>, e: &dyn std::fmt::Display) -> ApiError {
        ApiError {
            kind,
            field,
            message: e.to_string(),
            retry_after: None,
        }
    }

    pub fn with_field(mut self, field: impl Into<String>) -> ApiError {
        self.field = Some(field.into());
        self
    }

    pub fn with_retry_after(mut self, d: Duration) -> ApiError {
        self.retry_after = Some(d);
        self
    }

    pub fn internal(message: impl Into<String>) -> ApiError {
        ApiError::new(ErrorKind::Internal, message)
    }

    pub fn overloaded(what: &str, retry_after: Duration) -> ApiError {
        ApiError::new(
            ErrorKind::ResourceExhausted,
            format!("server is at its {what} limit; retry later"),
        )
        .with_retry_after(retry_after)
    }

    /// A message over the size limit, from the decoder's own message (which gives the size).
    pub fn message_too_large(decoder_message: &str, limit: usize) -> ApiError {
        ApiError::new(
            ErrorKind::ResourceExhausted,
            format!(
                "message too large for this server (limit {limit} bytes, --max-message-bytes): \
                 {decoder_message}"
            ),
        )
    }

    pub fn grpc_code(&self) -> tonic::Code {
        match self.kind {
            ErrorKind::InvalidArgument | ErrorKind::UnsupportedMediaType => {
                tonic::Code::InvalidArgument
            }
            ErrorKind::FailedPrecondition => tonic::Code::FailedPrecondition,
            ErrorKind::NotFound => tonic::Code::NotFound,
            ErrorKind::ResourceExhausted => tonic::Code::ResourceExhausted,
            ErrorKind::Unauthenticated => tonic::Code::Unauthenticated,
            ErrorKind::Unavailable => tonic::Code::Unavailable,
            ErrorKind::DeadlineExceeded => tonic::Code::DeadlineExceeded,
            ErrorKind::MethodNotAllowed => tonic::Code::Unimplemented,
            ErrorKind::Internal => tonic::Code::Internal,
        }
    }

    pub fn http_status(&self) -> StatusCode {
        match self.kind {
            ErrorKind::InvalidArgument => StatusCode::BAD_REQUEST,
            ErrorKind::UnsupportedMediaType => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ErrorKind::FailedPrecondition => StatusCode::UNPROCESSABLE_ENTITY,
            ErrorKind::NotFound => StatusCode::NOT_FOUND,
            ErrorKind::ResourceExhausted if self.retry_after.is_some() => {
                StatusCode::SERVICE_UNAVAILABLE
            }
            ErrorKind::ResourceExhausted => StatusCode::PAYLOAD_TOO_LARGE,
            ErrorKind::Unauthenticated => StatusCode::UNAUTHORIZED,
            ErrorKind::Unavailable => StatusCode::SERVICE_UNAVAILABLE,
            ErrorKind::DeadlineExceeded => StatusCode::GATEWAY_TIMEOUT,
            ErrorKind::MethodNotAllowed => StatusCode::METHOD_NOT_ALLOWED,
            ErrorKind::Internal => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    /// The gRPC status: code, message, and a BadRequest (field violations) or RetryInfo
    /// detail.
    pub fn to_status(&self) -> tonic::Status {
        let mut details = ErrorDetails::new();
        if let Some(field) = &self.field {
            details.add_bad_request_violation(field.clone(), self.message.clone());
        }
        if let Some(d) = self.retry_after {
            details.set_retry_info(Some(d));
        }
        let mut status =
            tonic::Status::with_error_details(self.grpc_code(), self.to_string(), details);
        if let Some(d) = self.retry_after
            && let Ok(v) = d.as_secs().max(1).to_string().parse()
        {
            status.metadata_mut().insert("retry-after", v);
        }
        status
    }
}

impl From<ApiError> for tonic::Status {
    fn from(e: ApiError) -> tonic::Status {
        e.to_status()
    }
}

/// RFC 9457 problem details, with the extension member `field`.
#[derive(Debug, Serialize, utoipa::ToSchema)]
pub struct Problem {
    /// A URI naming the problem type.
    #[serde(rename = "type")]
    pub kind: String,
    /// Short summary of the problem type.
    pub title: String,
    /// The HTTP status code.
    pub status: u16,
    /// What went wrong, naming the field.
    pub detail: String,
    /// The request field at fault (JSON pointer-like path), when one is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// The matching gRPC status code name (`INVALID_ARGUMENT`, ...).
    pub code: String,
}

fn code_name(code: tonic::Code) -> &'static str {
    match code {
        tonic::Code::InvalidArgument => "INVALID_ARGUMENT",
        tonic::Code::FailedPrecondition => "FAILED_PRECONDITION",
        tonic::Code::NotFound => "NOT_FOUND",
        tonic::Code::ResourceExhausted => "RESOURCE_EXHAUSTED",
        tonic::Code::Unauthenticated => "UNAUTHENTICATED",
        tonic::Code::Unavailable => "UNAVAILABLE",
        tonic::Code::DeadlineExceeded => "DEADLINE_EXCEEDED",
        tonic::Code::Unimplemented => "UNIMPLEMENTED",
        _ => "INTERNAL",
    }
}

impl ApiError {
    pub fn problem(&self) -> Problem {
        let status = self.http_status();
        let code = code_name(self.grpc_code());
        Problem {
            kind: format!(
                "https://interfacerays.dev/problems/{}",
                code.to_ascii_lowercase().replace('_', "-")
            ),
            title: status.canonical_reason().unwrap_or("Error").to_string(),
            status: status.as_u16(),
            detail: self.to_string(),
            field: self.field.clone(),
            code: code.to_string(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let problem = self.problem();
        let body = serde_json::to_vec(&problem).unwrap_or_default();
        let mut res = (self.http_status(), body).into_response();
        res.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let Some(d) = self.retry_after
            && let Ok(v) = HeaderValue::from_str(&d.as_secs().max(1).to_string())
        {
            res.headers_mut().insert(header::RETRY_AFTER, v);
        }
        res
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_names_the_field() {
        let e = ApiError::invalid("frame.index", "expected 4, got 6 (a skipped frame)");
        let s = e.to_status();
        assert_eq!(s.code(), tonic::Code::InvalidArgument);
        assert!(s.message().starts_with("frame.index: "), "{}", s.message());
        let v = s.get_details_bad_request().expect("bad request detail");
        assert_eq!(v.field_violations[0].field, "frame.index");
    }

    #[test]
    fn no_server_error_is_out_of_range() {
        // tonic's decoder is then the only OUT_OF_RANGE, as `layers::TooLarge` reads it.
        use ErrorKind::*;
        for kind in [
            InvalidArgument,
            FailedPrecondition,
            NotFound,
            ResourceExhausted,
            Unauthenticated,
            Unavailable,
            DeadlineExceeded,
            MethodNotAllowed,
            UnsupportedMediaType,
            Internal,
        ] {
            let code = ApiError::new(kind, "x").grpc_code();
            assert_ne!(code, tonic::Code::OutOfRange, "{kind:?}");
        }
    }

    #[test]
    fn problem_json() {
        let e = ApiError::overloaded("session", Duration::from_secs(2));
        let r = e.clone().into_response();
        assert_eq!(r.status(), StatusCode::SERVICE_UNAVAILABLE);
        assert_eq!(r.headers()[header::RETRY_AFTER], "2");
        assert_eq!(
            r.headers()[header::CONTENT_TYPE],
            "application/problem+json"
        );
        assert_eq!(e.problem().code, "RESOURCE_EXHAUSTED");
    }
}
