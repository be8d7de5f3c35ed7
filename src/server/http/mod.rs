//! The HTTP transport (axum): scene upload and lookup, whole-clip retargeting with JSON or BVH
//! in and out, model info, probes, Prometheus metrics, the OpenAPI description and the viewer's
//! static files (`viewer`). Errors are `application/problem+json` naming the field. The OpenAPI
//! document is generated from these handlers (utoipa); `openapi.yaml` at the repository root is
//! checked against it by a test.
//!
//! [`request`] holds the API's own request types, [`errors`] the one mapping of domain errors
//! to HTTP errors, [`serve`] the listener. Nothing here reads or builds a gRPC wire type.

pub mod errors;
pub mod rays;
pub mod request;
pub mod serve;

use super::AppState;
use super::cache::{SceneSummary, Upload};
use super::coords::{CoordinateSystem, meshes_to_server};
use super::error::{ApiError, ErrorKind, Problem};
use super::extract::{Body, Params};
use super::input::{MAX_JOINTS, bvh_height, plausible_height};
use super::layers;
use crate::motion::bvh::{self, BvhImport};
use crate::motion::clip::MotionClip;
use crate::motion::gltf_out::GltfWriteError;
use crate::motion::rig::SourceRig;
use crate::scene::import::Format;
use crate::scene::{Label, Mesh};
use crate::skeleton::{DEFAULT_HEIGHT, Pose, Skeleton};
use axum::Json;
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Path, Request, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use request::{MeshDocument, MeshJson, RetargetParams, SceneParams, parse_label};
use serde::Serialize;
use std::sync::Arc;
use tracing::Instrument;
use utoipa::{OpenApi, ToSchema};

type St = State<Arc<AppState>>;

/// Paths that bypass auth and shedding: probes, metrics, the API description, the viewer's
/// static files (its REST calls carry the key).
fn http_exempt(path: &str) -> bool {
    matches!(path, "/healthz" | "/readyz" | "/metrics" | "/openapi.yaml")
        || super::viewer::is_viewer_path(path)
}

/// The router with its layers (outermost first: trace, auth, shed, deadline, body limit).
pub fn router(state: Arc<AppState>) -> axum::Router {
    let cfg = &state.cfg;
    let stack = tower::ServiceBuilder::new()
        .layer(
            tower_http::trace::TraceLayer::new_for_http().make_span_with(
                |req: &axum::http::Request<axum::body::Body>| {
                    tracing::info_span!(
                        "http",
                        method = %req.method(),
                        path = %req.uri().path(),
                        session = %super::new_session_id(),
                    )
                },
            ),
        )
        .layer(layers::AuthLayer::new(
            cfg.api_key.clone(),
            http_exempt,
            |_| false,
            layers::reject_http,
        ))
        .layer(layers::ShedLayer::new(
            cfg.max_requests,
            cfg.retry_after,
            http_exempt,
            layers::reject_http,
            state.metrics.clone(),
            "http",
        ));
    axum::Router::new()
        .route("/v1/scenes", post(put_scene))
        .route("/v1/scenes/{id}", get(get_scene))
        .route("/v1/retarget", post(retarget))
        .route("/v1/info", get(info))
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
        .route("/metrics", get(metrics))
        .route("/openapi.yaml", get(openapi_yaml))
        .merge(super::viewer::routes())
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(middleware::from_fn_with_state(state.clone(), deadline))
        .layer(DefaultBodyLimit::max(cfg.max_message_bytes))
        .layer(stack)
        .with_state(state)
}

/// Whole-request deadline, as problem+json.
async fn deadline(State(st): St, req: Request, next: Next) -> Response {
    let limit = st.cfg.request_timeout;
    match tokio::time::timeout(limit, next.run(req)).await {
        Ok(r) => r,
        Err(_) => ApiError::new(
            ErrorKind::DeadlineExceeded,
            format!("request took longer than {limit:?}"),
        )
        .into_response(),
    }
}

async fn not_found() -> ApiError {
    ApiError::new(ErrorKind::NotFound, "no such route: see /openapi.yaml")
}

async fn method_not_allowed() -> ApiError {
    ApiError::new(
        ErrorKind::MethodNotAllowed,
        "method not allowed on this route: see /openapi.yaml",
    )
}

fn count(st: &AppState, e: ApiError) -> ApiError {
    st.metrics.error("http", e.grpc_code());
    e
}

fn parse_coordinate_system(s: &str, field: &str) -> Result<CoordinateSystem, ApiError> {
    [
        CoordinateSystem::Gltf,
        CoordinateSystem::Unity,
        CoordinateSystem::Unreal,
    ]
    .into_iter()
    .find(|c| c.name().eq_ignore_ascii_case(s.trim()))
    .ok_or_else(|| ApiError::invalid(field, format!("'{s}': expected gltf, unity or unreal")))
}

/// Response of `POST /v1/scenes`.
#[derive(Debug, Serialize, ToSchema)]
pub struct PutSceneResponse {
    /// Content id: use it as `source` / `target`.
    pub id: String,
    /// True when the scene was already cached.
    pub cached: bool,
    pub scene: SceneSummary,
}

fn content_type(headers: &HeaderMap) -> String {
    headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .map(|s| {
            s.split(';')
                .next()
                .unwrap_or("")
                .trim()
                .to_ascii_lowercase()
        })
        .unwrap_or_default()
}

