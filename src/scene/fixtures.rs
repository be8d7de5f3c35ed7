//! Fixture scenes for benchmarks, tests and examples: a chair and a desk, tessellated to a
//! chosen triangle count so the BVH has realistic work to do.
//!
//! Layout (metres, Y up, the character at the origin faces +Z):
//! - chair (label `chair`): seat 0.44 × 0.42 m, top at y = 0.45, centred at (0, 0.2); four
//!   cylindrical legs; a backrest 0.45–0.95 m high on the seat's back edge (−Z side).
//! - desk (label `desk`): top 1.2 × 0.6 m, y ∈ [0.72, 0.75], z ∈ [0.6, 1.2]; four cylindrical legs.
//!
//! Every part is tessellated to the same edge length, found by bisection so that the total
//! triangle count is close to the target (within a few per cent above ~2k triangles).

use super::{Label, Mesh};
use glam::{Vec3, vec3};
use std::f32::consts::TAU;

/// Height of the chair's seat top, metres.
pub const CHAIR_SEAT_HEIGHT: f32 = 0.45;
/// Centre of the chair's seat on the ground plane (x, z).
pub const CHAIR_SEAT_CENTER: (f32, f32) = (0.0, 0.2);
/// Height of the desk's top surface, metres.
pub const DESK_HEIGHT: f32 = 0.75;
/// Character roots (x, z, yaw) the benchmarks sense from, so timings do not rest on one ray
/// pattern: seated on the chair facing the desk; standing right of the desk facing it (−X);
/// behind-left of the chair, walking toward it at an angle.
pub const BENCH_ROOTS: [(f32, f32, f32); 3] = [
    (0.0, 0.2, 0.0),
    (0.9, 0.9, -std::f32::consts::FRAC_PI_2),
    (-0.5, -0.6, 0.6),
];

/// One part of a piece of furniture.
#[derive(Clone, Copy)]
enum Part {
    /// Axis-aligned box between two corners.
    Box { min: Vec3, max: Vec3 },
    /// Vertical cylinder standing on `base` (its bottom centre).
    Leg {
        base: Vec3,
        radius: f32,
        height: f32,
    },
}

const SEAT_MIN: Vec3 = vec3(-0.22, 0.40, -0.01);
const SEAT_MAX: Vec3 = vec3(0.22, CHAIR_SEAT_HEIGHT, 0.41);
const DESK_MIN: Vec3 = vec3(-0.6, 0.72, 0.6);
const DESK_MAX: Vec3 = vec3(0.6, DESK_HEIGHT, 1.2);

fn chair_parts() -> Vec<Part> {
    let mut parts = vec![
        Part::Box {
            min: SEAT_MIN,
            max: SEAT_MAX,
        },
        // Backrest on the seat's back edge.
        Part::Box {
            min: vec3(SEAT_MIN.x, SEAT_MAX.y, SEAT_MIN.z),
            max: vec3(SEAT_MAX.x, 0.95, SEAT_MIN.z + 0.03),
        },
    ];
    for (x, z) in [(-0.19, 0.02), (0.19, 0.02), (-0.19, 0.38), (0.19, 0.38)] {
        parts.push(Part::Leg {
            base: vec3(x, 0.0, z),
            radius: 0.02,
            height: SEAT_MIN.y,
        });
    }
    parts
}

fn desk_parts() -> Vec<Part> {
    let mut parts = vec![Part::Box {
        min: DESK_MIN,
        max: DESK_MAX,
    }];
    for (x, z) in [(-0.56, 0.64), (0.56, 0.64), (-0.56, 1.16), (0.56, 1.16)] {
        parts.push(Part::Leg {
            base: vec3(x, 0.0, z),
            radius: 0.025,
            height: DESK_MIN.y,
        });
    }
    parts
}

/// Subdivisions of a length `len` at edge length `h` (at least one).
fn divisions(len: f32, h: f32) -> u32 {
    ((len / h).ceil() as u32).max(1)
}

/// (segments around, stacks up) of a leg at edge length `h`.
fn leg_divisions(radius: f32, height: f32, h: f32) -> (u32, u32) {
    (divisions(TAU * radius, h).max(8), divisions(height, h))
}

