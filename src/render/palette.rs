//! Colours: furniture labels, and ray points by Interaction Intensity Weight as in the paper's
//! Figure 5 (red = base, blue = spine, green = hands, cyan = feet).

use super::picture::Rgba;
use crate::scene::Label;
use crate::skeleton::{EFFECTOR_COUNT, Effector};

/// Below this weight a ray point counts as "no interaction" and is drawn small and grey.
pub const IIW_VISIBLE: f32 = 0.02;

/// Fill colour of a furniture label. Chosen away from the four IIW hues so ray points stay
/// readable on top of furniture.
pub const fn label_color(label: Label) -> Rgba {
    match label {
        Label::Chair => Rgba::rgb(232, 160, 64), // amber
        Label::Desk => Rgba::rgb(146, 104, 72),  // walnut
        Label::Bed => Rgba::rgb(158, 118, 204),  // lavender
        Label::Board => Rgba::rgb(204, 84, 150), // magenta
        Label::Ground => Rgba::rgb(150, 140, 120),
        Label::Null => Rgba::rgb(128, 128, 128),
    }
}

/// What a ray point is drawn as: the dominant of the paper's four colour groups, or idle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RayClass {
    /// A hit whose weights are all ~0.
    Idle,
    Base,
    Spine,
    /// Max of the right- and left-hand columns.
    Hands,
    /// Max of the right- and left-foot columns.
    Feet,
}

impl RayClass {
    pub const ALL: [RayClass; 5] = [
        RayClass::Base,
        RayClass::Spine,
        RayClass::Hands,
        RayClass::Feet,
        RayClass::Idle,
    ];

    pub const fn color(self) -> Rgba {
        match self {
            RayClass::Idle => Rgba::rgb(150, 150, 150),
            RayClass::Base => Rgba::rgb(226, 30, 30),
            RayClass::Spine => Rgba::rgb(30, 80, 235),
            RayClass::Hands => Rgba::rgb(22, 168, 40),
            RayClass::Feet => Rgba::rgb(0, 196, 220),
        }
    }

    /// Name used in the legend and as the SVG class suffix (`ray-base`, …).
    pub const fn name(self) -> &'static str {
        match self {
            RayClass::Idle => "idle",
            RayClass::Base => "base",
            RayClass::Spine => "spine",
            RayClass::Hands => "hands",
            RayClass::Feet => "feet",
        }
    }

    pub const fn svg_class(self) -> &'static str {
        match self {
            RayClass::Idle => "ray ray-idle",
            RayClass::Base => "ray ray-base",
            RayClass::Spine => "ray ray-spine",
            RayClass::Hands => "ray ray-hands",
            RayClass::Feet => "ray ray-feet",
        }
    }
}

/// The dominant colour group of one E^IIW row and its weight. Hands and feet merge their two
/// columns by max, as Figure 5 does; ties go to the earlier group (base, spine, hands, feet).
pub fn ray_class(row: &[f32; EFFECTOR_COUNT]) -> (RayClass, f32) {
    let w = |e: Effector| row[e.index()];
    let groups = [
        (RayClass::Base, w(Effector::Base)),
        (RayClass::Spine, w(Effector::Spine)),
        (
            RayClass::Hands,
            w(Effector::RightHand).max(w(Effector::LeftHand)),
        ),
        (
            RayClass::Feet,
            w(Effector::RightFoot).max(w(Effector::LeftFoot)),
        ),
    ];
    let (class, weight) = groups
        .into_iter()
        .fold((RayClass::Idle, 0.0f32), |best, g| {
            if g.1 > best.1 { g } else { best }
        });
    if weight < IIW_VISIBLE {
        (RayClass::Idle, weight)
    } else {
        (class, weight.min(1.0))
    }
}

/// Opacity of a ray point of weight `w`: faint but visible at the threshold, solid at 1.
pub fn ray_opacity(class: RayClass, w: f32) -> f32 {
    match class {
        RayClass::Idle => 0.55,
        _ => 0.35 + 0.65 * w.clamp(0.0, 1.0),
    }
}