fn scene_upload(headers: &HeaderMap, p: &SceneParams, body: Bytes) -> Result<Upload, ApiError> {
    if body.is_empty() {
        return Err(ApiError::invalid(
            "body",
            "empty: send a GLB, glTF, OBJ, FBX or mesh JSON document",
        ));
    }
    let coords = p
        .coordinate_system
        .as_deref()
        .map(|s| parse_coordinate_system(s, "coordinate_system"))
        .transpose()?
        .unwrap_or_default();
    // Every parameter is checked, also those a mesh document does not use.
    let options = p.import_options()?;
    let ct = content_type(headers);
    let format = match ct.as_str() {
        "model/gltf-binary" => Some(Format::Glb),
        "model/gltf+json" => Some(Format::Gltf),
        // ASCII FBX is text too; its `; FBX` header tells it from an OBJ.
        "text/plain" if is_fbx(&body) => Some(Format::Fbx),
        "model/obj" | "text/plain" => Some(Format::Obj),
        FBX_TYPE => Some(Format::Fbx),
        "application/json" => {
            let v: serde_json::Value = serde_json::from_slice(&body)
                .map_err(|e| ApiError::invalid("body", format!("not valid JSON: {e}")))?;
            if v.get("asset").is_some() {
                Some(Format::Gltf)
            } else {
                let doc: MeshDocument = serde_json::from_value(v)
                    .map_err(|e| ApiError::invalid("body", format!("not a mesh document: {e}")))?;
                let mut meshes = Vec::with_capacity(doc.meshes.len());
                for (i, m) in doc.meshes.into_iter().enumerate() {
                    let at = format!("meshes[{i}].label");
                    let label = Some(parse_label(&m.label, &at)?)
                        .filter(|&l| l != Label::Null)
                        .ok_or_else(|| {
                            ApiError::invalid(
                                &at,
                                "set a furniture label (chair, desk, bed, board or ground)",
                            )
                        })?;
                    let mut mesh = Mesh::new(
                        if m.name.is_empty() {
                            format!("mesh {i}")
                        } else {
                            m.name
                        },
                        label,
                    );
                    mesh.positions = m
                        .positions
                        .into_iter()
                        .map(glam::Vec3::from_array)
                        .collect();
                    mesh.triangles = m.triangles.iter().map(|t| t.map(|i| i.0)).collect();
                    meshes.push(mesh);
                }
                meshes_to_server(&mut meshes, coords);
                return Ok(Upload::Meshes(meshes));
            }
        }
        "" | "application/octet-stream" => None,
        other => {
            return Err(ApiError::invalid(
                "content-type",
                format!(
                    "'{other}' is not a scene type: use model/gltf-binary, model/gltf+json, model/obj, model/vnd.fbx or application/json"
                ),
            ));
        }
    };
    if coords != CoordinateSystem::Gltf {
        return Err(ApiError::invalid(
            "coordinate_system",
            format!(
                "{} applies to mesh JSON documents: a file is in its own convention (glTF: \
                 metres, Y up); use unit_scale and up_axis",
                coords.name()
            ),
        ));
    }
    if format.or_else(|| Format::sniff(&body)) == Some(Format::Fbx) {
        fbx_in_its_own_units(p)?;
    }
    Ok(Upload::File {
        bytes: body,
        format,
        options,
    })
}

/// An FBX file carries its units and axes (`GlobalSettings`, converted by ufbx): a
/// `unit_scale` or `up_axis` other than the defaults would be ignored, so it is refused.
fn fbx_in_its_own_units(p: &SceneParams) -> Result<(), ApiError> {
    let own = "an FBX file is read in its own units and axes (its GlobalSettings)";
    if p.unit_scale.is_some_and(|s| s != 1.0) {
        return Err(ApiError::invalid(
            "unit_scale",
            format!("{own}: leave unit_scale at 1"),
        ));
    }
    if p.up_axis
        .as_deref()
        .is_some_and(|a| !a.eq_ignore_ascii_case("y"))
    {
        return Err(ApiError::invalid(
            "up_axis",
            format!("{own}: leave up_axis at y"),
        ));
    }
    Ok(())
}

/// Upload a furniture scene (idempotent: the same furniture always gets the same id).
#[utoipa::path(
    post,
    path = "/v1/scenes",
    params(SceneParams),
    request_body(
        description = "A GLB, a glTF with embedded buffers, an OBJ, an FBX (ASCII or binary 7.x; units and axes from the file's own settings, so `unit_scale` and `up_axis` other than 1 and `y` are refused), or a mesh JSON document. `application/octet-stream` (or no type) is read as the bytes show: the GLB magic, `Kaydara FBX Binary` or an ASCII FBX's `; FBX` header, a JSON object, an OBJ statement; `text/plain` is an OBJ unless it begins with that ASCII FBX header",
        content(
            ("model/gltf-binary"),
            ("model/gltf+json"),
            ("model/obj"),
            ("model/vnd.fbx"),
            ("application/octet-stream"),
            (MeshDocument = "application/json"),
        )
    ),
    responses(
        (status = 201, description = "Built and cached", body = PutSceneResponse),
        (status = 200, description = "Already cached", body = PutSceneResponse),
        (status = 400, description = "Malformed scene, a bad query parameter or a vertex outside the world bound (the field names the part)", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Over the size limits (body, decompressed body, triangles)", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "A Content-Encoding other than gzip", body = Problem, content_type = "application/problem+json"),
        (status = 401, description = "Missing or wrong API key (when the server has one)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded or shutting down (see Retry-After)", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "Past the request deadline", body = Problem, content_type = "application/problem+json"),
    )
)]
async fn put_scene(
    State(st): St,
    Params(p): Params<SceneParams>,
    headers: HeaderMap,
    Body(body): Body,
) -> Result<Response, ApiError> {
    let result = async {
        let upload = scene_upload(&headers, &p, body)?;
        let (scene, cached) = st.cache.put(upload, "body").await.map_err(errors::cache)?;
        let status = if cached {
            StatusCode::OK
        } else {
            StatusCode::CREATED
        };
        let body = PutSceneResponse {
            id: scene.id().to_string(),
            cached,
            scene: SceneSummary::of(&scene),
        };
        Ok::<_, ApiError>((status, Json(body)).into_response())
    }
    .await;
    result.map_err(|e| count(&st, e))
}

