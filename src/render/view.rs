//! The two orthographic views and how world points land on the canvas.
//!
//! - **Top view**: seen from above (looking down −Y), world-aligned, not mirrored: world +Z is
//!   up the page and world +X is to the *left*. A character at yaw 0 (facing +Z) therefore faces
//!   up the page with its left hand on the left, as if the reader stood behind it.
//! - **Side view**: root-aligned, seen from the character's right (looking along the root's
//!   +X, its left): the root's forward (+Z) is to the right and +Y is up. The ground is y = 0.
//!
//! Plane coordinates (u, v) are metres, u right and v up; pixels are y down.

use crate::sensing::root::Root;
use glam::{Vec2, Vec3};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewKind {
    Top,
    Side,
}

/// One panel of the picture: where it sits on the canvas and how it maps the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    pub kind: ViewKind,
    /// Panel top-left corner on the canvas, pixels.
    pub origin: Vec2,
    /// Panel size, pixels.
    pub size: Vec2,
    /// Plane coordinates (metres) shown at the panel centre.
    pub center: Vec2,
    /// Pixels per metre (the same in both panels so sizes compare).
    pub scale: f32,
    /// The side view's frame; the top view ignores it.
    pub root: Root,
}

impl View {
    /// A world point in this view's plane coordinates (metres, u right, v up).
    pub fn plane(kind: ViewKind, root: &Root, p: Vec3) -> Vec2 {
        match kind {
            ViewKind::Top => Vec2::new(-p.x, p.z),
            ViewKind::Side => {
                let l = root.to_local(p);
                Vec2::new(l.z, l.y)
            }
        }
    }

    /// Distance from the viewer (larger is farther), for painter's order.
    pub fn depth(&self, p: Vec3) -> f32 {
        match self.kind {
            ViewKind::Top => -p.y,
            ViewKind::Side => self.root.to_local(p).x,
        }
    }

    /// World direction pointing at the viewer.
    pub fn toward_viewer(&self) -> Vec3 {
        match self.kind {
            ViewKind::Top => Vec3::Y,
            ViewKind::Side => self.root.dir_to_world(Vec3::NEG_X),
        }
    }

    /// A world point on the canvas, pixels.
    pub fn project(&self, p: Vec3) -> Vec2 {
        self.plane_to_px(View::plane(self.kind, &self.root, p))
    }

    pub fn plane_to_px(&self, uv: Vec2) -> Vec2 {
        let c = self.origin + self.size * 0.5;
        Vec2::new(
            c.x + (uv.x - self.center.x) * self.scale,
            c.y - (uv.y - self.center.y) * self.scale,
        )
    }

    pub fn px_to_plane(&self, px: Vec2) -> Vec2 {
        let c = self.origin + self.size * 0.5;
        Vec2::new(
            self.center.x + (px.x - c.x) / self.scale,
            self.center.y - (px.y - c.y) / self.scale,
        )
    }

    /// Visible plane rectangle as (min, max) corners.
    pub fn plane_bounds(&self) -> (Vec2, Vec2) {
        let a = self.px_to_plane(self.origin);
        let b = self.px_to_plane(self.origin + self.size);
        (a.min(b), a.max(b))
    }

    /// Panel rectangle as (x, y, w, h), for clipping.
    pub fn rect(&self) -> [f32; 4] {
        [self.origin.x, self.origin.y, self.size.x, self.size.y]
    }

    pub fn contains_px(&self, px: Vec2) -> bool {
        px.cmpge(self.origin).all() && px.cmplt(self.origin + self.size).all()
    }
}

/// Plane bounding box of `points` in a view, or `None` for no points.
pub(crate) fn plane_box(kind: ViewKind, root: &Root, points: &[Vec3]) -> Option<(Vec2, Vec2)> {
    points.iter().fold(None, |acc, &p| {
        let q = View::plane(kind, root, p);
        Some(match acc {
            None => (q, q),
            Some((lo, hi)) => (lo.min(q), hi.max(q)),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    fn view(kind: ViewKind, root: Root) -> View {
        View {
            kind,
            origin: Vec2::new(100.0, 0.0),
            size: Vec2::new(200.0, 200.0),
            center: Vec2::ZERO,
            scale: 100.0,
            root,
        }
    }

    #[test]
    fn top_view_is_seen_from_above_with_forward_up() {
        let v = view(ViewKind::Top, Root::default());
        assert_eq!(v.project(Vec3::ZERO), Vec2::new(200.0, 100.0));
        // +Z (forward at yaw 0) goes up the page, +X (the character's left) goes left.
        assert_eq!(v.project(Vec3::Z), Vec2::new(200.0, 0.0));
        assert_eq!(v.project(Vec3::X), Vec2::new(100.0, 100.0));
        // Higher is nearer.
        assert!(v.depth(Vec3::Y) < v.depth(Vec3::ZERO));
        let px = v.project(Vec3::new(0.3, 1.0, -0.4));
        assert!((v.px_to_plane(px) - Vec2::new(-0.3, -0.4)).length() < 1e-5);
    }

    #[test]
    fn side_view_follows_the_root() {
        // Root at (1, 0, 0) facing world +X: world +X is forward, so it goes right.
        let root = Root::new(1.0, 0.0, FRAC_PI_2);
        let v = view(ViewKind::Side, root);
        assert!((v.project(Vec3::new(1.0, 0.0, 0.0)) - Vec2::new(200.0, 100.0)).length() < 1e-4);
        assert!((v.project(Vec3::new(1.5, 0.0, 0.0)) - Vec2::new(250.0, 100.0)).length() < 1e-4);
        assert!((v.project(Vec3::new(1.0, 1.0, 0.0)) - Vec2::new(200.0, 0.0)).length() < 1e-4);
        // Facing +X its left is world −Z; the viewer is on its right (world +Z), so its left
        // is farther.
        let left = root.to_world(Vec3::X);
        assert!((left - Vec3::new(1.0, 0.0, -1.0)).length() < 1e-5);
        assert!(v.depth(left) > v.depth(root.position));
        assert!((v.toward_viewer() - Vec3::Z).length() < 1e-5);
    }
}
