//! A uniform grid over the scene's XZ extent for rays cast straight down (direction (±0, y, ±0)
//! with y < 0; a yaw rotation of (0, −1, 0) gives y = −1 or −0.99999994), such as the 140
//! vertical InterFaceRays: the ray's column is one cell, whose triangles are tested highest
//! first until the best hit lies above everything left.
//!
//! Exactness: a cell lists every triangle whose XZ bounding box, widened by `margin` (a few ulps
//! of the scene's coordinates), overlaps it, so every triangle the watertight test could accept
//! for a ray in that column is listed (for a vertical ray the test is an exact-sign 2-D test on
//! `v − origin` in XZ, which cannot accept a point further than a few ulps outside the
//! triangle). Cell indices come from one monotone function of the coordinate, so a ray on a cell
//! border lands in a cell that lists every triangle touching that border. Triangles are sorted
//! by a conservative top (max Y plus the worst rounding of the plane-equation distance); the
//! search stops only when the best hit is above that top by more than the rounding of the ray's
//! own start height. Exactly vertical triangles (normal Y exactly 0 in f32) are left out: the
//! test's distance is ±∞ or NaN for them, never a hit.
//!
//! Same answer as the BVH: a hit also needs the ray to enter the triangle's BVH leaf box by the
//! BVH's own slab test (`Aabb::intersect_ray`, checked only for hits that would improve the
//! best). With a zero direction component that test is half-open, so a ray exactly on the face
//! of a leaf box that it moves away from (say x = max.x with dir.x = +0) skips the leaf even
//! where the triangle test alone would report a hit on the outer edge of a mesh; the grid skips
//! it too. (The fixture's root0 vertical ray 6, at z = 1.2 exactly on the desk's back edge,
//! reports the ground on both paths, as Embree does.)
//!
//! Memory: 4 bytes per cell, 8 bytes per (cell, triangle) reference and 4 bytes per scene
//! triangle (its BVH leaf). The resolution aims at `TRIS_PER_CELL` listed triangles per cell
//! (cells about one tessellation quad wide: ~6.7 references per triangle on the fixture) and is
//! coarsened until there are at most `MAX_REFS_PER_TRI` references per listed triangle, so the
//! grid stays within 4 · (tris / TRIS_PER_CELL + nx + nz + 1) + 8 · MAX_REFS_PER_TRI · tris +
//! 4 · tris bytes: ≤ 72 bytes per triangle (the triangles themselves take 48). Measured on
//! `chair_desk(30_000)`: 17 423 cells, 116 252 references for the 17 284 non-vertical of 29 948
//! triangles, 1.12 MB; built in about 3 ms (33 ms for 300k) by the first straight-down ray.

use super::{RayShear, bvh_ray};
use glam::{Vec3, Vec3A};
use obvhs::{
    bvh2::{Bvh2, node::Bvh2Node},
    triangle::Triangle,
};

/// Target number of listed triangles per cell when choosing the resolution (measured on the
/// fixture: 0.5 and 1 equally fast, 2 and 4 slower).
const TRIS_PER_CELL: f32 = 1.0;
/// Upper bound on references per listed triangle; the grid is coarsened until it holds.
const MAX_REFS_PER_TRI: usize = 8;
/// Largest cell count per axis.
const MAX_CELLS_PER_AXIS: usize = 4096;
/// Safety factor on the rounding bounds (margins and early-stop slack).
const ROUNDING_SAFETY: f32 = 32.0 * f32::EPSILON;

/// One triangle listed in a cell.
#[derive(Clone, Copy, Debug)]
struct CellRef {
    /// Conservative top: no computed hit distance on this triangle from a ray starting at
    /// height y is below `y − top` (up to the rounding of y itself).
    top: f32,
    /// Index into the scene's triangles.
    tri: u32,
}

/// Triangles by XZ column, highest first. See the module documentation.
#[derive(Debug)]
pub(super) struct ColumnGrid {
    /// XZ corner of cell (0, 0) and the far corner, margins included.
    lo: [f32; 2],
    hi: [f32; 2],
    /// Cells per metre on each axis.
    scale: [f32; 2],
    /// Cells on each axis (0 when no triangle is listed).
    n: [usize; 2],
    /// Cell c = iz · n[0] + ix lists `refs[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    refs: Vec<CellRef>,
    /// BVH leaf node of each triangle.
    leaf_of: Vec<u32>,
}