/// A cached scene's summary.
#[utoipa::path(
    get,
    path = "/v1/scenes/{id}",
    params(("id" = String, Path, description = "Scene content id (64 hex digits)", pattern = "^[0-9a-f]{64}$")),
    responses(
        (status = 200, description = "Cached", body = SceneSummary),
        (status = 400, description = "Not a scene id (64 lower-case hex digits)", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "Not cached here: upload it again", body = Problem, content_type = "application/problem+json"),
        (status = 401, description = "Missing or wrong API key (when the server has one)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded or shutting down (see Retry-After)", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "Past the request deadline", body = Problem, content_type = "application/problem+json"),
    )
)]
async fn get_scene(State(st): St, Path(id): Path<String>) -> Result<Json<SceneSummary>, ApiError> {
    let scene = st
        .cache
        .get(&id, "id")
        .await
        .map_err(|e| count(&st, errors::cache(e)))?;
    Ok(Json(SceneSummary::of(&scene)))
}

/// The clip in a request: canonical poses, frame rate and the height it implies (the JSON
/// clip's, or measured from the BVH bind pose; `None`: the default).
struct ClipIn {
    poses: Vec<Pose>,
    fps: f32,
    height: Option<f32>,
    /// A BVH body's rig or a glTF body's character, to answer on.
    rig: Option<InputRig>,
    from: ClipFormat,
}

/// The body's own rig: what `rig=input` answers on.
enum InputRig {
    /// A BVH body's joints, offsets and channels (a BVH answer).
    Bvh(Box<SourceRig>),
    /// A skinned glTF body's nodes, meshes and skin (a GLB answer).
    Gltf(Box<crate::motion::gltf_rig::GltfRig>),
}

#[derive(Clone, Copy)]
enum ClipFormat {
    Json,
    Bvh,
    Gltf,
    Fbx,
}

/// The media type of an FBX body, clip or scene. FBX has no registered type; this one follows
/// the `model/` tree's vendor form. `application/octet-stream` or no type works too: the body's
/// own header says it is FBX.
const FBX_TYPE: &str = "model/vnd.fbx";

/// A skinned, animated glTF/GLB body (`motion::gltf_in`), mapped onto the canonical skeleton as
/// a BVH body is; the height is measured from its bind pose.
fn gltf_clip(bytes: &[u8]) -> Result<ClipIn, ApiError> {
    let invalid = |e: &dyn std::fmt::Display| ApiError::invalid("body", e.to_string());
    let (clip, nodes) = crate::motion::gltf_in::read_rig("body", bytes).map_err(|e| invalid(&e))?;
    let map = body_map(&clip)?;
    let rig = crate::motion::gltf_rig::GltfRig::new("body", bytes, &clip, nodes, &map)
        .map_err(|e| invalid(&e))?;
    let mut c = clip_in(&clip, &map, ClipFormat::Gltf);
    c.rig = Some(InputRig::Gltf(Box::new(rig)));
    Ok(c)
}

/// An animated FBX skeleton, ASCII or binary (`motion::fbx_in`: units and axes from the file's
/// own settings), mapped and measured as a glTF body.
fn fbx_clip(bytes: &[u8]) -> Result<ClipIn, ApiError> {
    anim_clip(crate::motion::fbx_in::read("body", bytes), ClipFormat::Fbx)
}

/// Whether the body begins as an FBX file does (`Kaydara FBX Binary`, or an ASCII file's
/// `; FBX` header comment), as the scene importer sniffs it.
fn is_fbx(bytes: &[u8]) -> bool {
    Format::sniff(bytes) == Some(Format::Fbx)
}

/// An animation file's clip (errors already name `body`) on the canonical skeleton.
fn anim_clip(
    clip: Result<MotionClip, crate::motion::anim_file::AnimFileError>,
    from: ClipFormat,
) -> Result<ClipIn, ApiError> {
    let clip = clip.map_err(|e| ApiError::invalid("body", e.to_string()))?;
    let map = body_map(&clip)?;
    Ok(clip_in(&clip, &map, from))
}

/// An animation file's joint map, found from its names and hierarchy.
fn body_map(clip: &MotionClip) -> Result<crate::skeleton::JointMap, ApiError> {
    clip.joint_map(&Default::default())
        .map_err(|e| ApiError::invalid("body", format!("body: {e}")))
}

/// An animation file's clip on the canonical skeleton, its height measured from its bind pose.
fn clip_in(clip: &MotionClip, map: &crate::skeleton::JointMap, from: ClipFormat) -> ClipIn {
    ClipIn {
        poses: clip.to_canonical_poses(map),
        fps: clip.fps,
        height: plausible_height(clip.bind_height()),
        rig: None,
        from,
    }
}

fn bvh_clip(text: &str, p: &RetargetParams) -> Result<ClipIn, ApiError> {
    let file = bvh::parse("body", text).map_err(|e| ApiError::invalid("body", e.to_string()))?;
    let z_up = match p.bvh_up.as_deref() {
        None | Some("y" | "Y") => false,
        Some("z" | "Z") => true,
        Some(o) => {
            return Err(ApiError::invalid(
                "bvh_up",
                format!("'{o}': expected y or z"),
            ));
        }
    };
    let fit_height = p.height.unwrap_or(DEFAULT_HEIGHT);
    let unit = |mut import: BvhImport| {
        import.z_up = z_up;
        import
    };
    let import = match p.bvh_unit.as_deref() {
        None | Some("cm") => unit(BvhImport::CENTIMETRES),
        Some("m") => unit(BvhImport::METRES),
        Some("fit") => BvhImport::fit_height(&file, fit_height, z_up),
        Some(o) => {
            return Err(ApiError::invalid(
                "bvh_unit",
                format!("'{o}': expected cm, m or fit"),
            ));
        }
    };
    let clip = MotionClip::from_bvh(&file, &import);
    let map = clip
        .joint_map(&Default::default())
        .map_err(|e| ApiError::invalid("body", e.to_string()))?;
    // As the `retarget` CLI and a gRPC skeleton: measured from the bind pose unless given.
    let poses = clip.to_canonical_poses(&map);
    let (fps, height) = (file.fps(), bvh_height(&file, &import));
    Ok(ClipIn {
        poses,
        fps,
        height,
        rig: Some(InputRig::Bvh(Box::new(SourceRig::new(
            file, import, &clip, map,
        )))),
        from: ClipFormat::Bvh,
    })
}

