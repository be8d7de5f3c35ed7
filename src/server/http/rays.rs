//! The InterFaceRays of an annotated answer (`annotate=true`): per frame the target scene's ray
//! hits in world space and their IIW, as the paper's Fig. 5 draws them (a sphere per hit,
//! coloured by the body part it serves most). Only rays that hit are sent, positions to the
//! millimetre and weights to 0.01, one weight per ray: at most 540 rays, at most about 17 kB of
//! JSON per frame (4 to 6 kB for the viewer's examples, 140 to 220 hits).

use crate::retarget::{Session, StepOutput};
use crate::sensing::iiw::Iiw;
use crate::sensing::rays::RAY_COUNT;
use crate::skeleton::EFFECTOR_COUNT;

/// Where a frame's weights come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IiwSource {
    /// Ê^IIW, the IIW generator's answer for the target rays (paper §3.2, what Fig. 5 shows).
    Generated,
    /// E^IIW by Eq. 3 on the retargeted pose, for a model variant without an IIW generator.
    Eq3,
}

impl IiwSource {
    pub const fn name(self) -> &'static str {
        match self {
            IiwSource::Generated => "generated",
            IiwSource::Eq3 => "eq3",
        }
    }
}

/// One frame's target rays that hit, in world space.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameRays {
    pub source: IiwSource,
    /// Hit points, metres, rounded to the millimetre.
    pub points: Vec<[f64; 3]>,
    /// The largest of the ray's six weights, in [0, 1], rounded to 0.01.
    pub iiw: Vec<f64>,
    /// The effector of that weight (`Effector` order: base, spine, right hand, left hand,
    /// right foot, left foot).
    pub effector: Vec<u8>,
}

impl FrameRays {
    /// The rays of `session`'s last tick and the weights for them: the generator's when it
    /// gave any, else Eq. 3 on the answer `out` (character `height`, metres).
    pub fn of(session: &Session, out: &StepOutput, height: f32) -> FrameRays {
        let (rays, generated) = session.target_iiw();
        let measured;
        let (source, rows): (IiwSource, &[f32]) = if generated.len() == RAY_COUNT * EFFECTOR_COUNT {
            (IiwSource::Generated, generated)
        } else {
            measured = Iiw::sense(rays, &out.global, &out.root, &out.remapped, height);
            (IiwSource::Eq3, measured.w.as_flattened())
        };
        let mut f = FrameRays {
            source,
            points: Vec::new(),
            iiw: Vec::new(),
            effector: Vec::new(),
        };
        for (i, row) in rows.chunks_exact(EFFECTOR_COUNT).enumerate() {
            if !rays.is_hit(i) {
                continue;
            }
            let (e, w) = strongest(row);
            let p = out.root.to_world(rays.points[i]);
            f.points.push(p.to_array().map(|c| round(c, 1000.0)));
            f.iiw.push(round(w.clamp(0.0, 1.0), 100.0));
            f.effector.push(e as u8);
        }
        f
    }

    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "points": self.points,
            "iiw": self.iiw,
            "effector": self.effector,
        })
    }
}

/// The effector with the largest weight in a row (the first of equals) and that weight.
fn strongest(row: &[f32]) -> (usize, f32) {
    row.iter().copied().enumerate().fold(
        (0, f32::NEG_INFINITY),
        |b, (e, w)| if w > b.1 { (e, w) } else { b },
    )
}

/// `x` to the nearest 1/`per` (1000: millimetres of a metre), as the f64 JSON writes short
/// (`+ 0.0` turns a rounded −0 into 0).
fn round(x: f32, per: f64) -> f64 {
    (f64::from(x) * per).round() / per + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_strongest_effector_and_rounding() {
        assert_eq!(strongest(&[0.1, 0.7, 0.7, 0.0, 0.2, 0.0]), (1, 0.7));
        assert_eq!(strongest(&[0.0; 6]), (0, 0.0));
        assert_eq!(round(1.23456, 1000.0), 1.235);
        assert!(round(-0.0004, 1000.0).is_sign_positive());
        assert_eq!(round(0.456, 100.0), 0.46);
    }
}
