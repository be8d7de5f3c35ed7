//! The display list both back ends draw: a few flat shapes in canvas pixels (y down), so the SVG
//! and the PNG are the same picture by construction.

use glam::Vec2;

/// Straight (not premultiplied) sRGB colour with alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgba {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Rgba {
    pub const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
        Rgba { r, g, b, a: 255 }
    }

    /// The same colour at opacity `alpha` in [0, 1].
    pub fn with_alpha(self, alpha: f32) -> Rgba {
        Rgba {
            a: (alpha.clamp(0.0, 1.0) * 255.0).round() as u8,
            ..self
        }
    }

    /// Each channel times `k` (shading: k < 1 darkens), clamped.
    pub fn scaled(self, k: f32) -> Rgba {
        let f = |c: u8| (c as f32 * k).round().clamp(0.0, 255.0) as u8;
        Rgba {
            r: f(self.r),
            g: f(self.g),
            b: f(self.b),
            a: self.a,
        }
    }

    /// Mix toward white by `t` in [0, 1] (pastel fills).
    pub fn lighter(self, t: f32) -> Rgba {
        let f = |c: u8| (c as f32 + (255.0 - c as f32) * t).round() as u8;
        Rgba {
            r: f(self.r),
            g: f(self.g),
            b: f(self.b),
            a: self.a,
        }
    }

    pub fn alpha_f32(self) -> f32 {
        self.a as f32 / 255.0
    }
}

/// A stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pen {
    pub color: Rgba,
    pub width: f32,
    /// Dash and gap lengths in pixels.
    pub dash: Option<[f32; 2]>,
}

impl Pen {
    pub const fn solid(color: Rgba, width: f32) -> Pen {
        Pen {
            color,
            width,
            dash: None,
        }
    }

    pub const fn dashed(color: Rgba, width: f32, dash: [f32; 2]) -> Pen {
        Pen {
            color,
            width,
            dash: Some(dash),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

/// One drawable. `class` tags elements in the SVG (`class="…"`) so tools and tests can find them.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Poly {
        points: Vec<Vec2>,
        fill: Option<Rgba>,
        stroke: Option<Pen>,
        class: Option<&'static str>,
    },
    Line {
        a: Vec2,
        b: Vec2,
        pen: Pen,
    },
    Circle {
        center: Vec2,
        radius: f32,
        fill: Option<Rgba>,
        stroke: Option<Pen>,
        class: Option<&'static str>,
    },
    /// Text whose cap height is `size` pixels; `at` is the top of the caps at the anchor.
    Text {
        at: Vec2,
        size: f32,
        color: Rgba,
        anchor: Anchor,
        text: String,
    },
    /// Children drawn into their own layer, clipped to `clip` (x, y, w, h) and composited at
    /// `opacity`. Group opacity is what makes overlapping furniture faces read as one
    /// translucent solid instead of stacking their alphas.
    Group {
        opacity: f32,
        clip: Option<[f32; 4]>,
        class: Option<&'static str>,
        shapes: Vec<Shape>,
    },
}

impl Shape {
    pub fn rect(x: f32, y: f32, w: f32, h: f32, fill: Option<Rgba>, stroke: Option<Pen>) -> Shape {
        Shape::Poly {
            points: vec![
                Vec2::new(x, y),
                Vec2::new(x + w, y),
                Vec2::new(x + w, y + h),
                Vec2::new(x, y + h),
            ],
            fill,
            stroke,
            class: None,
        }
    }

    pub fn line(a: Vec2, b: Vec2, pen: Pen) -> Shape {
        Shape::Line { a, b, pen }
    }

    pub fn dot(center: Vec2, radius: f32, fill: Rgba) -> Shape {
        Shape::Circle {
            center,
            radius,
            fill: Some(fill),
            stroke: None,
            class: None,
        }
    }
}

/// A whole picture: canvas size, background and shapes in drawing order.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    pub width: u32,
    pub height: u32,
    pub background: Rgba,
    pub shapes: Vec<Shape>,
}