fn json_clip(text: &str) -> Result<ClipIn, ApiError> {
    let c = crate::motion::json::read(text).map_err(|e| {
        let field = match &e {
            crate::motion::json::JsonClipError::Field { field, .. } => field.clone(),
            crate::motion::json::JsonClipError::Frame { frame, field, .. } => {
                format!("frames[{frame}].{field}")
            }
            crate::motion::json::JsonClipError::Rotation { frame, .. } => {
                format!("frames[{frame}].rotations")
            }
            crate::motion::json::JsonClipError::Syntax(_) => "body".to_string(),
        };
        ApiError::invalid(field, e.to_string())
    })?;
    Ok(ClipIn {
        poses: c.poses,
        fps: c.fps,
        height: Some(c.skeleton.height),
        rig: None,
        from: ClipFormat::Json,
    })
}

/// The motion JSON clip (`motion::json`), for the API description only: the reader checks
/// it field by field.
#[derive(ToSchema)]
#[allow(dead_code)]
pub struct MotionJson {
    /// Frames per second, 10 to 240.
    #[schema(minimum = 10, maximum = 240)]
    fps: f32,
    /// Character height in metres (default 1.8).
    #[schema(minimum = 0.5, maximum = 3.0)]
    height: Option<f32>,
    /// The 25 canonical joint names, each once: the order of every frame's rotations.
    #[schema(schema_with = joint_list)]
    joints: Vec<CanonicalJoint>,
    #[schema(min_items = 1)]
    frames: Vec<MotionJsonFrame>,
}

/// One frame of a motion JSON clip.
#[derive(ToSchema)]
#[allow(dead_code)]
pub struct MotionJsonFrame {
    /// Pelvis world position (metres), within the world bound (`/v1/info` limits).
    #[schema(min_items = 3, max_items = 3)]
    hips: Vec<WorldCoordinate>,
    /// One quaternion `[x, y, z, w]` per joint of `joints`; non-unit ones are normalised.
    #[schema(min_items = 25, max_items = 25)]
    rotations: Vec<QuatJson>,
}

/// The 25 canonical joint names, each once (utoipa's attributes cannot say `uniqueItems`).
fn joint_list() -> utoipa::openapi::schema::Array {
    utoipa::openapi::schema::ArrayBuilder::new()
        .items(utoipa::openapi::Ref::from_schema_name("CanonicalJoint"))
        .min_items(Some(25))
        .max_items(Some(25))
        .unique_items(true)
        .description(Some(
            "The 25 canonical joint names, each once: the order of every frame's rotations.",
        ))
        .build()
}

/// A vertex position `[x, y, z]` in metres.
#[derive(ToSchema)]
#[schema(min_items = 3, max_items = 3)]
#[allow(dead_code)]
pub struct Point3(Vec<WorldCoordinate>);

/// A triangle: three indices into `positions`.
#[derive(ToSchema)]
#[schema(min_items = 3, max_items = 3)]
#[allow(dead_code)]
pub struct Triangle(Vec<u32>);

/// A position coordinate in metres, within the default world bound.
#[derive(ToSchema)]
#[schema(minimum = -1000.0, maximum = 1000.0)]
#[allow(dead_code)]
pub struct WorldCoordinate(f32);

/// A quaternion `[x, y, z, w]`, not zero.
#[derive(ToSchema)]
#[schema(min_items = 4, max_items = 4)]
#[allow(dead_code)]
pub struct QuatJson(Vec<QuatComponent>);

/// A quaternion component.
#[derive(ToSchema)]
#[schema(minimum = -2.0, maximum = 2.0)]
#[allow(dead_code)]
pub struct QuatComponent(f32);

/// A canonical joint name (`skeleton::Joint`).
#[derive(ToSchema)]
#[allow(dead_code)]
pub enum CanonicalJoint {
    Hips,
    Spine,
    Spine1,
    Spine2,
    Neck,
    Head,
    HeadEnd,
    LeftShoulder,
    LeftArm,
    LeftForeArm,
    LeftHand,
    LeftHandEnd,
    RightShoulder,
    RightArm,
    RightForeArm,
    RightHand,
    RightHandEnd,
    LeftUpLeg,
    LeftLeg,
    LeftFoot,
    LeftToeBase,
    RightUpLeg,
    RightLeg,
    RightFoot,
    RightToeBase,
}

/// Whether the client asked for a skinned GLB back.
fn wants_glb(headers: &HeaderMap) -> bool {
    headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|a| a.contains("model/gltf-binary"))
}

const GLB_TYPE: &str = "model/gltf-binary";

/// Whether the client asked for BVH back.
fn wants_bvh(headers: &HeaderMap) -> bool {
    headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|a| a.contains("bvh"))
}

const BVH_TYPE: &str = "application/x-bvh";

