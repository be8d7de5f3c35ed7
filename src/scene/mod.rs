//! Furniture scenes: labelled triangle meshes plus the implicit ground plane y = 0, one BVH,
//! and the geometric queries the sensors are built from (`cast_ray`, `closest_point`,
//! `sphere_contact`). Pure and synchronous. Rays cast straight down (the vertical InterFaceRays)
//! use a column grid instead of the BVH (`column_grid`), with the same triangle test and result.

mod column_grid;
mod error;
pub mod export;
pub mod fixtures;
pub mod geom;
mod hash;
pub mod import;
pub mod label;
pub mod mesh;

pub use error::SceneError;
pub use hash::SceneId;
pub use label::{LABEL_COUNT, Label, UnknownLabel};
pub use mesh::Mesh;

use column_grid::ColumnGrid;
use glam::{Vec3, Vec3A};
use obvhs::{
    BvhBuildParams,
    aabb::Aabb,
    bvh2::{Bvh2, builder::build_bvh2_from_tris},
    ray::{Ray, RayHit as BvhHit},
    triangle::Triangle,
};
use std::sync::OnceLock;
use std::time::Duration;

/// Size limits applied to every scene, wherever it comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SceneLimits {
    /// Largest accepted file or upload, in bytes.
    pub max_bytes: u64,
    /// Largest accepted triangle count over all meshes.
    pub max_triangles: usize,
}

impl Default for SceneLimits {
    fn default() -> Self {
        SceneLimits {
            max_bytes: 64 << 20,
            max_triangles: 2_000_000,
        }
    }
}

/// What building a scene found that is worth reporting but not fatal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SceneStats {
    pub meshes: usize,
    pub triangles: usize,
    /// Zero-area or collapsed triangles that were skipped.
    pub degenerate_skipped: usize,
    /// Non-triangle primitives (points, lines) in the source file that were not imported.
    pub primitives_skipped: usize,
}

/// The closest hit of a ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Distance along the (unit) ray direction.
    pub t: f32,
    pub point: Vec3,
    pub label: Label,
}

/// The closest surface point to a query point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    pub point: Vec3,
    /// Distance from the query point; 0 below the ground plane.
    pub distance: f32,
    pub label: Label,
}

/// A validated scene with its BVH, built once and then only queried.
pub struct Scene {
    meshes: Vec<Mesh>,
    /// World-space triangles in BVH leaf order, so a leaf's range indexes them directly.
    tris: Vec<Triangle>,
    labels: Vec<Label>,
    bvh: Bvh2,
    /// The same triangles by XZ column, for rays cast straight down; built on the first such
    /// ray (about 3 ms for 30k triangles), so `build` costs what the BVH costs.
    columns: OnceLock<ColumnGrid>,
    id: SceneId,
    stats: SceneStats,
    bounds: Option<(Vec3, Vec3)>,
}