fn part_triangles(p: &Part, h: f32) -> usize {
    match *p {
        Part::Box { min, max } => {
            let d = max - min;
            let (nx, ny, nz) = (divisions(d.x, h), divisions(d.y, h), divisions(d.z, h));
            4 * (nx * ny + ny * nz + nx * nz) as usize
        }
        Part::Leg { radius, height, .. } => {
            let (s, k) = leg_divisions(radius, height, h);
            // Side quads plus two fans for the caps.
            (2 * s * k + 2 * s) as usize
        }
    }
}

fn push_part(m: &mut Mesh, p: &Part, h: f32) {
    match *p {
        Part::Box { min, max } => push_grid_box(m, min, max, h),
        Part::Leg {
            base,
            radius,
            height,
        } => push_leg(m, base, radius, height, h),
    }
}

/// A box whose faces are grids of quads no longer than `h` on a side, faces outward.
fn push_grid_box(m: &mut Mesh, min: Vec3, max: Vec3, h: f32) {
    let d = max - min;
    let n = [divisions(d.x, h), divisions(d.y, h), divisions(d.z, h)];
    // For each axis, the two faces perpendicular to it; (u, v) span the face so that u × v
    // points along +axis.
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for side in [0.0f32, 1.0] {
            let base = m.positions.len() as u32;
            let (nu, nv) = (n[u], n[v]);
            for j in 0..=nv {
                for i in 0..=nu {
                    let mut p = Vec3::ZERO;
                    p[axis] = min[axis] + side * d[axis];
                    p[u] = min[u] + d[u] * i as f32 / nu as f32;
                    p[v] = min[v] + d[v] * j as f32 / nv as f32;
                    m.positions.push(p);
                }
            }
            let idx = |i: u32, j: u32| base + j * (nu + 1) + i;
            for j in 0..nv {
                for i in 0..nu {
                    let (a, b, c, e) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
                    if side > 0.5 {
                        m.triangles.push([a, b, c]);
                        m.triangles.push([a, c, e]);
                    } else {
                        m.triangles.push([a, c, b]);
                        m.triangles.push([a, e, c]);
                    }
                }
            }
        }
    }
}

/// A closed vertical cylinder: `s` segments around, `k` stacks, fan caps.
fn push_leg(m: &mut Mesh, base: Vec3, radius: f32, height: f32, h: f32) {
    let (s, k) = leg_divisions(radius, height, h);
    let first = m.positions.len() as u32;
    for j in 0..=k {
        let y = base.y + height * j as f32 / k as f32;
        for i in 0..s {
            let (sin, cos) = (TAU * i as f32 / s as f32).sin_cos();
            m.positions
                .push(vec3(base.x + radius * cos, y, base.z + radius * sin));
        }
    }
    let ring = |j: u32, i: u32| first + j * s + i % s;
    for j in 0..k {
        for i in 0..s {
            let (a, b, c, d) = (
                ring(j, i),
                ring(j, i + 1),
                ring(j + 1, i + 1),
                ring(j + 1, i),
            );
            m.triangles.push([a, c, b]);
            m.triangles.push([a, d, c]);
        }
    }
    let bottom = m.positions.len() as u32;
    m.positions.push(base);
    m.positions.push(base + Vec3::Y * height);
    let top = bottom + 1;
    for i in 0..s {
        m.triangles.push([bottom, ring(0, i), ring(0, i + 1)]);
        m.triangles.push([top, ring(k, i + 1), ring(k, i)]);
    }
}

fn total_triangles(parts: &[Part], h: f32) -> usize {
    parts.iter().map(|p| part_triangles(p, h)).sum()
}