/// Retarget a whole clip: JSON frames (the motion JSON format), BVH, a skinned GLB or an
/// animated FBX skeleton in; JSON,
/// BVH or a skinned GLB with the target furniture out by `Accept` (`application/json`,
/// default, `application/x-bvh` or `model/gltf-binary`); BVH on a BVH body's own rig and GLB
/// on a glTF body's own character unless `rig=canonical`.
///
/// Session defaults, the same as gRPC `RetargetOptions` and the `retarget` CLI: method
/// `faithful`; foot lock on; z = 0 unless `seed`; height measured from the BVH bind pose (or
/// the JSON clip's) when in 0.5 to 3 m, else 1.8 m; fps from the clip, 10 to 240; solver weights
/// trunk 2, limbs 1, orientation 0.2, hands 0.5, regularizer ω_r 0.01.
#[utoipa::path(
    post,
    path = "/v1/retarget",
    params(RetargetParams),
    request_body(
        description = "The source clip: motion JSON (canonical poses), a BVH file of any supported rig, a skinned and animated GLB, or an FBX file (ASCII or binary 7.x) with an animated skeleton, its units and axes from the file's own settings (docs/FORMATS.md). `application/octet-stream` is read as a GLB or an FBX by the body's magic (`glTF`, `Kaydara FBX Binary`, or an ASCII FBX's `; FBX` header); `text/plain` is a BVH unless it begins with that ASCII FBX header",
        content((MotionJson = "application/json"), ("application/x-bvh"), ("text/plain"), ("model/gltf-binary"), ("model/vnd.fbx"), ("application/octet-stream"))
    ),
    responses(
        (status = 200, description = "The retargeted clip, one frame per input frame: BVH on the body's own rig (`rig=input`, the default for a BVH body) or on the canonical skeleton; a skinned GLB with the target furniture on a glTF body's own character (its nodes, meshes, skins and materials, `rig=input`, the default for a glTF body) or on the canonical skeleton; JSON on the canonical skeleton",
            content(("application/json"), ("application/x-bvh"), ("model/gltf-binary")),
            headers(("Warning" = String, description = "What to check in the result, as `199 interfacerays \"text\"` (e.g. seated frames with no seat under them in the source scene); the text of the CLI's warning and of RetargetClipResponse.warnings"))),
        (status = 400, description = "Malformed request, a bad query parameter or a pose outside the limits (the field names what)", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "Unknown scene id: upload it again", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Over the body or clip-length limits", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "A Content-Encoding other than gzip", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "The target scene cannot serve the source's contacts", body = Problem, content_type = "application/problem+json"),
        (status = 401, description = "Missing or wrong API key (when the server has one)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded or shutting down (see Retry-After)", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "Past the request deadline", body = Problem, content_type = "application/problem+json"),
    )
)]
async fn retarget(
    State(st): St,
    Params(p): Params<RetargetParams>,
    headers: HeaderMap,
    Body(body): Body,
) -> Result<Response, ApiError> {
    let span = tracing::info_span!("clip", transport = "http");
    let result = async {
        let ct = content_type(&headers);
        // Checked once, read by whichever text format the body turns out to be.
        let utf8 = std::str::from_utf8(&body);
        let text = || utf8.map_err(|_| ApiError::invalid("body", "not UTF-8 text"));
        let clip = match ct.as_str() {
            "model/gltf-binary" | "model/gltf+json" => gltf_clip(&body)?,
            FBX_TYPE => fbx_clip(&body)?,
            "" | "application/octet-stream" if body.starts_with(b"glTF") => gltf_clip(&body)?,
            "" | "application/octet-stream" | "text/plain" if is_fbx(&body) => fbx_clip(&body)?,
            "application/octet-stream" => {
                return Err(ApiError::invalid(
                    "body",
                    "application/octet-stream: neither a GLB (`glTF` magic) nor an FBX \
                     (`Kaydara FBX Binary` magic or `; FBX` header); name the type",
                ));
            }
            "application/json" => json_clip(text()?)?,
            "application/x-bvh" | "text/plain" | "model/bvh" => bvh_clip(text()?, &p)?,
            "" if text()?.trim_start().starts_with("HIERARCHY") => bvh_clip(text()?, &p)?,
            "" => json_clip(text()?)?,
            other => {
                return Err(ApiError::invalid(
                    "content-type",
                    format!(
                        "'{other}': send application/json (motion JSON), application/x-bvh, \
                         model/gltf-binary or model/vnd.fbx"
                    ),
                ));
            }
        };
        if clip.poses.len() > st.cfg.max_clip_frames {
            return Err(ApiError::new(
                ErrorKind::ResourceExhausted,
                format!(
                    "{} frames is over the limit of {}",
                    clip.poses.len(),
                    st.cfg.max_clip_frames
                ),
            )
            .with_field("frames"));
        }
        let on_input_rig = match (p.rig.as_deref(), &clip.rig) {
            (None | Some("input"), Some(_)) => true,
            (None | Some("canonical"), _) => false,
            (Some("input"), None) => {
                return Err(ApiError::invalid(
                    "rig",
                    "'input' needs a BVH or skinned glTF body (a JSON or FBX clip is on the \
                     canonical skeleton)",
                ));
            }
            (Some(o), _) => {
                return Err(ApiError::invalid(
                    "rig",
                    format!("'{o}': expected input or canonical"),
                ));
            }
        };
        let annotate = p.annotate.unwrap_or(false);
        if annotate && (wants_glb(&headers) || wants_bvh(&headers)) {
            return Err(ApiError::invalid(
                "annotate",
                "true needs a JSON answer (Accept: application/json)",
            ));
        }
        let source = st
            .cache
            .get(&p.source, "source")
            .await
            .map_err(errors::cache)?;
        let target = st
            .cache
            .get(&p.target, "target")
            .await
            .map_err(errors::cache)?;
        let target_scene = target.clone();
        // Hips beyond the world bound: a JSON clip names the frame, a BVH the body.
        st.cfg.motion_limits.poses(&clip.poses).map_err(|e| {
            let field = match clip.from {
                ClipFormat::Json => format!("frames[{}].{}", e.frame, e.field),
                ClipFormat::Bvh | ClipFormat::Gltf | ClipFormat::Fbx => "body".to_string(),
            };
            ApiError::invalid(field, e.to_string())
        })?;
        let cfg = p
            .session_options(clip.fps, clip.height)
            .and_then(|o| o.build(source, target))
            .map_err(|e| errors::retarget(&e))?;
        let fps = clip.fps;
        let height = cfg.height;
        let warning =
            crate::retarget::seat_warning(&crate::retarget::seated_without_seat(&cfg, &clip.poses));
        // The rays are read off the session only when the answer carries them.
        let look = move |s: &crate::retarget::Session, o: &crate::retarget::StepOutput| {
            annotate.then(|| rays::FrameRays::of(s, o, height))
        };
        let (out, frame_rays) = super::run_clip_observed(&st, cfg, clip.poses, look)
            .await
            .map_err(errors::engine)?;
        let poses: Vec<Pose> = out.iter().map(|o| o.pose).collect();
        let skeleton = Skeleton::new(height);
        let mut buf = Vec::new();
        let globals: Vec<_> = out.iter().map(|o| o.global).collect();
        let input_rig = clip.rig.as_ref().filter(|_| on_input_rig);
        let ctype = if wants_glb(&headers) {
            buf = match input_rig {
                // The body's own character; what it cannot carry (a texture file) is its fault.
                Some(InputRig::Gltf(r)) => r
                    .write_glb(&globals, fps, target_scene.meshes())
                    .map_err(|e| match e {
                        GltfWriteError::Input { .. } => ApiError::invalid("body", e.to_string()),
                        e => ApiError::internal(format!("writing GLB: {e}")),
                    })?,
                _ => crate::motion::gltf_out::write_glb(
                    &skeleton,
                    fps,
                    &poses,
                    target_scene.meshes(),
                )
                .map_err(|e| ApiError::internal(format!("writing GLB: {e}")))?,
            };
            GLB_TYPE
        } else if wants_bvh(&headers) {
            match input_rig {
                Some(InputRig::Bvh(r)) => r
                    .write(&globals, fps)
                    .map_err(|e| ApiError::internal(format!("writing BVH: {e}")))?
                    .write(&mut buf),
                _ => bvh::write_canonical(
                    &skeleton,
                    fps,
                    &poses,
                    &mut buf,
                    bvh::CENTIMETRES_PER_METRE,
                ),
            }
            .map_err(|e| ApiError::internal(format!("writing BVH: {e}")))?;
            BVH_TYPE
        } else {
            crate::motion::json::write(&skeleton, fps, &poses, &mut buf)
                .map_err(|e| ApiError::internal(format!("writing JSON: {e}")))?;
            if annotate {
                let frame_rays: Vec<_> = frame_rays.into_iter().flatten().collect();
                buf = annotated(&buf, &out, &frame_rays, &target_scene, fps, height)?;
            }
            "application/json"
        };
        let mut res = (StatusCode::OK, buf).into_response();
        res.headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(ctype));
        // RFC 9111 §5.5 form: code 199 ("miscellaneous"), the agent, the text quoted.
        if let Some(w) = warning
            && let Ok(v) = HeaderValue::from_str(&format!("199 interfacerays \"{w}\""))
        {
            res.headers_mut().insert(header::WARNING, v);
        }
        Ok(res)
    }
    .instrument(span)
    .await;
    result.map_err(|e| count(&st, e))
}