impl ColumnGrid {
    /// A grid listing nothing; every ray misses it.
    fn empty() -> ColumnGrid {
        ColumnGrid {
            lo: [f32::INFINITY; 2],
            hi: [f32::NEG_INFINITY; 2],
            scale: [0.0; 2],
            n: [0; 2],
            start: Vec::new(),
            refs: Vec::new(),
            leaf_of: Vec::new(),
        }
    }

    /// Build over the scene's triangles in BVH leaf order (indices refer to `tris`).
    pub(super) fn build(tris: &[Triangle], bvh: &Bvh2) -> ColumnGrid {
        // Listed triangles: all but those that are exactly vertical in f32.
        let mut listed: Vec<(u32, f32)> = Vec::new();
        let (mut lo, mut hi) = (Vec3A::splat(f32::INFINITY), Vec3A::splat(f32::NEG_INFINITY));
        for (i, t) in tris.iter().enumerate() {
            let n = (t.v1 - t.v0).cross(t.v2 - t.v0);
            if n.y == 0.0 {
                continue;
            }
            lo = lo.min(t.v0.min(t.v1).min(t.v2));
            hi = hi.max(t.v0.max(t.v1).max(t.v2));
            listed.push((i as u32, 0.0));
        }
        if listed.is_empty() {
            return ColumnGrid::empty();
        }
        let extent = hi - lo;
        let reach = lo.abs().max(hi.abs()) + extent;
        let margin = ROUNDING_SAFETY * reach.x.max(reach.z);
        for (i, top) in &mut listed {
            *top = conservative_top(&tris[*i as usize], margin);
        }
        let glo = [lo.x - margin, lo.z - margin];
        let ghi = [hi.x + margin, hi.z + margin];
        let size = [ghi[0] - glo[0], ghi[1] - glo[1]];

        // Resolution: cells of equal side, about TRIS_PER_CELL references each when triangles
        // are about one cell large; coarsened while triangles spanning many cells blow up the
        // reference count.
        let target_cells = (listed.len() as f32 / TRIS_PER_CELL).max(1.0);
        let mut side = (size[0] * size[1] / target_cells)
            .sqrt()
            .max(size[0].max(size[1]) / MAX_CELLS_PER_AXIS as f32);
        loop {
            let n = [
                ((size[0] / side).ceil() as usize).clamp(1, MAX_CELLS_PER_AXIS),
                ((size[1] / side).ceil() as usize).clamp(1, MAX_CELLS_PER_AXIS),
            ];
            let scale = [n[0] as f32 / size[0], n[1] as f32 / size[1]];
            let mut grid = ColumnGrid {
                lo: glo,
                hi: ghi,
                scale,
                n,
                start: Vec::new(),
                refs: Vec::new(),
                leaf_of: Vec::new(),
            };
            let total: usize = listed
                .iter()
                .map(|&(i, _)| {
                    let [x0, x1, z0, z1] = grid.cell_range(&tris[i as usize], margin);
                    (x1 - x0 + 1) * (z1 - z0 + 1)
                })
                .sum();
            if total > MAX_REFS_PER_TRI * listed.len() && n != [1, 1] {
                side *= 2.0;
                continue;
            }
            grid.fill(tris, &listed, margin, total);
            grid.leaf_of = vec![0; tris.len()];
            for (k, node) in bvh.nodes.iter().enumerate() {
                for i in node.first_index..node.first_index + node.prim_count {
                    grid.leaf_of[i as usize] = k as u32;
                }
            }
            return grid;
        }
    }

    /// Inclusive cell ranges [x0, x1, z0, z1] of a triangle's widened XZ box.
    fn cell_range(&self, t: &Triangle, margin: f32) -> [usize; 4] {
        let lo = t.v0.min(t.v1).min(t.v2);
        let hi = t.v0.max(t.v1).max(t.v2);
        [
            self.cell(0, lo.x - margin),
            self.cell(0, hi.x + margin),
            self.cell(1, lo.z - margin),
            self.cell(1, hi.z + margin),
        ]
    }