/// A chair (label `chair`) and a desk (label `desk`) in front of the origin, tessellated so the
/// total triangle count is close to `target_triangles` (never fewer than the coarsest version,
/// about 300 triangles). Meshes: `[chair, desk]`.
pub fn chair_desk(target_triangles: usize) -> Vec<Mesh> {
    let chair = chair_parts();
    let desk = desk_parts();
    let all: Vec<Part> = chair.iter().chain(&desk).copied().collect();
    // Count falls as the edge length grows: bisect on h in log space.
    let (mut lo, mut hi) = (1e-4f32, 2.0f32);
    for _ in 0..60 {
        let mid = (lo * hi).sqrt();
        if total_triangles(&all, mid) > target_triangles {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Take whichever side of the boundary is closer to the target.
    let h = if total_triangles(&all, lo).abs_diff(target_triangles)
        < total_triangles(&all, hi).abs_diff(target_triangles)
    {
        lo
    } else {
        hi
    };
    let build = |name: &str, label: Label, parts: &[Part]| {
        let mut m = Mesh::new(name, label);
        for p in parts {
            push_part(&mut m, p, h);
        }
        m
    };
    vec![
        build("chair", Label::Chair, &chair),
        build("desk", Label::Desk, &desk),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Scene, SceneLimits};

    fn triangles(meshes: &[Mesh]) -> usize {
        meshes.iter().map(|m| m.triangles.len()).sum()
    }

    #[test]
    fn triangle_count_near_target() {
        for target in [3_000, 30_000, 300_000] {
            let n = triangles(&chair_desk(target));
            let err = n.abs_diff(target) as f32 / target as f32;
            assert!(err < 0.10, "target {target}: got {n}");
        }
    }

    #[test]
    fn seat_and_desk_tops_are_where_documented() {
        let meshes = chair_desk(30_000);
        assert_eq!(meshes[0].label, Label::Chair);
        assert_eq!(meshes[1].label, Label::Desk);
        let scene = Scene::build("fixture", meshes, &SceneLimits::default()).unwrap();
        assert_eq!(scene.stats().degenerate_skipped, 0);
        let (x, z) = CHAIR_SEAT_CENTER;
        let hit = scene.cast_ray(vec3(x, 10.0, z), Vec3::NEG_Y).unwrap();
        assert_eq!(hit.label, Label::Chair);
        assert!((hit.point.y - CHAIR_SEAT_HEIGHT).abs() < 1e-4, "{hit:?}");
        let hit = scene.cast_ray(vec3(0.0, 10.0, 0.9), Vec3::NEG_Y).unwrap();
        assert_eq!(hit.label, Label::Desk);
        assert!((hit.point.y - DESK_HEIGHT).abs() < 1e-4, "{hit:?}");
        // Between chair and desk: the floor.
        let hit = scene.cast_ray(vec3(0.0, 10.0, 0.5), Vec3::NEG_Y).unwrap();
        assert_eq!(hit.label, Label::Ground);
    }

    #[test]
    fn meshes_are_closed_and_face_outward() {
        // Signed volume (divergence theorem) equals the parts' volume only if every face is
        // present and wound counter-clockwise seen from outside.
        let volume = |m: &Mesh| {
            m.triangles
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| m.positions[i as usize]);
                    a.dot(b.cross(c)) / 6.0
                })
                .sum::<f32>()
        };
        let expect = |parts: &[Part]| {
            parts
                .iter()
                .map(|p| match *p {
                    Part::Box { min, max } => (max - min).x * (max - min).y * (max - min).z,
                    Part::Leg { radius, height, .. } => {
                        std::f32::consts::PI * radius * radius * height
                    }
                })
                .sum::<f32>()
        };
        let meshes = chair_desk(20_000);
        for (m, parts) in meshes.iter().zip([chair_parts(), desk_parts()]) {
            let (v, e) = (volume(m), expect(&parts));
            // Legs are polygons, slightly smaller than their cylinders.
            assert!((v - e).abs() < 0.02 * e, "{}: {v} vs {e}", m.name);
        }
    }

    #[test]
    fn rays_along_shared_edges_do_not_leak() {
        // x = 0 is a grid line of every tessellated top face (the fixture is symmetric). A ray
        // straight down on (or a hair off) that line must hit the seat, not the floor below it;
        // the first case is InterFaceRays vertical ray 70 from BENCH_ROOTS[0].
        let scene = Scene::build("f", chair_desk(30_000), &SceneLimits::default()).unwrap();
        let mut cases = vec![(-1.248_896_9e-8, 0.057_142_854)];
        for k in 0..=400 {
            // In front of the backrest (the seat's first 3 cm carry it).
            let (z0, z1) = (SEAT_MIN.z + 0.031, SEAT_MAX.z - 1e-3);
            let z = z0 + (z1 - z0) * k as f32 / 400.0;
            cases.extend([(-1e-8, z), (0.0, z), (1e-8, z)]);
        }
        for (x, z) in cases {
            let hit = scene.cast_ray(vec3(x, 100.0, z), Vec3::NEG_Y).unwrap();
            assert_eq!(hit.label, Label::Chair, "({x}, {z}): {hit:?}");
            assert!((hit.point.y - CHAIR_SEAT_HEIGHT).abs() < 1e-5, "{hit:?}");
        }
    }
}