/// A JSON answer with `annotate=true`: each frame of the motion JSON `clip` gains the contacts
/// (named as in gRPC's `RetargetedFrame`), `eval::metrics::frame_metrics` on `target` and the
/// target InterFaceRays with their IIW (`rays`); the clip, `rays_iiw`, where the weights came
/// from.
fn annotated(
    clip: &[u8],
    out: &[crate::retarget::StepOutput],
    frame_rays: &[rays::FrameRays],
    target: &crate::scene::Scene,
    fps: f32,
    height: f32,
) -> Result<Vec<u8>, ApiError> {
    let internal = |e: String| ApiError::internal(format!("writing JSON: {e}"));
    let mut v: serde_json::Value =
        serde_json::from_slice(clip).map_err(|e| internal(e.to_string()))?;
    let globals: Vec<_> = out.iter().map(|o| o.global).collect();
    let expected: Vec<_> = out.iter().map(|o| o.remapped).collect();
    let metrics = crate::eval::metrics::frame_metrics(target, &globals, &expected, fps, height);
    if let Some(r) = frame_rays.first() {
        v["rays_iiw"] = r.source.name().into();
    }
    let frames = v["frames"]
        .as_array_mut()
        .filter(|f| f.len() == out.len() && frame_rays.len() == out.len())
        .ok_or_else(|| internal("frames do not match the clip".into()))?;
    for (((frame, o), m), r) in frames.iter_mut().zip(out).zip(&metrics).zip(frame_rays) {
        let f = frame
            .as_object_mut()
            .ok_or_else(|| internal("a frame is not an object".into()))?;
        f.insert("source_contacts".into(), contacts(&o.source_contacts));
        f.insert("remapped_contacts".into(), contacts(&o.remapped));
        f.insert(
            "metrics".into(),
            serde_json::json!({
                "foot_sliding": m.foot_sliding,
                "slide_speed": short(m.slide_speed),
                "penetration": short(m.penetration),
                "broken_interaction": m.broken_interaction,
            }),
        );
        f.insert("rays".into(), r.to_json());
    }
    serde_json::to_vec(&v).map_err(|e| internal(e.to_string()))
}

/// Contacts per effector, as gRPC's `Contact` (`effector`, `label`).
fn contacts(c: &crate::sensing::contact::ContactLabels) -> serde_json::Value {
    crate::skeleton::Effector::ALL
        .iter()
        .map(|e| serde_json::json!({"effector": e.name(), "label": c.furniture[e.index()].name()}))
        .collect()
}

/// An f32 as the f64 of its shortest decimal form, so the JSON reads `0.05`, not
/// `0.05000000074505806`.
fn short(x: f32) -> f64 {
    x.to_string().parse().unwrap_or(f64::from(x))
}

