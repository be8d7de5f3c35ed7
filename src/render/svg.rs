//! SVG back end: one element per shape, coordinates in canvas pixels.

use super::picture::{Anchor, Pen, Picture, Rgba, Shape};
use std::fmt::Write;

pub(crate) fn write(pic: &Picture) -> String {
    let mut out = String::with_capacity(64 * 1024);
    let (w, h) = (pic.width, pic.height);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(
        out,
        r#"<rect x="0" y="0" width="{w}" height="{h}"{}/>"#,
        fill_attr(Some(pic.background))
    );
    let mut clips = 0;
    for s in &pic.shapes {
        shape(&mut out, s, &mut clips);
    }
    out.push_str("</svg>\n");
    out
}

fn shape(out: &mut String, s: &Shape, clips: &mut usize) {
    match s {
        Shape::Poly {
            points,
            fill,
            stroke,
            class,
        } => {
            out.push_str("<polygon points=\"");
            for (i, p) in points.iter().enumerate() {
                let sep = if i == 0 { "" } else { " " };
                let _ = write!(out, "{sep}{:.1},{:.1}", p.x, p.y);
            }
            let _ = writeln!(
                out,
                "\"{}{}{}/>",
                class_attr(*class),
                fill_attr(*fill),
                stroke_attr(stroke.as_ref())
            );
        }
        Shape::Line { a, b, pen } => {
            let _ = writeln!(
                out,
                r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}"{} stroke-linecap="round"/>"#,
                a.x,
                a.y,
                b.x,
                b.y,
                stroke_attr(Some(pen))
            );
        }
        Shape::Circle {
            center,
            radius,
            fill,
            stroke,
            class,
        } => {
            let _ = writeln!(
                out,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{:.2}"{}{}{}/>"#,
                center.x,
                center.y,
                radius,
                class_attr(*class),
                fill_attr(*fill),
                stroke_attr(stroke.as_ref())
            );
        }
        Shape::Text {
            at,
            size,
            color,
            anchor,
            text,
        } => {
            let anchor = match anchor {
                Anchor::Start => "start",
                Anchor::Middle => "middle",
                Anchor::End => "end",
            };
            // Cap height is about 0.7 em in common monospace faces; `at` is the cap top.
            let _ = writeln!(
                out,
                r#"<text x="{:.1}" y="{:.1}" font-family="monospace" font-size="{:.1}" text-anchor="{anchor}"{}>{}</text>"#,
                at.x,
                at.y + size,
                size / 0.7,
                fill_attr(Some(*color)),
                escape(text)
            );
        }
        Shape::Group {
            opacity,
            clip,
            class,
            shapes,
        } => {
            let mut attrs = class_attr(*class);
            if let Some([x, y, w, h]) = clip {
                let id = *clips;
                *clips += 1;
                let _ = writeln!(
                    out,
                    r#"<clipPath id="clip{id}"><rect x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}"/></clipPath>"#
                );
                let _ = write!(attrs, r#" clip-path="url(#clip{id})""#);
            }
            if *opacity < 1.0 {
                let _ = write!(attrs, r#" opacity="{opacity:.2}""#);
            }
            let _ = writeln!(out, "<g{attrs}>");
            for s in shapes {
                shape(out, s, clips);
            }
            out.push_str("</g>\n");
        }
    }
}

fn rgb(c: Rgba) -> String {
    format!("#{:02x}{:02x}{:02x}", c.r, c.g, c.b)
}

fn class_attr(class: Option<&str>) -> String {
    class.map_or(String::new(), |c| format!(r#" class="{c}""#))
}

fn fill_attr(fill: Option<Rgba>) -> String {
    match fill {
        None => r#" fill="none""#.to_string(),
        Some(c) if c.a == 255 => format!(r#" fill="{}""#, rgb(c)),
        Some(c) => format!(r#" fill="{}" fill-opacity="{:.3}""#, rgb(c), c.alpha_f32()),
    }
}

fn stroke_attr(pen: Option<&Pen>) -> String {
    let Some(pen) = pen else {
        return String::new();
    };
    let mut s = format!(
        r#" stroke="{}" stroke-width="{:.2}" stroke-linejoin="round""#,
        rgb(pen.color),
        pen.width
    );
    if pen.color.a < 255 {
        let _ = write!(s, r#" stroke-opacity="{:.3}""#, pen.color.alpha_f32());
    }
    if let Some([on, off]) = pen.dash {
        let _ = write!(s, r#" stroke-dasharray="{on:.1} {off:.1}""#);
    }
    s
}

fn escape(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            c => s.push(c),
        }
    }
    s
}