impl std::fmt::Debug for Scene {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Scene")
            .field("id", &self.id)
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl Scene {
    /// A scene with only the ground plane.
    pub fn empty() -> Scene {
        Scene::build("<empty>", Vec::new(), &SceneLimits::default()).expect("empty scene is valid")
    }

    /// Validate meshes and build the BVH. `source` names the file (or upload) in errors.
    /// Non-finite vertices, out-of-range indices, empty meshes, `null` labels and size
    /// overruns are errors; degenerate triangles are skipped and counted.
    pub fn build(
        source: &str,
        meshes: Vec<Mesh>,
        limits: &SceneLimits,
    ) -> Result<Scene, SceneError> {
        let total: usize = meshes.iter().map(|m| m.triangles.len()).sum();
        if total > limits.max_triangles {
            return Err(SceneError::TooManyTriangles {
                file: source.to_string(),
                count: total,
                limit: limits.max_triangles,
            });
        }
        let mut tris = Vec::with_capacity(total);
        let mut labels = Vec::with_capacity(total);
        let mut degenerate = 0;
        for m in &meshes {
            validate_mesh(source, m)?;
            let world: Vec<Vec3A> = m
                .positions
                .iter()
                .map(|&p| m.transform.transform_point3a(p.into()))
                .collect();
            if let Some(index) = world.iter().position(|p| !p.is_finite()) {
                return Err(SceneError::NonFiniteVertex {
                    file: source.to_string(),
                    mesh: m.name.clone(),
                    index,
                });
            }
            for t in &m.triangles {
                let (a, b, c) = (
                    world[t[0] as usize],
                    world[t[1] as usize],
                    world[t[2] as usize],
                );
                if geom::double_area(a, b, c) <= 1e-12 {
                    degenerate += 1;
                    continue;
                }
                tris.push(Triangle {
                    v0: a,
                    v1: b,
                    v2: c,
                });
                labels.push(m.label);
            }
        }
        let id = SceneId::of(&tris, &labels);
        let bounds = tris.iter().fold(None, |acc: Option<(Vec3, Vec3)>, t| {
            let (lo, hi) = acc.unwrap_or((Vec3::from(t.v0), Vec3::from(t.v0)));
            let tmin = Vec3::from(t.v0.min(t.v1).min(t.v2));
            let tmax = Vec3::from(t.v0.max(t.v1).max(t.v2));
            Some((lo.min(tmin), hi.max(tmax)))
        });
        let (bvh, tris, labels) = if tris.is_empty() {
            (Bvh2::default(), tris, labels)
        } else {
            let mut bvh = build_bvh2_from_tris(
                &tris,
                BvhBuildParams::medium_build(),
                &mut Duration::default(),
            );
            // Reorder primitives into leaf order: traversal then reads them contiguously.
            let order = std::mem::take(&mut bvh.primitive_indices);
            let tris2: Vec<Triangle> = order.iter().map(|&i| tris[i as usize]).collect();
            let labels2: Vec<Label> = order.iter().map(|&i| labels[i as usize]).collect();
            bvh.primitive_indices = (0..order.len() as u32).collect();
            (bvh, tris2, labels2)
        };
        let stats = SceneStats {
            meshes: meshes.len(),
            triangles: tris.len(),
            degenerate_skipped: degenerate,
            primitives_skipped: 0,
        };
        Ok(Scene {
            meshes,
            tris,
            labels,
            bvh,
            columns: OnceLock::new(),
            id,
            stats,
            bounds,
        })
    }

    /// Content id: SHA-256 of the canonical triangles and labels.
    pub fn id(&self) -> &SceneId {
        &self.id
    }

    pub fn stats(&self) -> SceneStats {
        self.stats
    }

    /// The meshes the scene was built from (for pictures and export).
    pub fn meshes(&self) -> &[Mesh] {
        &self.meshes
    }

    /// World-space triangles with their labels, in BVH order.
    pub fn triangles(&self) -> impl ExactSizeIterator<Item = ([Vec3; 3], Label)> + '_ {
        self.tris
            .iter()
            .zip(&self.labels)
            .map(|(t, &l)| ([t.v0.into(), t.v1.into(), t.v2.into()], l))
    }

