//! The HTTP API's own request types (serde, described by utoipa): query parameters and the
//! mesh JSON document, and their translation into domain options. No wire type of the gRPC API
//! appears here; both transports build a session through [`SessionOptions::build`].

use super::{Point3, Triangle};
use crate::retarget::{Method, RetargetError, SessionOptions, Tuning};
use crate::scene::Label;
use crate::scene::import::{ImportOptions, UpAxis};
use crate::server::error::ApiError;
use crate::server::input::{import_options, unit_scale};
use serde::Deserialize;
use utoipa::{IntoParams, ToSchema};

#[derive(Debug, Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct SceneParams {
    /// Metres per file unit (default 1).
    #[param(exclusive_minimum = 0.0, maximum = 1000.0)]
    pub unit_scale: Option<f32>,
    /// Up axis of the file: `y` (default) or `z`.
    #[param(pattern = "^[yYzZ]$")]
    pub up_axis: Option<String>,
    /// Label for nodes that name none (chair, desk, bed, board, ground; `null`: not furniture).
    #[param(pattern = "^(chair|desk|bed|board|ground|null)$")]
    pub label: Option<String>,
    /// Axes and unit of a mesh JSON document: `gltf` (default: metres, Y up, right-handed),
    /// `unity` or `unreal` (as the gRPC CoordinateSystem), converted to glTF on the way in.
    /// Files keep their own convention (use `unit_scale` and `up_axis`).
    #[param(pattern = "^(gltf|unity|unreal|GLTF|UNITY|UNREAL)$")]
    pub coordinate_system: Option<String>,
}

impl SceneParams {
    /// The file import options of the query: `unit_scale`, `up_axis`, `label`.
    pub fn import_options(&self) -> Result<ImportOptions, ApiError> {
        let scale = unit_scale(self.unit_scale.unwrap_or(1.0), "unit_scale")?;
        let up_axis = match self.up_axis.as_deref() {
            None => UpAxis::Y,
            Some(s) => s
                .parse::<UpAxis>()
                .map_err(|e| ApiError::invalid("up_axis", e.to_string()))?,
        };
        let label = self
            .label
            .as_deref()
            .map(|s| parse_label(s, "label"))
            .transpose()?;
        Ok(import_options(scale, up_axis, label))
    }
}

pub fn parse_label(s: &str, field: &str) -> Result<Label, ApiError> {
    s.parse::<Label>()
        .map_err(|e| ApiError::invalid(field, e.to_string()))
}

/// Inline meshes (`application/json` without a glTF `asset`): metres, Y up, unless the
/// `coordinate_system` query parameter says otherwise.
#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshDocument {
    /// At least one mesh: a scene with no furniture is refused.
    #[schema(min_items = 1)]
    pub meshes: Vec<MeshJson>,
}

#[derive(Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshJson {
    #[serde(default)]
    pub name: String,
    /// chair, desk, bed, board or ground.
    #[schema(pattern = "^(chair|desk|bed|board|ground)$")]
    pub label: String,
    /// Vertex positions (metres), within the world bound (`/v1/info` limits).
    #[schema(min_items = 1, value_type = Vec<Point3>)]
    pub positions: Vec<[f32; 3]>,
    /// Vertex indices per triangle, each below the number of positions.
    #[schema(min_items = 1, value_type = Vec<Triangle>)]
    pub triangles: Vec<[VertexIndex; 3]>,
}

/// A vertex index as JSON Schema's `integer` reads one: any number without a fractional part
/// (`3`, `3.0`, `3e0`), so a document valid under openapi.yaml is read as it says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VertexIndex(pub u32);