/// Server limits, as `GET /v1/info` reports them.
#[derive(Debug, Serialize, ToSchema)]
pub struct Limits {
    pub max_sessions: usize,
    pub max_requests: usize,
    pub max_message_bytes: usize,
    pub max_clip_frames: usize,
    pub max_scene_bytes: u64,
    pub max_scene_triangles: usize,
    pub scene_cache_bytes: u64,
    pub max_batch: usize,
    pub request_timeout_ms: u64,
    pub frame_timeout_ms: u64,
    pub idle_timeout_ms: u64,
    /// Every client position (joints, hips, scene vertices) lies within ± this many metres
    /// of the origin on each axis (`--world-bound`).
    pub world_bound_m: f32,
    /// A rotation quaternion's norm may differ from 1 by at most this (then normalised).
    pub quaternion_norm_tolerance: f32,
    /// Most joints in a gRPC `Skeleton`.
    pub max_skeleton_joints: usize,
    /// Shortest canonical bone (metres) in a client skeleton's bind pose.
    pub min_bone_length_m: f32,
    /// Longest a frame waits for a compute thread before it is refused (overload).
    pub max_queue_delay_ms: u64,
    /// Longest a stream's next frame may wait behind its earlier ones before the stream is
    /// refused (`--max-frame-lag`: overload that queues in the stream itself).
    pub max_frame_lag_ms: u64,
    /// Inference rows that may queue across sessions before frames are refused.
    pub batch_queue: usize,
}

/// Model and server information.
#[derive(Debug, Serialize, ToSchema)]
pub struct Info {
    /// Server version (crate version).
    pub version: String,
    /// Model variant (e.g. `ours`).
    pub model_variant: String,
    /// Inference backend (`tract`, `onnxruntime`).
    pub backend: String,
    /// Decoder details (names, versions, hashes) as the model loader reports them.
    pub models: serde_json::Value,
    pub limits: Limits,
    /// Coordinate systems a Retarget stream may use.
    pub coordinate_systems: Vec<String>,
    pub sessions_active: usize,
    pub uptime_s: f64,
    /// The method's own numbers every session runs with (`retarget::Tuning`: follow rates,
    /// faithful prior, seat and foot-lock thresholds), each documented with the measurement
    /// that chose it in docs/ARCHITECTURE.md "Method numbers".
    #[schema(value_type = Object)]
    pub tuning: serde_json::Value,
}

/// Model versions, backend and limits.
#[utoipa::path(get, path = "/v1/info", responses((status = 200, body = Info)))]
async fn info(State(st): St) -> Json<Info> {
    let c = &st.cfg;
    let mi = st.engine.info();
    Json(Info {
        version: env!("CARGO_PKG_VERSION").to_string(),
        model_variant: mi.variant.clone(),
        backend: mi.backend.to_string(),
        models: model_details(mi),
        limits: Limits {
            max_sessions: c.max_sessions,
            max_requests: c.max_requests,
            max_message_bytes: c.max_message_bytes,
            max_clip_frames: c.max_clip_frames,
            max_scene_bytes: c.scene_limits.max_bytes,
            max_scene_triangles: c.scene_limits.max_triangles,
            scene_cache_bytes: c.scene_cache_bytes,
            max_batch: c.batch.max_batch,
            request_timeout_ms: c.request_timeout.as_millis() as u64,
            frame_timeout_ms: c.frame_timeout.as_millis() as u64,
            idle_timeout_ms: c.idle_timeout.as_millis() as u64,
            world_bound_m: c.motion_limits.world_bound(),
            quaternion_norm_tolerance: crate::motion::limits::QUAT_NORM_TOLERANCE,
            max_skeleton_joints: MAX_JOINTS,
            min_bone_length_m: crate::motion::hierarchy::MIN_BONE_LENGTH,
            max_queue_delay_ms: c.max_queue_delay.as_millis() as u64,
            max_frame_lag_ms: c.max_frame_lag.as_millis() as u64,
            batch_queue: c.batch.queue_capacity,
        },
        coordinate_systems: ["GLTF", "UNITY", "UNREAL"].map(String::from).to_vec(),
        tuning: serde_json::to_value(crate::retarget::Tuning::default())
            .unwrap_or(serde_json::Value::Null),
        sessions_active: st.sessions_active(),
        uptime_s: st.uptime().as_secs_f64(),
    })
}

/// Decoder details for `/v1/info`.
pub fn model_details(mi: &crate::infer::ModelInfo) -> serde_json::Value {
    let meta = |d: &crate::infer::DecoderMeta| {
        serde_json::json!({
            "kind": d.kind,
            "variant": d.variant,
            "layout_version": d.layout_version,
            "latent_dim": d.latent_dim,
            "training_data_sha256": d.training_data_sha256,
            "git_commit": d.git_commit,
        })
    };
    serde_json::json!({
        "dir": mi.dir.display().to_string(),
        "iiw": mi.iiw.as_ref().map(meta),
        "key_pose": meta(&mi.key_pose),
    })
}

/// Liveness: the process answers.
#[utoipa::path(get, path = "/healthz", responses((status = 200, description = "Alive", body = String)))]
async fn healthz() -> &'static str {
    "ok\n"
}

/// Readiness: 200 while serving, 503 once draining.
#[utoipa::path(get, path = "/readyz", responses(
    (status = 200, description = "Ready", body = String),
    (status = 503, description = "Draining", body = Problem, content_type = "application/problem+json"),
))]
async fn readyz(State(st): St) -> Result<&'static str, ApiError> {
    if st.drain.is_draining() {
        Err(ApiError::new(
            ErrorKind::Unavailable,
            "draining: shutting down",
        ))
    } else {
        Ok("ready\n")
    }
}

/// Prometheus metrics (OpenMetrics text).
#[utoipa::path(get, path = "/metrics", responses((status = 200, description = "OpenMetrics text", content_type = "application/openmetrics-text")))]
async fn metrics(State(st): St) -> Response {
    let mut res = st.metrics.render().into_response();
    res.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/openmetrics-text; version=1.0.0; charset=utf-8"),
    );
    res
}

