//! PNG back end: tiny-skia rasterises the display list; groups become layers.

use super::RenderError;
use super::font;
use super::picture::{Anchor, Pen, Picture, Rgba, Shape};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Pixmap, PixmapPaint, Rect,
    Stroke, StrokeDash, Transform,
};

/// Rasterise a picture.
pub(crate) fn rasterize(pic: &Picture) -> Result<Pixmap, RenderError> {
    let mut pm = Pixmap::new(pic.width, pic.height).ok_or(RenderError::Size {
        width: pic.width,
        height: pic.height,
    })?;
    pm.fill(color(pic.background));
    for s in &pic.shapes {
        draw(&mut pm, s);
    }
    Ok(pm)
}

pub(crate) fn encode(pm: &Pixmap) -> Result<Vec<u8>, RenderError> {
    pm.encode_png()
        .map_err(|e| RenderError::Encode(e.to_string()))
}

fn color(c: Rgba) -> Color {
    Color::from_rgba8(c.r, c.g, c.b, c.a)
}

fn paint(c: Rgba) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(color(c));
    p.anti_alias = true;
    p
}

fn stroke(pen: &Pen) -> Stroke {
    Stroke {
        width: pen.width,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        dash: pen.dash.and_then(|d| StrokeDash::new(d.to_vec(), 0.0)),
        ..Stroke::default()
    }
}

fn draw(pm: &mut Pixmap, s: &Shape) {
    let id = Transform::identity();
    match s {
        Shape::Poly {
            points,
            fill,
            stroke: pen,
            ..
        } => {
            let mut pb = PathBuilder::new();
            for (i, p) in points.iter().enumerate() {
                if i == 0 {
                    pb.move_to(p.x, p.y);
                } else {
                    pb.line_to(p.x, p.y);
                }
            }
            pb.close();
            // Degenerate outlines (edge-on faces) have no path; nothing to draw.
            let Some(path) = pb.finish() else { return };
            if let Some(f) = fill {
                pm.fill_path(&path, &paint(*f), FillRule::Winding, id, None);
            }
            if let Some(pen) = pen {
                pm.stroke_path(&path, &paint(pen.color), &stroke(pen), id, None);
            }
        }
        Shape::Line { a, b, pen } => {
            let mut pb = PathBuilder::new();
            pb.move_to(a.x, a.y);
            pb.line_to(b.x, b.y);
            if let Some(path) = pb.finish() {
                pm.stroke_path(&path, &paint(pen.color), &stroke(pen), id, None);
            }
        }
        Shape::Circle {
            center,
            radius,
            fill,
            stroke: pen,
            ..
        } => {
            let Some(path) = PathBuilder::from_circle(center.x, center.y, *radius) else {
                return;
            };
            if let Some(f) = fill {
                pm.fill_path(&path, &paint(*f), FillRule::Winding, id, None);
            }
            if let Some(pen) = pen {
                pm.stroke_path(&path, &paint(pen.color), &stroke(pen), id, None);
            }
        }
        Shape::Text {
            at,
            size,
            color: c,
            anchor,
            text,
        } => {
            let scale = (size / font::ROWS as f32).round().max(1.0);
            let w = font::width(text) as f32 * scale;
            let x0 = match anchor {
                Anchor::Start => at.x,
                Anchor::Middle => at.x - w * 0.5,
                Anchor::End => at.x - w,
            }
            .round();
            let y0 = at.y.round();
            let mut p = paint(*c);
            // Pixel-aligned cells read sharper without anti-aliasing.
            p.anti_alias = false;
            font::runs(text, |cx, cy, n| {
                if let Some(r) = Rect::from_xywh(
                    x0 + cx as f32 * scale,
                    y0 + cy as f32 * scale,
                    n as f32 * scale,
                    scale,
                ) {
                    pm.fill_rect(r, &p, id, None);
                }
            });
        }
        Shape::Group {
            opacity,
            clip,
            shapes,
            ..
        } => {
            let Some(mut layer) = Pixmap::new(pm.width(), pm.height()) else {
                return;
            };
            for s in shapes {
                draw(&mut layer, s);
            }
            let mask = clip.and_then(|[x, y, w, h]| {
                let mut m = Mask::new(pm.width(), pm.height())?;
                let r = Rect::from_xywh(x, y, w, h)?;
                m.fill_path(&PathBuilder::from_rect(r), FillRule::Winding, false, id);
                Some(m)
            });
            let pp = PixmapPaint {
                opacity: *opacity,
                ..PixmapPaint::default()
            };
            pm.draw_pixmap(0, 0, layer.as_ref(), &pp, id, mask.as_ref());
        }
    }
}