/// Radius in pixels (at 480 px per view) of a ray point of weight `w`.
pub fn ray_radius(class: RayClass, w: f32) -> f32 {
    match class {
        RayClass::Idle => 1.3,
        _ => 1.8 + 2.7 * w.clamp(0.0, 1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(base: f32, spine: f32, rh: f32, lh: f32, rf: f32, lf: f32) -> [f32; 6] {
        [base, spine, rh, lh, rf, lf]
    }

    #[test]
    fn dominant_group_wins_and_hands_feet_merge_by_max() {
        assert_eq!(
            ray_class(&row(0.9, 0.2, 0.0, 0.0, 0.0, 0.0)),
            (RayClass::Base, 0.9)
        );
        assert_eq!(
            ray_class(&row(0.1, 0.6, 0.0, 0.0, 0.0, 0.0)),
            (RayClass::Spine, 0.6)
        );
        // Left hand alone dominates: the group weight is the max of the two hand columns.
        assert_eq!(
            ray_class(&row(0.3, 0.0, 0.1, 0.8, 0.0, 0.0)),
            (RayClass::Hands, 0.8)
        );
        assert_eq!(
            ray_class(&row(0.0, 0.0, 0.0, 0.0, 0.2, 0.7)),
            (RayClass::Feet, 0.7)
        );
        // Ties go to the earlier group.
        assert_eq!(
            ray_class(&row(0.5, 0.5, 0.5, 0.5, 0.5, 0.5)).0,
            RayClass::Base
        );
    }

    #[test]
    fn near_zero_is_idle() {
        assert_eq!(ray_class(&[0.0; 6]).0, RayClass::Idle);
        assert_eq!(
            ray_class(&row(0.01, 0.0, 0.0, 0.015, 0.0, 0.0)).0,
            RayClass::Idle
        );
        assert_eq!(
            ray_class(&row(0.03, 0.0, 0.0, 0.0, 0.0, 0.0)).0,
            RayClass::Base
        );
    }

    #[test]
    fn figure5_hues_are_what_they_say() {
        let dominant = |c: Rgba| {
            let v = [c.r, c.g, c.b];
            (0..3).max_by_key(|&i| v[i]).unwrap()
        };
        assert_eq!(dominant(RayClass::Base.color()), 0, "base is red");
        assert_eq!(dominant(RayClass::Spine.color()), 2, "spine is blue");
        assert_eq!(dominant(RayClass::Hands.color()), 1, "hands are green");
        let feet = RayClass::Feet.color();
        assert!(feet.g > 150 && feet.b > 150 && feet.r < 60, "feet are cyan");
        let idle = RayClass::Idle.color();
        assert!(idle.r == idle.g && idle.g == idle.b, "idle is grey");
    }

    #[test]
    fn weight_grows_size_and_opacity() {
        assert!(ray_radius(RayClass::Base, 1.0) > ray_radius(RayClass::Base, 0.1));
        assert!(ray_opacity(RayClass::Hands, 1.0) > ray_opacity(RayClass::Hands, 0.1));
        assert!((ray_opacity(RayClass::Feet, 1.0) - 1.0).abs() < 1e-6);
        assert!(ray_radius(RayClass::Idle, 0.0) < ray_radius(RayClass::Base, 0.0));
    }

    #[test]
    fn furniture_colours_are_distinct() {
        let furniture = [Label::Chair, Label::Desk, Label::Bed, Label::Board];
        for (i, a) in furniture.iter().enumerate() {
            for b in &furniture[i + 1..] {
                let (ca, cb) = (label_color(*a), label_color(*b));
                let d = (ca.r as i32 - cb.r as i32).abs()
                    + (ca.g as i32 - cb.g as i32).abs()
                    + (ca.b as i32 - cb.b as i32).abs();
                assert!(d > 80, "{a} and {b} look alike");
            }
        }
    }
}