    /// Cell index on `axis` (0: x, 1: z) of coordinate `v`: monotone in `v`, clamped.
    #[inline(always)]
    fn cell(&self, axis: usize, v: f32) -> usize {
        // `as usize` saturates (negative and NaN to 0): monotone.
        (((v - self.lo[axis]) * self.scale[axis]) as usize).min(self.n[axis] - 1)
    }

    fn fill(&mut self, tris: &[Triangle], listed: &[(u32, f32)], margin: f32, total: usize) {
        let cells = self.n[0] * self.n[1];
        let mut count = vec![0u32; cells + 1];
        for &(i, _) in listed {
            let [x0, x1, z0, z1] = self.cell_range(&tris[i as usize], margin);
            for z in z0..=z1 {
                for x in x0..=x1 {
                    count[z * self.n[0] + x + 1] += 1;
                }
            }
        }
        for c in 0..cells {
            count[c + 1] += count[c];
        }
        let mut next = count.clone();
        self.refs = vec![CellRef { top: 0.0, tri: 0 }; total];
        for &(i, top) in listed {
            let [x0, x1, z0, z1] = self.cell_range(&tris[i as usize], margin);
            for z in z0..=z1 {
                for x in x0..=x1 {
                    let slot = &mut next[z * self.n[0] + x];
                    self.refs[*slot as usize] = CellRef { top, tri: i };
                    *slot += 1;
                }
            }
        }
        for c in 0..cells {
            self.refs[count[c] as usize..count[c + 1] as usize]
                .sort_unstable_by(|a, b| b.top.total_cmp(&a.top).then(a.tri.cmp(&b.tri)));
        }
        self.start = count;
    }

    /// Nearest hit of the ray `origin + t·dir`, `dir` = (±0, y < 0, ±0), with t in (0, `tmax`): the
    /// distance and the triangle's index. Same triangle test, leaf-box test and tie rule (first
    /// strictly nearer) as the BVH traversal over `nodes`.
    #[inline]
    pub(super) fn drop_ray(
        &self,
        tris: &[Triangle],
        nodes: &[Bvh2Node],
        origin: Vec3,
        dir: Vec3,
        tmax: f32,
    ) -> Option<(f32, u32)> {
        let (x, z) = (origin.x, origin.z);
        // Also false for NaN.
        if !(x >= self.lo[0] && x <= self.hi[0] && z >= self.lo[1] && z <= self.hi[1]) {
            return None;
        }
        let c = self.cell(1, z) * self.n[0] + self.cell(0, x);
        let refs = &self.refs[self.start[c] as usize..self.start[c + 1] as usize];
        // The signs of dir's zeros matter: they decide which faces of a leaf box are open.
        let shear = RayShear::new(origin.into(), dir.into());
        let ray = bvh_ray(origin, dir, tmax);
        let y = origin.y;
        let y_slack = ROUNDING_SAFETY * y.abs();
        // Heights below the start are distances times `down`.
        let down = -dir.y * (1.0 + ROUNDING_SAFETY);
        let mut best = tmax;
        let mut hit = None;
        for r in refs {
            // Every triangle from here on is below `r.top`: its hits are no nearer than this.
            if best * down < (y - r.top) - y_slack - ROUNDING_SAFETY * r.top.abs() {
                break;
            }
            let t = &tris[r.tri as usize];
            let d = shear.intersect(t.v0, t.v1, t.v2, 0.0, best);
            if d < best
                && nodes[self.leaf_of[r.tri as usize] as usize]
                    .aabb()
                    .intersect_ray(&ray)
                    < tmax
            {
                best = d;
                hit = Some((d, r.tri));
            }
        }
        hit
    }

    /// (cells, references, heap bytes).
    #[cfg(test)]
    pub(super) fn footprint(&self) -> (usize, usize, usize) {
        (
            self.n[0] * self.n[1],
            self.refs.len(),
            (self.start.capacity() + self.leaf_of.capacity()) * 4
                + self.refs.capacity() * std::mem::size_of::<CellRef>(),
        )
    }
}

