//! Tower layers shared by both transports: API-key auth and concurrency limiting with load
//! shedding. Each is one small layer; a refusal is rendered by the transport's `Reject`
//! function (a gRPC trailers-only status, or problem+json), so the layers know nothing of the
//! wire format.

use super::error::{ApiError, ErrorKind};
use super::metrics::{Metrics, TransportLabel};
use futures_util::future::BoxFuture;
use http::{Request, Response};
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;
use tokio::sync::Semaphore;
use tower::{Layer, Service};

/// Renders a refusal in the transport's format.
pub type Reject<RB> = fn(&ApiError) -> Response<RB>;

/// Paths that bypass auth and shedding (probes, metrics scrapes, the API description).
pub type Exempt = fn(&str) -> bool;

/// Requires `authorization: Bearer <key>` or `x-api-key: <key>` on every non-exempt request.
/// On `deferred` paths a request without a key goes on carrying [`KeyPending`]: its handler
/// takes the key from the first message instead (clients such as TurboLink start a stream
/// before they can set metadata); a wrong key in the metadata is refused here as anywhere.
pub struct AuthLayer<RB> {
    key: Option<Arc<str>>,
    exempt: Exempt,
    deferred: Exempt,
    reject: Reject<RB>,
}

/// Set on a request whose key is still to come in its first message: [`KeyPending::check`] it.
#[derive(Clone, Debug)]
pub struct KeyPending {
    key: Arc<str>,
}

impl KeyPending {
    /// The key a message carries (`field` names where): UNAUTHENTICATED unless it is the key.
    pub fn check(&self, presented: &str, field: &str) -> Result<(), ApiError> {
        if same(presented.as_bytes(), self.key.as_bytes()) {
            Ok(())
        } else {
            Err(unauthenticated().with_field(field))
        }
    }

    /// The refusal [`KeyPending::check`] gives, for a call that never presented a key.
    pub fn refusal(field: &str) -> ApiError {
        unauthenticated().with_field(field)
    }
}

/// The one refusal for a missing or wrong key.
fn unauthenticated() -> ApiError {
    ApiError::new(
        ErrorKind::Unauthenticated,
        "missing or wrong API key: send `authorization: Bearer <key>` or `x-api-key: <key>` \
         (or, on Retarget / RetargetClip, RetargetStart.api_key)",
    )
}

// Manual impls: a derive would require `RB: Clone`, and response bodies are not.
impl<RB> Clone for AuthLayer<RB> {
    fn clone(&self) -> Self {
        AuthLayer {
            key: self.key.clone(),
            exempt: self.exempt,
            deferred: self.deferred,
            reject: self.reject,
        }
    }
}

impl<RB> AuthLayer<RB> {
    /// `key` `None` lets everything through.
    pub fn new(key: Option<String>, exempt: Exempt, deferred: Exempt, reject: Reject<RB>) -> Self {
        AuthLayer {
            key: key.map(Arc::from),
            exempt,
            deferred,
            reject,
        }
    }
}

impl<S, RB> Layer<S> for AuthLayer<RB> {
    type Service = Auth<S, RB>;
    fn layer(&self, inner: S) -> Self::Service {
        Auth {
            inner,
            key: self.key.clone(),
            exempt: self.exempt,
            deferred: self.deferred,
            reject: self.reject,
        }
    }
}

pub struct Auth<S, RB> {
    inner: S,
    key: Option<Arc<str>>,
    exempt: Exempt,
    deferred: Exempt,
    reject: Reject<RB>,
}

impl<S: Clone, RB> Clone for Auth<S, RB> {
    fn clone(&self) -> Self {
        Auth {
            inner: self.inner.clone(),
            key: self.key.clone(),
            exempt: self.exempt,
            deferred: self.deferred,
            reject: self.reject,
        }
    }
}

/// Constant-time comparison of two byte strings (length may leak, contents do not).
fn same(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// The key a request presents, if any.
fn presented<B>(req: &Request<B>) -> Option<&[u8]> {
    let h = req.headers();
    if let Some(v) = h.get("x-api-key") {
        return Some(v.as_bytes());
    }
    let v = h.get(http::header::AUTHORIZATION)?.as_bytes();
    v.strip_prefix(b"Bearer ")
        .or_else(|| v.strip_prefix(b"bearer "))
}

impl<S, B, RB> Service<Request<B>> for Auth<S, RB>
where
    S: Service<Request<B>, Response = Response<RB>> + Clone + Send + 'static,
    S::Future: Send + 'static,
    B: Send + 'static,
    RB: Send + 'static,
{
    type Response = Response<RB>;
    type Error = S::Error;
    type Future = BoxFuture<'static, Result<Response<RB>, S::Error>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, mut req: Request<B>) -> Self::Future {
        if let Some(key) = &self.key
            && !(self.exempt)(req.uri().path())
        {
            let defer = match presented(&req) {
                Some(k) if same(k, key.as_bytes()) => false,
                None if (self.deferred)(req.uri().path()) => true,
                _ => {
                    let res = (self.reject)(&unauthenticated());
                    return Box::pin(async move { Ok(res) });
                }
            };
            if defer {
                req.extensions_mut().insert(KeyPending { key: key.clone() });
            }
        }
        let fut = self.inner.call(req);
        Box::pin(fut)
    }
}