    /// Bounding box of the furniture (not the ground); `None` for an empty scene.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.bounds
    }

    /// Whether any furniture triangle carries this label (the ground is always present).
    pub fn has_label(&self, label: Label) -> bool {
        label == Label::Ground || self.labels.contains(&label)
    }

    /// Closest hit of the unbounded ray `origin + t·dir` (t > 0; `dir` unit length) against the
    /// furniture and the ground plane. A ray straight down (`dir` = (0, y < 0, 0) exactly; the
    /// vertical InterFaceRays after a yaw rotation, whose y is −1 to within an ulp) is answered
    /// from the column grid, any other from the BVH; both give the same hit.
    #[inline]
    pub fn cast_ray(&self, origin: Vec3, dir: Vec3) -> Option<RayHit> {
        if dir.x == 0.0 && dir.z == 0.0 && dir.y < 0.0 {
            self.cast_ray_down(origin, dir)
        } else {
            self.cast_ray_bvh(origin, dir)
        }
    }

    /// The ground's distance along the ray, if the ray meets it from above or on it.
    #[inline(always)]
    fn ground_t(origin: Vec3, dir: Vec3) -> (f32, Label) {
        if dir.y < 0.0 && origin.y >= 0.0 {
            (-origin.y / dir.y, Label::Ground)
        } else {
            (f32::INFINITY, Label::Null)
        }
    }

    /// `cast_ray` for `dir` = (±0, y < 0, ±0), through the column grid.
    #[inline]
    fn cast_ray_down(&self, origin: Vec3, dir: Vec3) -> Option<RayHit> {
        let (mut best_t, mut best_label) = Scene::ground_t(origin, dir);
        if let Some((t, i)) =
            self.columns()
                .drop_ray(&self.tris, &self.bvh.nodes, origin, dir, best_t)
        {
            best_t = t;
            best_label = self.labels[i as usize];
        }
        best_t.is_finite().then(|| RayHit {
            t: best_t,
            point: origin + dir * best_t,
            label: best_label,
        })
    }

    /// The column grid, built on first use.
    #[inline]
    fn columns(&self) -> &ColumnGrid {
        self.columns
            .get_or_init(|| ColumnGrid::build(&self.tris, &self.bvh))
    }

    /// `cast_ray` through the BVH, for any direction.
    #[inline]
    fn cast_ray_bvh(&self, origin: Vec3, dir: Vec3) -> Option<RayHit> {
        let (mut best_t, mut best_label) = Scene::ground_t(origin, dir);
        let ray = bvh_ray(origin, dir, best_t);
        // The traversal's own first test, made before its setup (stack, shear): most rays
        // above the furniture end here.
        if self
            .bvh
            .nodes
            .first()
            .is_some_and(|root| root.aabb().intersect_ray(&ray) < best_t)
        {
            let mut hit = BvhHit::none();
            let shear = RayShear::new(ray.origin, ray.direction);
            if self.bvh.ray_traverse(ray, &mut hit, |ray, id| {
                let t = &self.tris[id];
                shear.intersect(t.v0, t.v1, t.v2, ray.tmin, ray.tmax)
            }) && hit.t < best_t
            {
                best_t = hit.t;
                best_label = self.labels[hit.primitive_id as usize];
            }
        }
        best_t.is_finite().then(|| RayHit {
            t: best_t,
            point: origin + dir * best_t,
            label: best_label,
        })
    }

    /// Closest surface point (furniture or ground) within `max_distance` of `p`.
    #[inline]
    pub fn closest_point(&self, p: Vec3, max_distance: f32) -> Option<SurfacePoint> {
        let mut best = None;
        let mut best_d = max_distance;
        let ground_d = p.y.max(0.0);
        if ground_d <= best_d {
            best_d = ground_d;
            best = Some(SurfacePoint {
                point: Vec3::new(p.x, 0.0, p.z),
                distance: ground_d,
                label: Label::Ground,
            });
        }
        self.closest_furniture_point(p, best_d).or(best)
    }

    /// Closest furniture point (ground excluded) strictly nearer than `max_distance`.
    pub fn closest_furniture_point(&self, p: Vec3, max_distance: f32) -> Option<SurfacePoint> {
        self.closest_point_where(p, max_distance, |_| true)
    }

    /// Closest point of furniture labelled `label` strictly nearer than `max_distance`.
    pub fn closest_labelled_point(
        &self,
        p: Vec3,
        label: Label,
        max_distance: f32,
    ) -> Option<SurfacePoint> {
        self.closest_point_where(p, max_distance, |l| l == label)
    }

    fn closest_point_where(
        &self,
        p: Vec3,
        max_distance: f32,
        keep: impl Fn(Label) -> bool,
    ) -> Option<SurfacePoint> {
        if self.tris.is_empty() {
            return None;
        }
        let pa = Vec3A::from(p);
        let mut best_d2 = max_distance * max_distance;
        let mut best: Option<(Vec3A, Label)> = None;
        let r = Vec3A::splat(max_distance);
        let mut query = Aabb::new(pa - r, pa + r);
        self.bvh.aabb_traverse(query, |bvh, node_index| {
            let node = &bvh.nodes[node_index as usize];
            // The box shrinks as closer points are found; skip leaves that no longer reach it.
            if !node.aabb().intersect_aabb(&query) {
                return true;
            }
            for id in node.first_index..node.first_index + node.prim_count {
                if !keep(self.labels[id as usize]) {
                    continue;
                }
                let t = &self.tris[id as usize];
                let q = geom::closest_point_on_triangle(pa, t.v0, t.v1, t.v2);
                let d2 = (q - pa).length_squared();
                if d2 < best_d2 {
                    best_d2 = d2;
                    best = Some((q, self.labels[id as usize]));
                    let r = Vec3A::splat(d2.sqrt());
                    query = Aabb::new(pa - r, pa + r);
                }
            }
            true
        });
        best.map(|(q, label)| SurfacePoint {
            point: q.into(),
            distance: best_d2.sqrt(),
            label,
        })
    }

    /// What a sphere touches: the closest surface overlapping it, if any.
    #[inline]
    pub fn sphere_contact(&self, center: Vec3, radius: f32) -> Option<SurfacePoint> {
        self.closest_point(center, radius)
    }
}