/// Max Y of the triangle raised by the worst rounding of `RayShear::intersect`'s plane-equation
/// distance for a straight-down ray through its (widened) XZ box; +∞ when that bound is not
/// usable (near-vertical slivers), which sorts the triangle first and never stops before it.
fn conservative_top(t: &Triangle, margin: f32) -> f32 {
    let (e1, e2) = (t.v1 - t.v0, t.v2 - t.v0);
    let n = e1.cross(e2);
    let top = t.v0.y.max(t.v1.y).max(t.v2.y);
    let lo = t.v0.min(t.v1).min(t.v2);
    let hi = t.v0.max(t.v1).max(t.v2);
    let size = (hi - lo).max_element() + margin;
    // cos of the tilt, and how much the computed normal may turn (relative to ε).
    let cos = n.y.abs() / n.length();
    let sliver = e1.length() * e2.length() / n.length();
    let slack = ROUNDING_SAFETY * (size * (1.0 + sliver) / (cos * cos) + top.abs()) + margin / cos;
    if cos < 1e-3 || !slack.is_finite() {
        f32::INFINITY
    } else {
        top + slack
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Label, Mesh, RayHit, Scene, SceneLimits, fixtures};
    use super::*;
    use glam::vec3;
    use proptest::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// Brute force over all triangles with the same triangle and leaf-box tests: nearest distance below the ground's
    /// (or ∞) and the labels reaching it.
    fn brute_force(scene: &Scene, origin: Vec3, dir: Vec3) -> (f32, Vec<Label>) {
        let (ground, label) = Scene::ground_t(origin, dir);
        let shear = RayShear::new(origin.into(), dir.into());
        let ray = bvh_ray(origin, dir, ground);
        let mut best = (ground, vec![label]);
        for leaf in scene.bvh.nodes.iter().filter(|n| n.prim_count > 0) {
            if leaf.aabb().intersect_ray(&ray) >= ground {
                continue;
            }
            let range = leaf.first_index as usize..(leaf.first_index + leaf.prim_count) as usize;
            for (t, &l) in scene.tris[range.clone()].iter().zip(&scene.labels[range]) {
                let d = shear.intersect(t.v0, t.v1, t.v2, 0.0, ground);
                if d < best.0 {
                    best = (d, vec![l]);
                } else if d == best.0 && d < ground && !best.1.contains(&l) {
                    best.1.push(l);
                }
            }
        }
        best
    }

    /// The column grid, the BVH and brute force agree on the ray straight down from `origin`,
    /// along (0, −1, 0) and along the slightly short (0, −0.99999994, −0) that a yaw rotation
    /// of (0, −1, 0) can give.
    fn check(scene: &Scene, origin: Vec3) -> Result<(), String> {
        check_dir(scene, origin, Vec3::NEG_Y)?;
        check_dir(scene, origin, vec3(0.0, -0.999_999_94, -0.0))
    }

    /// Rays where the BVH path's box test (not the triangle test) dropped the grid's hit.
    static BVH_CULLED: AtomicUsize = AtomicUsize::new(0);

    fn check_dir(scene: &Scene, origin: Vec3, dir: Vec3) -> Result<(), String> {
        let grid = scene.cast_ray(origin, dir);
        let bvh = scene.cast_ray_bvh(origin, dir);
        let (t, labels) = brute_force(scene, origin, dir);
        let grid_t = grid.map_or(f32::INFINITY, |h: RayHit| h.t);
        if grid_t.to_bits() != t.to_bits() && !(grid_t.is_infinite() && t.is_infinite()) {
            return Err(format!(
                "{origin:?} {dir:?}: grid {grid:?}, brute force t = {t} {labels:?}"
            ));
        }
        if let Some(h) = grid
            && !labels.contains(&h.label)
        {
            return Err(format!("{origin:?}: grid {h:?}, brute force {labels:?}"));
        }
        if grid == bvh || (labels.len() > 1 && grid.map(|h| h.t) == bvh.map(|h| h.t)) {
            return Ok(());
        }
        // The BVH may miss the exact nearest hit only where its own box test skips the leaf
        // holding that triangle: a ray exactly on the face of a leaf box it moves away from
        // (obvhs slabs are half-open for a zero direction component), or a leaf box entered at
        // or beyond the BVH's hit (a coplanar neighbour's distance an ulp larger).
        let ground = Scene::ground_t(origin, dir).0;
        let bvh_t = bvh.map_or(f32::INFINITY, |h| h.t);
        let (_, i) = scene
            .columns()
            .drop_ray(&scene.tris, &scene.bvh.nodes, origin, dir, ground)
            .expect("grid hit a triangle");
        if bvh_t > grid_t && bvh_culls(scene, i, origin, dir, bvh_t.min(ground)) {
            BVH_CULLED.fetch_add(1, Ordering::Relaxed);
            return Ok(());
        }
        Err(format!("{origin:?} {dir:?}: grid {grid:?}, bvh {bvh:?}"))
    }

    /// Whether the BVH's box test skips triangle `i` (its leaf or an ancestor) for this ray once
    /// the best distance is `tmax`.
    fn bvh_culls(scene: &Scene, i: u32, origin: Vec3, dir: Vec3, tmax: f32) -> bool {
        let nodes = &scene.bvh.nodes;
        let mut parent = vec![usize::MAX; nodes.len()];
        for (k, n) in nodes.iter().enumerate() {
            if n.prim_count == 0 {
                parent[n.first_index as usize] = k;
                parent[n.first_index as usize + 1] = k;
            }
        }
        let ray = super::super::bvh_ray(origin, dir, tmax);
        let mut k = nodes
            .iter()
            .position(|n| {
                n.prim_count > 0 && (n.first_index..n.first_index + n.prim_count).contains(&i)
            })
            .expect("every triangle is in a leaf");
        loop {
            if nodes[k].aabb().intersect_ray(&ray) >= tmax {
                return true;
            }
            if parent[k] == usize::MAX {
                return false;
            }
            k = parent[k];
        }
    }

    /// x (or z) values where rays are most likely to go wrong: every vertex coordinate, every
    /// cell border, and their f32 neighbours.
    fn awkward(scene: &Scene, axis: usize) -> Vec<f32> {
        let g = scene.columns();
        let mut v: Vec<f32> = scene
            .tris
            .iter()
            .flat_map(|t| [t.v0, t.v1, t.v2])
            .map(|p| if axis == 0 { p.x } else { p.z })
            .collect();
        if g.n[axis] > 0 {
            v.extend((0..=g.n[axis]).map(|k| g.lo[axis] + k as f32 / g.scale[axis]));
            v.extend([g.lo[axis], g.hi[axis]]);
        }
        v.sort_by(f32::total_cmp);
        v.dedup();
        v.into_iter()
            .flat_map(|x| [x.next_down(), x, x.next_up()])
            .collect()
    }

    #[test]
    fn fixture_grid_matches_bvh_on_edges_borders_and_interfacerays() {
        let scene =
            Scene::build("f", fixtures::chair_desk(30_000), &SceneLimits::default()).unwrap();
        let (lo, hi) = scene.bounds().unwrap();
        let xs = awkward(&scene, 0);
        let zs = awkward(&scene, 1);
        let mut errors = Vec::new();
        let mut push = |o: Vec3| {
            if let Err(e) = check(&scene, o) {
                errors.push(e);
            }
        };
        // Every awkward x across a few z lines through the seat and the desk, and vice versa.
        for &z in &[0.0f32, 0.057_142_854, 0.2, 0.9, 1.0, 0.41, 0.6] {
            for &x in xs.iter().step_by(7) {
                push(vec3(x, 100.0, z));
            }
        }
        for &x in &[-1.248_896_9e-8f32, 0.0, 0.1, -0.19, 0.56, 0.6] {
            for &z in zs.iter().step_by(7) {
                push(vec3(x, 100.0, z));
            }
        }
        // A regular lattice over the bounds and beyond, from several heights (one inside
        // the desk top, one below the seat, one below the ground).
        for (i, y) in [100.0f32, 0.74, 0.3, -1.0].into_iter().enumerate() {
            let steps = if i == 0 { 120 } else { 40 };
            for a in 0..=steps {
                for b in 0..=steps {
                    let x = lo.x - 0.1 + (hi.x - lo.x + 0.2) * a as f32 / steps as f32;
                    let z = lo.z - 0.1 + (hi.z - lo.z + 0.2) * b as f32 / steps as f32;
                    push(vec3(x, y, z));
                }
            }
        }
        // The vertical InterFaceRays from a ring of roots (world-space origins built as
        // `InterFaceRays::sense_into` builds them).
        use crate::sensing::rays::{LOCAL_RAYS, VERTICAL_RAYS};
        use crate::sensing::root::Root;
        for k in 0..200 {
            let yaw = k as f32 * 0.37;
            let root = Root::new(
                -0.8 + 1.6 * (k % 20) as f32 / 19.0,
                -0.4 + 0.08 * (k / 20) as f32 * 2.0,
                yaw,
            );
            for ray in &LOCAL_RAYS[..VERTICAL_RAYS] {
                let dir = root.rotation() * ray.dir;
                assert!(
                    dir.x == 0.0 && dir.z == 0.0 && dir.y < 0.0,
                    "{dir:?} would take the BVH path"
                );
                let origin = root.position + root.rotation() * ray.origin;
                if let Err(e) = check_dir(&scene, origin, dir) {
                    errors.push(e);
                }
            }
        }
        eprintln!(
            "BVH box test dropped the exact hit on {} rays",
            BVH_CULLED.load(Ordering::Relaxed)
        );
        assert!(
            errors.is_empty(),
            "{} mismatches, first: {:?}",
            errors.len(),
            &errors[..errors.len().min(5)]
        );
    }

    #[test]
    fn fixture_grid_footprint_is_bounded() {
        let scene =
            Scene::build("f", fixtures::chair_desk(30_000), &SceneLimits::default()).unwrap();
        let (cells, refs, bytes) = scene.columns().footprint();
        let listed = scene
            .tris
            .iter()
            .filter(|t| (t.v1 - t.v0).cross(t.v2 - t.v0).y != 0.0)
            .count();
        assert!(
            refs <= MAX_REFS_PER_TRI * listed,
            "{refs} refs for {listed} triangles"
        );
        assert!(
            bytes <= 4 * (cells + 1) + 8 * refs + 4 * scene.tris.len() + 64,
            "{bytes} bytes"
        );
        eprintln!(
            "grid: {cells} cells, {refs} refs for {listed} of {} triangles, {bytes} bytes",
            scene.tris.len()
        );
        assert!(cells <= listed + 2 * MAX_CELLS_PER_AXIS, "{cells} cells");
    }

    #[test]
    fn empty_scene_drops_to_the_ground() {
        let s = Scene::empty();
        for o in [
            vec3(0.0, 100.0, 0.0),
            vec3(1e9, 1.0, -3.0),
            vec3(0.0, 0.0, 0.0),
        ] {
            let h = s.cast_ray(o, Vec3::NEG_Y).unwrap();
            assert_eq!((h.label, h.point.y), (Label::Ground, 0.0));
            check(&s, o).unwrap();
        }
        assert!(s.cast_ray(vec3(0.0, -1.0, 0.0), Vec3::NEG_Y).is_none());
    }

    #[test]
    fn walls_only_scene_has_an_empty_grid() {
        // Exactly vertical faces cannot be hit from above; the grid leaves them out.
        let mut m = Mesh::new("wall", Label::Board);
        m.positions = vec![
            vec3(0., 0., 0.),
            vec3(1., 0., 0.),
            vec3(1., 2., 0.),
            vec3(0., 2., 0.),
        ];
        m.triangles = vec![[0, 1, 2], [0, 2, 3]];
        let s = Scene::build("w", vec![m], &SceneLimits::default()).unwrap();
        assert_eq!(s.columns().footprint().1, 0);
        for x in [0.0f32, 0.5, 1.0] {
            let o = vec3(x, 100.0, 0.0);
            assert_eq!(s.cast_ray(o, Vec3::NEG_Y).unwrap().label, Label::Ground);
            check(&s, o).unwrap();
        }
    }

    /// Random soup in [−2, 2]³ (+2 in y), some of it tessellated grids (shared edges), vertical
    /// walls, huge triangles spanning the whole grid and thin slivers.
    fn arb_mesh() -> impl Strategy<Value = Mesh> {
        let label = prop_oneof![
            Just(Label::Chair),
            Just(Label::Desk),
            Just(Label::Bed),
            Just(Label::Board)
        ];
        (
            label,
            prop::collection::vec(prop::array::uniform3(-2.0f32..2.0), 3..24),
            any::<u64>(),
            0u8..4,
            -1.0f32..1.0,
        )
            .prop_map(|(label, pts, seed, kind, tilt)| {
                let mut m = Mesh::new("m", label);
                let pts: Vec<Vec3> = pts
                    .into_iter()
                    .map(|p| Vec3::from_array(p) + Vec3::Y * 2.0)
                    .collect();
                match kind {
                    // A tessellated, slightly tilted quad: rays on its shared edges.
                    0 => {
                        let (a, b) = (pts[0], pts[1]);
                        let k = 1 + (seed % 7) as u32;
                        for j in 0..=k {
                            for i in 0..=k {
                                let (u, v) = (i as f32 / k as f32, j as f32 / k as f32);
                                m.positions.push(vec3(
                                    a.x + (b.x - a.x) * u,
                                    a.y + tilt * (u - v),
                                    a.z + (b.z - a.z) * v,
                                ));
                            }
                        }
                        let idx = |i: u32, j: u32| j * (k + 1) + i;
                        for j in 0..k {
                            for i in 0..k {
                                m.triangles
                                    .push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                                m.triangles
                                    .push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
                            }
                        }
                    }
                    // Vertical walls and near-vertical slivers.
                    1 => {
                        for w in pts.windows(2) {
                            let base = m.positions.len() as u32;
                            m.positions.extend([
                                vec3(w[0].x, 0.5, w[0].z),
                                vec3(w[1].x, 0.5, w[1].z),
                                vec3(w[1].x, 3.0, w[1].z),
                                vec3(w[0].x + tilt * 1e-4, 3.0, w[0].z),
                            ]);
                            m.triangles.push([base, base + 1, base + 2]);
                            m.triangles.push([base, base + 2, base + 3]);
                        }
                    }
                    // Huge triangles over everything, among small ones.
                    2 => {
                        m.positions = pts.clone();
                        m.positions.extend([
                            vec3(-50., 1.0 + tilt, -50.),
                            vec3(60., 1.0, -40.),
                            vec3(-40., 1.5, 60.),
                        ]);
                        let n = pts.len() as u32;
                        m.triangles.push([n, n + 1, n + 2]);
                        for i in 0..n - 2 {
                            m.triangles.push([i, i + 1, i + 2]);
                        }
                    }
                    // Random soup, as in the scene properties.
                    _ => {
                        m.positions = pts;
                        crate::scene::tests::push_random_triangles(&mut m, seed);
                    }
                }
                m
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(96))]
        /// Straight-down rays through the grid give the BVH's (and brute force's) hit: at random
        /// points, on every vertex coordinate and cell border, from above, inside and below.
        #[test]
        fn grid_matches_bvh_on_random_scenes(
            meshes in prop::collection::vec(arb_mesh(), 1..4),
            points in prop::collection::vec((prop::array::uniform2(-3.0f32..3.0), 0u8..3), 24),
            start in prop_oneof![Just(100.0f32), -1.0f32..5.0],
        ) {
            let Ok(scene) = Scene::build("prop", meshes, &SceneLimits::default()) else {
                return Ok(());
            };
            let xs = awkward(&scene, 0);
            let zs = awkward(&scene, 1);
            for ([x, z], snap) in points {
                // Snap none, one or both coordinates to an awkward value.
                let pick = |v: &[f32], f: f32| v[((f + 3.0) / 6.0 * (v.len() - 1) as f32) as usize];
                let x = if snap >= 1 && !xs.is_empty() { pick(&xs, x) } else { x };
                let z = if snap == 2 && !zs.is_empty() { pick(&zs, z) } else { z };
                let r = check(&scene, vec3(x, start, z));
                prop_assert!(r.is_ok(), "{}", r.unwrap_err());
            }
        }
    }
}