/// At most `limit` requests in flight; the next is refused at once (RESOURCE_EXHAUSTED / 503
/// with Retry-After) instead of queueing.
pub struct ShedLayer<RB> {
    permits: Arc<Semaphore>,
    retry_after: Duration,
    exempt: Exempt,
    reject: Reject<RB>,
    metrics: Arc<Metrics>,
    transport: &'static str,
}

impl<RB> Clone for ShedLayer<RB> {
    fn clone(&self) -> Self {
        ShedLayer {
            permits: self.permits.clone(),
            retry_after: self.retry_after,
            exempt: self.exempt,
            reject: self.reject,
            metrics: self.metrics.clone(),
            transport: self.transport,
        }
    }
}

impl<RB> ShedLayer<RB> {
    pub fn new(
        limit: usize,
        retry_after: Duration,
        exempt: Exempt,
        reject: Reject<RB>,
        metrics: Arc<Metrics>,
        transport: &'static str,
    ) -> Self {
        ShedLayer {
            permits: Arc::new(Semaphore::new(limit.max(1))),
            retry_after,
            exempt,
            reject,
            metrics,
            transport,
        }
    }
}

impl<S, RB> Layer<S> for ShedLayer<RB> {
    type Service = Shed<S, RB>;
    fn layer(&self, inner: S) -> Self::Service {
        Shed {
            inner,
            layer: self.clone(),
        }
    }
}

pub struct Shed<S, RB> {
    inner: S,
    layer: ShedLayer<RB>,
}

impl<S: Clone, RB> Clone for Shed<S, RB> {
    fn clone(&self) -> Self {
        Shed {
            inner: self.inner.clone(),
            layer: self.layer.clone(),
        }
    }
}

impl<S, B, RB> Service<Request<B>> for Shed<S, RB>
where
    S: Service<Request<B>, Response = Response<RB>> + Clone + Send + 'static,
    S::Future: Send + 'static,
    B: Send + 'static,
    RB: Send + 'static,
{
    type Response = Response<RB>;
    type Error = S::Error;
    type Future = BoxFuture<'static, Result<Response<RB>, S::Error>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request<B>) -> Self::Future {
        if (self.layer.exempt)(req.uri().path()) {
            return Box::pin(self.inner.call(req));
        }
        match self.layer.permits.clone().try_acquire_owned() {
            Ok(permit) => {
                let fut = self.inner.call(req);
                Box::pin(async move {
                    let res = fut.await;
                    drop(permit);
                    res
                })
            }
            Err(_) => {
                self.layer
                    .metrics
                    .shed
                    .get_or_create(&TransportLabel {
                        transport: self.layer.transport,
                    })
                    .inc();
                let e = ApiError::overloaded("request concurrency", self.layer.retry_after);
                let res = (self.layer.reject)(&e);
                Box::pin(async move { Ok(res) })
            }
        }
    }
}

/// Rewrites the decoder's OUT_OF_RANGE for an oversized unary request into RESOURCE_EXHAUSTED
/// with a BadRequest naming the request field: tonic answers it before any handler runs, and
/// the proto promises RESOURCE_EXHAUSTED for every size limit. Streams map their own.
#[derive(Clone)]
pub struct TooLargeLayer {
    limit: usize,
    field: fn(&str) -> Option<&'static str>,
}

impl TooLargeLayer {
    /// `field` names the request field for a path (`None`: no field).
    pub fn new(limit: usize, field: fn(&str) -> Option<&'static str>) -> TooLargeLayer {
        TooLargeLayer { limit, field }
    }
}

impl<S> Layer<S> for TooLargeLayer {
    type Service = TooLarge<S>;
    fn layer(&self, inner: S) -> Self::Service {
        TooLarge {
            inner,
            layer: self.clone(),
        }
    }
}

#[derive(Clone)]
pub struct TooLarge<S> {
    inner: S,
    layer: TooLargeLayer,
}

/// The decoder's refusal of an oversized message, if `res` is one: tonic's decoder is the only
/// source of OUT_OF_RANGE, since no server error maps to it (`ApiError::grpc_code`).
fn decoder_too_large<B>(res: &Response<B>) -> Option<String> {
    let status = tonic::Status::from_header_map(res.headers())?;
    (status.code() == tonic::Code::OutOfRange).then(|| status.message().to_string())
}

impl<S, B> Service<Request<B>> for TooLarge<S>
where
    S: Service<Request<B>, Response = Response<tonic::body::Body>> + Clone + Send + 'static,
    S::Future: Send + 'static,
    B: Send + 'static,
{
    type Response = Response<tonic::body::Body>;
    type Error = S::Error;
    type Future = BoxFuture<'static, Result<Self::Response, S::Error>>;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        self.inner.poll_ready(cx)
    }

    fn call(&mut self, req: Request<B>) -> Self::Future {
        let field = (self.layer.field)(req.uri().path());
        let limit = self.layer.limit;
        let fut = self.inner.call(req);
        Box::pin(async move {
            let res = fut.await?;
            Ok(match decoder_too_large(&res) {
                Some(message) => {
                    let mut e = ApiError::message_too_large(&message, limit);
                    e.field = field.map(String::from);
                    reject_grpc(&e)
                }
                None => res,
            })
        })
    }
}