/// The obvhs ray for `cast_ray`'s BVH path, with t in (0, `tmax`).
#[inline(always)]
fn bvh_ray(origin: Vec3, dir: Vec3, tmax: f32) -> Ray {
    let mut ray = Ray::new(origin.into(), dir.into(), 0.0, tmax);
    // obvhs clamps 1/d to ±1/ε for |d| ≤ ε, which treats an axis-parallel ray as slightly
    // tilted: a vertical ray from y = 100 m is culled by every box whose side it passes
    // within ~10 µm of, and one exactly on the side shared by two leaves is culled by
    // both. With ±f32::MAX (never NaN: 0·MAX = 0) a ray on a shared side enters exactly
    // the box it moves into.
    ray.inv_direction = Vec3A::from(dir).recip();
    ray.inv_direction = Vec3A::select(
        ray.inv_direction.is_finite_mask(),
        ray.inv_direction,
        Vec3A::splat(f32::MAX).copysign(Vec3A::from(dir)),
    );
    ray
}

/// A ray prepared for the watertight ray–triangle test of Woop, Benthin and Wald (JCGT 2013):
/// the ray is sheared onto +Z so each edge test is a 2-D cross product computed identically for
/// the two triangles sharing the edge. A ray through a shared edge or vertex of a tessellated
/// surface therefore hits at least one of them (Möller–Trumbore can miss both and leak through).
struct RayShear {
    origin: Vec3A,
    dir: Vec3A,
    /// Permuted axes: kz is the largest direction component.
    k: [usize; 3],
    /// Shear of the ray's x and y onto its z axis.
    s: [f32; 2],
}

impl RayShear {
    #[inline(always)]
    fn new(origin: Vec3A, dir: Vec3A) -> RayShear {
        let a = dir.abs();
        let kz = if a.x > a.y {
            if a.x > a.z { 0 } else { 2 }
        } else if a.y > a.z {
            1
        } else {
            2
        };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        // Keep the winding: swap when looking down the negative axis.
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        RayShear {
            origin,
            dir,
            k: [kx, ky, kz],
            s: [dir[kx] / dir[kz], dir[ky] / dir[kz]],
        }
    }

    /// Distance to the triangle if hit within (tmin, tmax); `f32::INFINITY` otherwise.
    #[inline(always)]
    fn intersect(&self, v0: Vec3A, v1: Vec3A, v2: Vec3A, tmin: f32, tmax: f32) -> f32 {
        let [kx, ky, kz] = self.k;
        let [sx, sy] = self.s;
        let (a, b, c) = (v0 - self.origin, v1 - self.origin, v2 - self.origin);
        let (ax, ay) = (a[kx] - sx * a[kz], a[ky] - sy * a[kz]);
        let (bx, by) = (b[kx] - sx * b[kz], b[ky] - sy * b[kz]);
        let (cx, cy) = (c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
        let mut u = cx * by - cy * bx;
        let mut v = ax * cy - ay * cx;
        let mut w = bx * ay - by * ax;
        if u == 0.0 || v == 0.0 || w == 0.0 {
            // On an edge in f32: decide in f64, as the paper does.
            let (ax, ay, bx, by, cx, cy) = (
                ax as f64, ay as f64, bx as f64, by as f64, cx as f64, cy as f64,
            );
            u = (cx * by - cy * bx) as f32;
            v = (ax * cy - ay * cx) as f32;
            w = (bx * ay - by * ax) as f32;
        }
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return f32::INFINITY;
        }
        if u + v + w == 0.0 {
            return f32::INFINITY;
        }
        // Distance from the plane equation: for rays from far away (the vertical rays start at
        // y = 100 m) this keeps the hit within an ulp of the plane, where the barycentric form
        // (Σ u·z / det) loses about three ulps of the ray length.
        let n = (v1 - v0).cross(v2 - v0);
        let t = n.dot(a) / n.dot(self.dir);
        if t > tmin && t < tmax {
            t
        } else {
            f32::INFINITY
        }
    }
}

fn validate_mesh(source: &str, m: &Mesh) -> Result<(), SceneError> {
    if m.label == Label::Null {
        return Err(SceneError::NullLabel {
            file: source.to_string(),
            mesh: m.name.clone(),
        });
    }
    if m.positions.is_empty() || m.triangles.is_empty() {
        return Err(SceneError::EmptyMesh {
            file: source.to_string(),
            mesh: m.name.clone(),
        });
    }
    if let Some(index) = m.positions.iter().position(|p| !p.is_finite()) {
        return Err(SceneError::NonFiniteVertex {
            file: source.to_string(),
            mesh: m.name.clone(),
            index,
        });
    }
    let n = m.positions.len() as u32;
    if let Some(index) = m.triangles.iter().position(|t| t.iter().any(|&i| i >= n)) {
        return Err(SceneError::IndexOutOfRange {
            file: source.to_string(),
            mesh: m.name.clone(),
            triangle: index,
            vertices: m.positions.len(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests;
