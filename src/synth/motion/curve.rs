//! Easing and path curves shared by the planners.

use glam::{Vec2, Vec3};

/// Cubic smoothstep on [0, 1] (zero slope at both ends).
#[inline]
pub fn smoothstep(u: f32) -> f32 {
    let u = u.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

/// Fraction of the way through [t0, t1], clamped.
#[inline]
pub fn progress(t: f32, t0: f32, t1: f32) -> f32 {
    if t1 <= t0 {
        1.0
    } else {
        ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
    }
}

/// Weight that rises over `blend` seconds from t0 and falls over `blend` before t1.
#[inline]
pub fn window(t: f32, t0: f32, t1: f32, blend: f32) -> f32 {
    let b = blend.min((t1 - t0) * 0.5).max(1e-3);
    smoothstep((t - t0) / b).min(smoothstep((t1 - t) / b))
}

/// Shortest signed angle from a to b.
#[inline]
pub fn angle_delta(a: f32, b: f32) -> f32 {
    crate::sensing::root::wrap_angle(b - a)
}

/// From `a` to `b` at blend `w` along an arch that rises above the higher end, so a hand
/// moving from the lap onto a desk (or from hanging onto a high desk) passes over the edge.
pub fn arc(a: Vec3, b: Vec3, w: f32) -> Vec3 {
    let d = a.distance(b);
    let mid = (a + b) * 0.5;
    let top = a.y.max(b.y) + 0.1 * (d / 0.3).min(1.0);
    let c = Vec3::new(mid.x, top + (top - mid.y) * 0.5, mid.z);
    let v = 1.0 - w;
    a * (v * v) + c * (2.0 * v * w) + b * (w * w)
}

/// A foot's step from `a` to `b` at blend `w`: up first, across while lifted at least
/// `min_lift`, then down — the toe never drags along the floor.
pub fn step(a: Vec3, b: Vec3, w: f32, min_lift: f32) -> Vec3 {
    let w = w.clamp(0.0, 1.0);
    let lift = (0.3 * a.distance(b)).max(min_lift);
    let across = smoothstep((w - 0.2) / 0.6);
    let mut p = a.lerp(b, across);
    p.y = a.y + (b.y - a.y) * across + lift * (std::f32::consts::PI * w).sin();
    p
}

/// A cubic Bézier in the ground plane, sampled by arc length.
#[derive(Clone, Debug)]
pub struct GroundPath {
    /// Dense samples (point, cumulative length).
    samples: Vec<(Vec2, f32)>,
}

impl GroundPath {
    pub fn cubic(p0: Vec2, p1: Vec2, p2: Vec2, p3: Vec2) -> GroundPath {
        const N: usize = 256;
        let mut samples = Vec::with_capacity(N + 1);
        let mut len = 0.0;
        let mut prev = p0;
        for i in 0..=N {
            let u = i as f32 / N as f32;
            let v = 1.0 - u;
            let p = p0 * (v * v * v)
                + p1 * (3.0 * v * v * u)
                + p2 * (3.0 * v * u * u)
                + p3 * (u * u * u);
            len += p.distance(prev);
            samples.push((p, len));
            prev = p;
        }
        GroundPath { samples }
    }

    /// The same path walked the other way.
    pub fn reversed(&self) -> GroundPath {
        let len = self.length();
        GroundPath {
            samples: self
                .samples
                .iter()
                .rev()
                .map(|&(p, s)| (p, len - s))
                .collect(),
        }
    }

    pub fn length(&self) -> f32 {
        self.samples.last().map_or(0.0, |s| s.1)
    }

    /// Point and unit tangent at arc length s (clamped to the path).
    pub fn at(&self, s: f32) -> (Vec2, Vec2) {
        let s = s.clamp(0.0, self.length());
        let i = self
            .samples
            .partition_point(|x| x.1 < s)
            .clamp(1, self.samples.len() - 1);
        let (a, sa) = self.samples[i - 1];
        let (b, sb) = self.samples[i];
        let f = if sb > sa { (s - sa) / (sb - sa) } else { 0.0 };
        let tangent = (b - a).try_normalize().unwrap_or(Vec2::Y);
        (a.lerp(b, f), tangent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_path_length_and_tangent() {
        let p = GroundPath::cubic(
            Vec2::ZERO,
            Vec2::new(1.0, 0.0),
            Vec2::new(2.0, 0.0),
            Vec2::new(3.0, 0.0),
        );
        assert!((p.length() - 3.0).abs() < 1e-3);
        let (pt, tan) = p.at(1.5);
        assert!((pt - Vec2::new(1.5, 0.0)).length() < 1e-3);
        assert!((tan - Vec2::X).length() < 1e-3);
    }

    #[test]
    fn windows_and_angles() {
        assert_eq!(window(0.0, 0.0, 2.0, 0.5), 0.0);
        assert_eq!(window(1.0, 0.0, 2.0, 0.5), 1.0);
        assert!((angle_delta(3.0, -3.0) - (std::f32::consts::TAU - 6.0)).abs() < 1e-5);
    }
}