/// gRPC refusal: a trailers-only response carrying the status.
pub fn reject_grpc(e: &ApiError) -> Response<tonic::body::Body> {
    e.to_status().into_http()
}

/// HTTP refusal: problem+json.
pub fn reject_http(e: &ApiError) -> Response<axum::body::Body> {
    axum::response::IntoResponse::into_response(e.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;
    use tower::ServiceExt;

    fn ok_service() -> impl Service<
        Request<()>,
        Response = Response<axum::body::Body>,
        Error = Infallible,
        Future = impl Send,
    > + Clone
    + Send {
        tower::service_fn(|_req: Request<()>| async {
            tokio::time::sleep(Duration::from_millis(50)).await;
            Ok::<_, Infallible>(Response::new(axum::body::Body::empty()))
        })
    }

    fn req(path: &str, key: Option<&str>) -> Request<()> {
        let mut b = Request::builder().uri(path);
        if let Some(k) = key {
            b = b.header("authorization", format!("Bearer {k}"));
        }
        b.body(()).unwrap()
    }

    #[tokio::test]
    async fn auth_checks_the_key_except_on_exempt_paths() {
        let layer = AuthLayer::new(
            Some("s3cret".into()),
            |p| p == "/healthz",
            |_| false,
            reject_http,
        );
        let svc = layer.layer(ok_service());
        let r = svc.clone().oneshot(req("/v1/info", None)).await.unwrap();
        assert_eq!(r.status(), 401);
        let r = svc
            .clone()
            .oneshot(req("/v1/info", Some("wrong")))
            .await
            .unwrap();
        assert_eq!(r.status(), 401);
        let r = svc
            .clone()
            .oneshot(req("/v1/info", Some("s3cret")))
            .await
            .unwrap();
        assert_eq!(r.status(), 200);
        let r = svc.oneshot(req("/healthz", None)).await.unwrap();
        assert_eq!(r.status(), 200);
    }

    #[tokio::test]
    async fn deferred_paths_pass_without_a_key_but_carry_the_check() {
        let layer = AuthLayer::new(
            Some("s3cret".into()),
            |_| false,
            |p| p == "/stream",
            reject_http,
        );
        let svc = layer.layer(tower::service_fn(|req: Request<()>| async move {
            let pending = req.extensions().get::<KeyPending>().cloned();
            let status = match pending {
                None => 200,
                Some(p) => match p.check("s3cret", "start.api_key") {
                    Ok(()) => 201,
                    Err(e) => {
                        assert_eq!(e.field.as_deref(), Some("start.api_key"));
                        202
                    }
                },
            };
            Ok::<_, Infallible>(
                Response::builder()
                    .status(status)
                    .body(axum::body::Body::empty())
                    .unwrap(),
            )
        }));
        // No key: on to the handler, which checks the message's key.
        let r = svc.clone().oneshot(req("/stream", None)).await.unwrap();
        assert_eq!(r.status(), 201);
        // The right key in the metadata: nothing left to check.
        let r = svc
            .clone()
            .oneshot(req("/stream", Some("s3cret")))
            .await
            .unwrap();
        assert_eq!(r.status(), 200);
        // A wrong one: refused here.
        let r = svc
            .clone()
            .oneshot(req("/stream", Some("wrong")))
            .await
            .unwrap();
        assert_eq!(r.status(), 401);
        // Other paths still need the metadata.
        let r = svc.oneshot(req("/other", None)).await.unwrap();
        assert_eq!(r.status(), 401);
        let p = KeyPending {
            key: Arc::from("s3cret"),
        };
        assert!(p.check("s3cre", "start.api_key").is_err());
    }

    #[tokio::test]
    async fn shed_refuses_over_the_limit_with_retry_after() {
        let m = Arc::new(Metrics::new());
        let layer = ShedLayer::new(
            1,
            Duration::from_secs(1),
            |_| false,
            reject_http,
            m.clone(),
            "http",
        );
        let svc = layer.layer(ok_service());
        let (a, b) = tokio::join!(
            svc.clone().oneshot(req("/x", None)),
            svc.clone().oneshot(req("/x", None))
        );
        let mut codes = [a.unwrap().status().as_u16(), b.unwrap().status().as_u16()];
        codes.sort();
        assert_eq!(codes, [200, 503]);
        let r = svc.oneshot(req("/x", None)).await.unwrap();
        assert_eq!(r.status(), 200);
        assert!(
            m.render()
                .contains("interfacerays_shed_total{transport=\"http\"} 1")
        );
    }

    #[test]
    fn grpc_rejection_is_trailers_only() {
        let r = reject_grpc(&ApiError::overloaded("session", Duration::from_secs(3)));
        assert_eq!(r.status(), 200);
        assert_eq!(r.headers()["grpc-status"], "8");
    }
}
