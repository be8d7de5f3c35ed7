//! Small exact geometry on triangles: closest point, used by the sphere queries.

use glam::Vec3A;

/// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection §5.1.5).
#[inline]
pub fn closest_point_on_triangle(p: Vec3A, a: Vec3A, b: Vec3A, c: Vec3A) -> Vec3A {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return a + ab * v;
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return a + ac * w;
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + (c - b) * w;
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    a + ab * v + ac * w
}

/// Twice the triangle's area; zero (or not finite) for a degenerate triangle.
#[inline]
pub fn double_area(a: Vec3A, b: Vec3A, c: Vec3A) -> f32 {
    (b - a).cross(c - a).length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::vec3a;

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = (vec3a(0., 0., 0.), vec3a(1., 0., 0.), vec3a(0., 0., 1.));
        // Above the face: straight projection.
        assert!(
            (closest_point_on_triangle(vec3a(0.2, 1.0, 0.2), a, b, c) - vec3a(0.2, 0.0, 0.2))
                .length()
                < 1e-6
        );
        // Beyond a vertex.
        assert_eq!(
            closest_point_on_triangle(vec3a(-1.0, 0.5, -1.0), a, b, c),
            a
        );
        assert_eq!(closest_point_on_triangle(vec3a(2.0, 0.0, -0.5), a, b, c), b);
        // Beyond the hypotenuse edge.
        let q = closest_point_on_triangle(vec3a(1.0, 0.0, 1.0), a, b, c);
        assert!((q - vec3a(0.5, 0.0, 0.5)).length() < 1e-6);
    }
}