/// This API's OpenAPI description.
#[utoipa::path(get, path = "/openapi.yaml", responses((status = 200, description = "OpenAPI 3 YAML", content_type = "application/yaml")))]
async fn openapi_yaml() -> Response {
    let mut res = openapi_text().into_response();
    res.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/yaml"),
    );
    res
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "InterFaceRays retargeting service",
        description = "Retargets human-furniture interaction motion onto new furniture. The streaming API is gRPC (interfacerays.v1.Retargeter, proto/interfacerays/v1/retargeter.proto); this HTTP API serves scenes, whole clips, info, probes and metrics. Errors are application/problem+json naming the field. With an API key configured, send `Authorization: Bearer <key>` or `X-Api-Key: <key>` (probes, metrics and this document are exempt).",
        license(name = "see repository")
    ),
    paths(
        put_scene,
        get_scene,
        retarget,
        info,
        healthz,
        readyz,
        metrics,
        openapi_yaml
    ),
    components(schemas(
        PutSceneResponse,
        SceneSummary,
        MeshDocument,
        MeshJson,
        MotionJson,
        MotionJsonFrame,
        WorldCoordinate,
        Point3,
        Triangle,
        QuatJson,
        QuatComponent,
        CanonicalJoint,
        Problem,
        Info,
        Limits
    ))
)]
pub struct ApiDoc;

/// The OpenAPI document as YAML (what `/openapi.yaml` serves and the repository keeps).
pub fn openapi_text() -> String {
    let mut doc = ApiDoc::openapi();
    doc.info.version = "v1".to_string();
    doc.to_yaml().unwrap_or_else(|e| format!("# error: {e}\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesh_documents_may_be_in_an_engines_axes() {
        let mut headers = HeaderMap::new();
        headers.insert(header::CONTENT_TYPE, "application/json".parse().unwrap());
        // A seat 1 m in front of an Unreal character (UE +X, centimetres, Z up).
        let doc = serde_json::json!({"meshes": [{"label": "chair",
            "positions": [[75, -25, 45], [125, -25, 45], [125, 25, 45], [75, 25, 45]],
            "triangles": [[0, 1, 2], [0, 2, 3]]}]});
        let body = Bytes::from(doc.to_string());
        let p = |cs: Option<&str>| SceneParams {
            unit_scale: None,
            up_axis: None,
            label: None,
            coordinate_system: cs.map(String::from),
        };
        let Upload::Meshes(m) = scene_upload(&headers, &p(Some("unreal")), body.clone()).unwrap()
        else {
            panic!("meshes")
        };
        let centre = m[0].positions.iter().sum::<glam::Vec3>() / 4.0;
        // Epic's glTF exporter: (x, z, y) × 0.01.
        assert!(
            (centre - glam::Vec3::new(1.0, 0.45, 0.0)).length() < 1e-6,
            "{centre}"
        );
        let e = scene_upload(&headers, &p(Some("maya")), body.clone())
            .err()
            .unwrap();
        assert_eq!(e.field.as_deref(), Some("coordinate_system"));
        // Files are in their own convention.
        let mut glb = HeaderMap::new();
        glb.insert(header::CONTENT_TYPE, "model/gltf-binary".parse().unwrap());
        let e = scene_upload(&glb, &p(Some("unity")), Bytes::from_static(b"glTF"))
            .err()
            .unwrap();
        assert_eq!(e.field.as_deref(), Some("coordinate_system"));
    }

    /// JSON Schema's `integer` is any number without a fractional part: `2.0` is an index.
    #[test]
    fn triangle_indices_may_be_integral_floats() {
        let mut headers = HeaderMap::new();
        headers.insert(header::CONTENT_TYPE, "application/json".parse().unwrap());
        let p = SceneParams {
            unit_scale: None,
            up_axis: None,
            label: None,
            coordinate_system: None,
        };
        let doc = |t: serde_json::Value| {
            let d = serde_json::json!({"meshes": [{"label": "chair",
                "positions": [[0, 0, 0], [1, 0, 0], [0, 0, 1]], "triangles": [t]}]});
            scene_upload(&headers, &p, Bytes::from(d.to_string()))
        };
        let Upload::Meshes(m) = doc(serde_json::json!([0, 1.0, 2e0])).unwrap() else {
            panic!("meshes")
        };
        assert_eq!(m[0].triangles, vec![[0, 1, 2]]);
        for bad in [
            serde_json::json!([0, 1.5, 2]),
            serde_json::json!([0, -1, 2]),
            serde_json::json!([0, 1, 4294967296u64]),
        ] {
            let e = doc(bad.clone()).err().unwrap();
            assert_eq!(e.field.as_deref(), Some("body"), "{bad}");
            assert!(e.message.contains("vertex index"), "{bad}: {}", e.message);
        }
    }

    #[test]
    fn documented_joint_names_are_the_canonical_ones() {
        let doc = serde_json::to_value(ApiDoc::openapi()).unwrap();
        let names = &doc["components"]["schemas"]["CanonicalJoint"]["enum"];
        assert_eq!(names, &serde_json::json!(crate::skeleton::Joint::NAMES));
    }

    /// `openapi.yaml` at the repository root is generated from the handlers; regenerate with
    /// `IR_UPDATE_OPENAPI=1 cargo test openapi_file_matches_the_code`.
    #[test]
    fn openapi_file_matches_the_code() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("openapi.yaml");
        let generated = super::openapi_text();
        if std::env::var_os("IR_UPDATE_OPENAPI").is_some() {
            std::fs::write(&path, &generated).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            on_disk == generated,
            "openapi.yaml is out of date with the HTTP handlers: run `IR_UPDATE_OPENAPI=1 cargo test openapi_file_matches_the_code` and commit it"
        );
    }
}