impl<'de> Deserialize<'de> for VertexIndex {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = VertexIndex;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                write!(f, "a vertex index: a whole number from 0 to {}", u32::MAX)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<VertexIndex, E> {
                u32::try_from(v)
                    .map(VertexIndex)
                    .map_err(|_| E::invalid_value(serde::de::Unexpected::Unsigned(v), &self))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<VertexIndex, E> {
                u32::try_from(v)
                    .map(VertexIndex)
                    .map_err(|_| E::invalid_value(serde::de::Unexpected::Signed(v), &self))
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<VertexIndex, E> {
                if v.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&v) {
                    Ok(VertexIndex(v as u32))
                } else {
                    Err(E::invalid_value(serde::de::Unexpected::Float(v), &self))
                }
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Debug, Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct RetargetParams {
    /// Source scene id (from `POST /v1/scenes`).
    #[param(pattern = "^[0-9a-f]{64}$")]
    pub source: String,
    /// Target scene id.
    #[param(pattern = "^[0-9a-f]{64}$")]
    pub target: String,
    /// Label remapping rules, e.g. `desk=board,chair=null`.
    pub label_rules: Option<String>,
    /// Seed for sampled latents; absent: deterministic (z = 0).
    pub seed: Option<u64>,
    /// Character height in metres, 0.5 to 3 (default: the JSON clip's, or measured from the BVH
    /// bind pose, joints and End Sites, when that lies in 0.5 to 3 m, else 1.8).
    #[param(minimum = 0.5, maximum = 3.0)]
    pub height: Option<f32>,
    /// `faithful` (default): keep the performer's pose wherever the target allows it; `paper`:
    /// the generated key pose leads (the paper's pipeline).
    #[param(pattern = "^(faithful|paper)$")]
    pub method: Option<String>,
    /// Pin planted toes (no foot sliding); default true. `false` for deliberate slides.
    pub foot_lock: Option<bool>,
    /// The method's own numbers for this clip: a JSON object naming only the fields it
    /// changes, e.g. `{"hand_follow":0.3}` (URL-encoded; `GET /v1/info` `tuning` lists every
    /// field at its default). Absent: defaults.
    pub tuning: Option<String>,
    /// BVH length unit: `cm` (default), `m`, or `fit` (scale to `height`).
    #[param(pattern = "^(cm|m|fit)$")]
    pub bvh_unit: Option<String>,
    /// BVH up axis: `y` (default) or `z`.
    #[param(pattern = "^[yYzZ]$")]
    pub bvh_up: Option<String>,
    /// The rig of a BVH or GLB answer: `input` (the default: a BVH body's own joints,
    /// hierarchy, OFFSETs and channels in a BVH answer; a glTF body's own nodes, meshes, skins
    /// and materials in a GLB answer; as the `retarget` CLI writes) or `canonical` (the
    /// 25-joint canonical skeleton; always so for a JSON or FBX body).
    pub rig: Option<String>,
    /// JSON answers only: add per frame gRPC's `source_contacts` and `remapped_contacts`
    /// (`[{effector, label}]`, the six effectors, label `null` out of contact) and `metrics`:
    /// `foot_sliding` (toes sliding into this frame, 0 to 2: FS's count), `slide_speed` (fastest
    /// horizontal speed of a toe on the ground, m/s), `penetration` (deepest contact sphere
    /// inside target furniture, metres) and `broken_interaction` (BI of this frame), as
    /// docs/EVAL.md "Metrics" defines them; and `rays`, the target scene's InterFaceRays as the
    /// paper's Fig. 5 draws them: only the rays that hit (at most 540), `points` (world
    /// `[x, y, z]`, metres, rounded to the millimetre), `iiw` (per ray the largest of its six
    /// weights, 0 to 1, rounded to 0.01) and `effector` (the index of that weight's effector:
    /// 0 base, 1 spine, 2 right hand, 3 left hand, 4 right foot, 5 left foot), at most about
    /// 17 kB of JSON per frame (4 to 6 kB for the 140 to 220 hits of the viewer's examples).
    /// The clip's `rays_iiw` says whose weights: `generated` (the IIW generator's Ê^IIW) or
    /// `eq3` (Eq. 3 on the answer's pose, for a model without an IIW generator). The rays are
    /// those of the model tick the frame was answered from, cast from its root. Default false: the answer is then a motion JSON clip that `POST /v1/retarget`
    /// reads back (it refuses these extra fields).
    pub annotate: Option<bool>,
}

impl RetargetParams {
    /// The session options of the query for a clip at `fps`; an unset height is the clip's
    /// (`clip_height`: the JSON clip's, or measured from the bind pose) or the default. The
    /// error's field is relative to the options, as the query names them.
    pub fn session_options(
        &self,
        fps: f32,
        clip_height: Option<f32>,
    ) -> Result<SessionOptions, RetargetError> {
        let method = Method::parse_or_default(self.method.as_deref().unwrap_or_default())?;
        Ok(SessionOptions::at_fps(fps)
            .with_height(self.height.or(clip_height))
            .with_label_rules(self.label_rules.clone().unwrap_or_default())
            .with_seed(self.seed)
            .with_foot_lock(self.foot_lock.unwrap_or(true))
            .with_method(method)
            .with_tuning(Tuning::from_json(
                self.tuning.as_deref().unwrap_or_default(),
            )?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;
    use crate::server::extract::parse_query;
    use std::sync::Arc;

    fn params(query: &str) -> RetargetParams {
        let ids = format!("source={0}&target={0}", "a".repeat(64));
        parse_query(&format!("{ids}{query}")).unwrap()
    }

    /// The query's options reach `SessionOptions` under the names the query gives them.
    #[test]
    fn the_query_becomes_session_options() {
        let o = params("").session_options(60.0, Some(1.6)).unwrap();
        let mut expected = SessionOptions::at_fps(60.0).with_height(Some(1.6));
        assert_eq!(o, expected);
        let o = params("&height=1.7&seed=3&foot_lock=false&method=paper&label_rules=desk%3Dboard")
            .session_options(30.0, Some(1.6))
            .unwrap();
        expected = SessionOptions::at_fps(30.0)
            .with_height(Some(1.7))
            .with_seed(Some(3))
            .with_foot_lock(false)
            .with_method(Method::Paper)
            .with_label_rules("desk=board");
        assert_eq!(o, expected);
        let e = params("&method=best")
            .session_options(30.0, None)
            .unwrap_err();
        assert_eq!(e.field().as_deref(), Some("method"));
        let (a, b) = (Arc::new(Scene::empty()), Arc::new(Scene::empty()));
        let e = params("&height=9")
            .session_options(30.0, None)
            .unwrap()
            .build(a, b);
        assert_eq!(e.unwrap_err().field().as_deref(), Some("height"));
        // Tuning: a URL-encoded JSON object; a bad value names its field.
        let o = params("&tuning=%7B%22hand_follow%22%3A0.3%7D")
            .session_options(30.0, None)
            .unwrap();
        assert_eq!(o.tuning.hand_follow, 0.3);
        let e = params("&tuning=%7B%22hand_follow%22%3A0%7D")
            .session_options(30.0, None)
            .unwrap_err();
        assert_eq!(e.field().as_deref(), Some("tuning.hand_follow"));
    }
}
