//! Request extractors for the HTTP transport whose refusals are problem+json naming the field
//! (axum's own answer text/plain): query parameters, and bodies within the size limit,
//! `Content-Encoding: gzip` decoded.

use super::AppState;
use super::error::{ApiError, ErrorKind};
use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::{header, request::Parts};
use serde::de::DeserializeOwned;
use std::io::Read;
use std::sync::Arc;

/// Query parameters; a parameter that does not parse is INVALID_ARGUMENT naming it.
pub struct Params<T>(pub T);

impl<T: DeserializeOwned> FromRequestParts<Arc<AppState>> for Params<T> {
    type Rejection = ApiError;

    async fn from_request_parts(
        parts: &mut Parts,
        st: &Arc<AppState>,
    ) -> Result<Self, Self::Rejection> {
        parse_query(parts.uri.query().unwrap_or(""))
            .map(Params)
            .map_err(|e| counted(st, e))
    }
}

/// A query string as `T`, errors naming the parameter.
pub fn parse_query<T: DeserializeOwned>(query: &str) -> Result<T, ApiError> {
    let de = serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
    serde_path_to_error::deserialize(de).map_err(|e| {
        let message = e.inner().to_string();
        let path = e.path().to_string();
        // A missing parameter has no path; serde names it in backticks.
        let field = if path.is_empty() || path == "." {
            message.split('`').nth(1).unwrap_or("query").to_string()
        } else {
            path
        };
        ApiError::invalid(field, format!("query parameter: {message}"))
    })
}

/// The request body, at most the server's message limit (413 beyond it), decoded when it
/// came gzip-compressed (415 for any other `Content-Encoding`).
pub struct Body(pub Bytes);

impl FromRequest<Arc<AppState>> for Body {
    type Rejection = ApiError;

    async fn from_request(req: Request, st: &Arc<AppState>) -> Result<Self, Self::Rejection> {
        read_body(req, st).await.map_err(|e| counted(st, e))
    }
}

/// A refusal, counted in the error metrics as the handlers' are.
fn counted(st: &AppState, e: ApiError) -> ApiError {
    st.metrics.error("http", e.grpc_code());
    e
}

async fn read_body(req: Request, st: &Arc<AppState>) -> Result<Body, ApiError> {
    let limit = st.cfg.max_message_bytes;
    let encoding = req
        .headers()
        .get(header::CONTENT_ENCODING)
        .map(|v| v.to_str().unwrap_or("?").trim().to_ascii_lowercase());
    let bytes = Bytes::from_request(req, st).await.map_err(|e| {
        if e.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
            too_large(limit)
        } else {
            ApiError::invalid("body", format!("could not read the body: {e}"))
        }
    })?;
    match encoding.as_deref() {
        None | Some("" | "identity") => Ok(Body(bytes)),
        Some("gzip" | "x-gzip") => gunzip(&bytes, limit).map(Body),
        Some(other) => Err(ApiError::new(
            ErrorKind::UnsupportedMediaType,
            format!("Content-Encoding '{other}' is not supported: send gzip or none"),
        )
        .with_field("content-encoding")),
    }
}

fn too_large(limit: usize) -> ApiError {
    ApiError::new(
        ErrorKind::ResourceExhausted,
        format!("body is over the limit of {limit} bytes (--max-message-bytes)"),
    )
    .with_field("body")
}

/// Decompress at most `limit` bytes: a small gzip may inflate without bound.
fn gunzip(bytes: &[u8], limit: usize) -> Result<Bytes, ApiError> {
    let mut out = Vec::new();
    flate2::read::MultiGzDecoder::new(bytes)
        .take(limit as u64 + 1)
        .read_to_end(&mut out)
        .map_err(|e| ApiError::invalid("body", format!("not valid gzip data: {e}")))?;
    if out.len() > limit {
        return Err(too_large(limit));
    }
    Ok(Bytes::from(out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[derive(Debug, serde::Deserialize)]
    #[allow(dead_code)]
    struct Q {
        target: String,
        seed: Option<u64>,
        foot_lock: Option<bool>,
    }

    #[test]
    fn query_errors_name_the_parameter() {
        let field = |q: &str| parse_query::<Q>(q).err().unwrap().field.unwrap();
        assert_eq!(field("target=a&seed=-1"), "seed");
        assert_eq!(field("target=a&foot_lock=maybe"), "foot_lock");
        assert_eq!(field("seed=1"), "target");
        let q: Q = parse_query("target=a%20b&seed=3").unwrap();
        assert_eq!((q.target.as_str(), q.seed), ("a b", Some(3)));
    }

    #[test]
    fn gzip_is_bounded() {
        let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
        z.write_all(&[7u8; 10_000]).unwrap();
        let z = z.finish().unwrap();
        assert_eq!(gunzip(&z, 10_000).unwrap().len(), 10_000);
        assert_eq!(
            gunzip(&z, 9_999).err().unwrap().kind,
            ErrorKind::ResourceExhausted
        );
        assert_eq!(
            gunzip(b"glTF", 100).err().unwrap().field.as_deref(),
            Some("body")
        );
    }
}
