//! Every dimension range of the procedural furniture, in one place (metres; angles in degrees).
//!
//! A [`DimRange`] is a *shape* dimension: [`Split::Train`] draws from `[train_lo, train_hi]`,
//! [`Split::Test`] from the outer bands `[outer_lo, train_lo) ∪ (train_hi, outer_hi]`, so test
//! furniture has shapes the training set never saw. A [`Span`] is a placement or a detail that
//! both splits draw from alike. The outer bounds of the headline ranges are the issue's.

use super::Split;
use rand::Rng;

/// A shape dimension with an inner train range and outer test bands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimRange {
    pub outer_lo: f32,
    pub train_lo: f32,
    pub train_hi: f32,
    pub outer_hi: f32,
}

impl DimRange {
    pub const fn new(outer_lo: f32, train_lo: f32, train_hi: f32, outer_hi: f32) -> DimRange {
        assert!(outer_lo < train_lo && train_lo < train_hi && train_hi < outer_hi);
        DimRange {
            outer_lo,
            train_lo,
            train_hi,
            outer_hi,
        }
    }

    /// Whether `x` lies in the train range (closed).
    pub fn in_train(self, x: f32) -> bool {
        (self.train_lo..=self.train_hi).contains(&x)
    }

    /// Whether `x` lies in one of the test bands (outside the train range, inside the outer one).
    pub fn in_test(self, x: f32) -> bool {
        (self.outer_lo..=self.outer_hi).contains(&x) && !self.in_train(x)
    }

    /// Whether `x` is a value `split` can draw.
    pub fn contains(self, split: Split, x: f32) -> bool {
        match split {
            Split::Train => self.in_train(x),
            Split::Test => self.in_test(x),
        }
    }

    /// Draw a value for `split`, uniform over its band(s).
    pub fn sample(self, split: Split, rng: &mut impl Rng) -> f32 {
        self.sample_below(split, rng, f32::INFINITY)
    }

    /// Draw a value for `split` no larger than `cap`, uniform over the band parts below it. If
    /// no part is left, the lowest value of the split is returned (and validation decides).
    pub fn sample_below(self, split: Split, rng: &mut impl Rng, cap: f32) -> f32 {
        let bands: [(f32, f32); 2] = match split {
            Split::Train => [(self.train_lo, self.train_hi), (0.0, 0.0)],
            Split::Test => [
                (self.outer_lo, self.train_lo),
                (self.train_hi, self.outer_hi),
            ],
        };
        let widths = bands.map(|(lo, hi)| (hi.min(cap) - lo).max(0.0));
        let total = widths[0] + widths[1];
        if total <= 0.0 {
            return bands[0].0;
        }
        let x = unit(rng) * total;
        let v = if x < widths[0] || widths[1] == 0.0 {
            bands[0].0 + x.min(widths[0])
        } else {
            bands[1].0 + (x - widths[0])
        };
        let v = v.min(cap);
        match split {
            Split::Train => v.clamp(self.train_lo, self.train_hi),
            // Keep rounding from landing a test value on the train boundary.
            Split::Test if v <= self.train_hi && v >= self.train_lo => {
                if x < widths[0] {
                    self.train_lo.next_down()
                } else {
                    self.train_hi.next_up()
                }
            }
            Split::Test => v,
        }
    }
}

/// A placement or detail range, drawn alike by both splits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub lo: f32,
    pub hi: f32,
}

impl Span {
    pub const fn new(lo: f32, hi: f32) -> Span {
        assert!(lo <= hi);
        Span { lo, hi }
    }

    pub fn sample(self, rng: &mut impl Rng) -> f32 {
        self.lo + unit(rng) * (self.hi - self.lo)
    }
}

/// Uniform in [0, 1) from the top 24 bits of one `u64`: independent of `rand`'s distribution
/// code, so a seed gives the same furniture on every platform and `rand` version.
pub(super) fn unit(rng: &mut impl Rng) -> f32 {
    (rng.next_u64() >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
}

/// True with probability `p`.
pub(super) fn chance(rng: &mut impl Rng, p: f32) -> bool {
    unit(rng) < p
}

// ---- Chairs (standard) -------------------------------------------------------------------
/// Seat top above the floor (issue: 0.38–0.55).
pub const CHAIR_SEAT_HEIGHT: DimRange = DimRange::new(0.38, 0.40, 0.52, 0.55);
pub const CHAIR_SEAT_WIDTH: DimRange = DimRange::new(0.36, 0.40, 0.50, 0.56);
pub const CHAIR_SEAT_DEPTH: DimRange = DimRange::new(0.34, 0.38, 0.46, 0.50);
/// Backrest panel length along its slope.
pub const CHAIR_BACKREST_HEIGHT: DimRange = DimRange::new(0.26, 0.30, 0.46, 0.54);

// ---- High chairs / stools ----------------------------------------------------------------
/// Seat top above the floor (issue: 0.60–0.80).
pub const HIGH_CHAIR_SEAT_HEIGHT: DimRange = DimRange::new(0.60, 0.63, 0.77, 0.80);
pub const HIGH_CHAIR_SEAT_WIDTH: DimRange = DimRange::new(0.30, 0.34, 0.44, 0.48);
pub const HIGH_CHAIR_SEAT_DEPTH: DimRange = DimRange::new(0.28, 0.32, 0.40, 0.44);
pub const HIGH_CHAIR_BACKREST_HEIGHT: DimRange = DimRange::new(0.14, 0.18, 0.32, 0.38);
/// Top of the footrest ring or stretchers above the floor.
pub const FOOTREST_HEIGHT: Span = Span::new(0.22, 0.34);

// ---- Any chair ---------------------------------------------------------------------------
pub const SEAT_THICKNESS: DimRange = DimRange::new(0.02, 0.03, 0.07, 0.09);
/// Side of a square chair leg.
pub const CHAIR_LEG_THICKNESS: DimRange = DimRange::new(0.020, 0.025, 0.045, 0.060);
pub const CHAIR_LEG_INSET: Span = Span::new(0.0, 0.03);
pub const PEDESTAL_COLUMN_RADIUS: DimRange = DimRange::new(0.018, 0.022, 0.035, 0.042);
pub const PEDESTAL_FOOT_RADIUS: Span = Span::new(0.20, 0.28);
pub const PEDESTAL_FOOT_THICKNESS: Span = Span::new(0.02, 0.04);
pub const BACKREST_THICKNESS: DimRange = DimRange::new(0.015, 0.020, 0.040, 0.050);
/// Backward lean of the backrest from vertical.
pub const BACKREST_TILT_DEG: DimRange = DimRange::new(0.0, 4.0, 14.0, 20.0);
/// Gap between the seat top and the bottom of the backrest panel.
pub const BACKREST_GAP: Span = Span::new(0.0, 0.08);
/// Armrest top above the seat top (issue: 0.18–0.26).
pub const ARMREST_HEIGHT: DimRange = DimRange::new(0.18, 0.19, 0.25, 0.26);
pub const ARMREST_WIDTH: DimRange = DimRange::new(0.035, 0.040, 0.070, 0.080);
pub const ARMREST_BAR_THICKNESS: Span = Span::new(0.02, 0.04);
/// Armrest length as a fraction of the seat depth.
pub const ARMREST_LENGTH_FRACTION: Span = Span::new(0.7, 1.0);

// ---- Desks -------------------------------------------------------------------------------
/// Top surface above the floor (issue: 0.68–0.78).
pub const DESK_TOP_HEIGHT: DimRange = DimRange::new(0.68, 0.70, 0.76, 0.78);
pub const DESK_WIDTH: DimRange = DimRange::new(0.90, 1.00, 1.40, 1.60);
pub const DESK_DEPTH: DimRange = DimRange::new(0.50, 0.55, 0.75, 0.82);
/// Top surface above the floor (issue: 0.95–1.15).
pub const HIGH_DESK_TOP_HEIGHT: DimRange = DimRange::new(0.95, 0.98, 1.12, 1.15);
pub const HIGH_DESK_WIDTH: DimRange = DimRange::new(0.70, 0.80, 1.20, 1.40);
pub const HIGH_DESK_DEPTH: DimRange = DimRange::new(0.45, 0.50, 0.70, 0.80);
pub const DESK_TOP_THICKNESS: DimRange = DimRange::new(0.018, 0.025, 0.040, 0.050);
pub const DESK_LEG_THICKNESS: DimRange = DimRange::new(0.030, 0.040, 0.060, 0.075);
pub const DESK_LEG_INSET: Span = Span::new(0.0, 0.05);
pub const DESK_PANEL_THICKNESS: Span = Span::new(0.016, 0.03);
/// Near edge of the desk in front of a seated spot (z).
pub const DESK_NEAR_EDGE_SEATED: Span = Span::new(0.5, 0.9);
/// Near edge of the desk in front of a standing spot (z).
pub const DESK_NEAR_EDGE_STANDING: Span = Span::new(0.25, 0.35);

// ---- Seat + desk constraints -------------------------------------------------------------
/// The desk top must be at least this far above the seat top.
pub const SEAT_TO_DESK_MIN: f32 = 0.15;
/// Leg-room probe for a seated character: a point this high above the seat top ...
pub const LEG_ROOM_RISE: f32 = 0.15;
/// ... and this far in front of the spot (the thighs) ...
pub const LEG_ROOM_AHEAD: f32 = 0.25;
/// ... must be at least this far from the desk.
pub const LEG_ROOM_CLEARANCE: f32 = 0.12;
/// Gap kept between the front of the chair and the desk's near edge.
pub const CHAIR_DESK_GAP: f32 = 0.02;
/// Sampled chair-desk pairs leave this much room in front of the chair: the motion synthesizer
/// does not move furniture, so the character stands there before sitting down.
pub const STAND_GAP: f32 = 0.38;
/// The same for high desks, where the elbows of a character walking in sideways are at desk
/// height.
pub const STAND_GAP_HIGH: f32 = 0.5;

// ---- Beds --------------------------------------------------------------------------------
/// Mattress top above the floor (issue: 0.40–0.60).
pub const BED_MATTRESS_TOP: DimRange = DimRange::new(0.40, 0.43, 0.57, 0.60);
/// Along X (the long edge the character sits on).
pub const BED_LENGTH: DimRange = DimRange::new(1.80, 1.90, 2.10, 2.20);
/// Along −Z, away from the character.
pub const BED_WIDTH: DimRange = DimRange::new(0.80, 0.90, 1.50, 1.80);
pub const MATTRESS_THICKNESS: DimRange = DimRange::new(0.12, 0.16, 0.26, 0.30);
pub const BED_LEG_HEIGHT: Span = Span::new(0.0, 0.15);
/// Distance from the sitting spot to the mattress's front edge.
pub const BED_EDGE_SETBACK: Span = Span::new(0.15, 0.22);
/// Bed centre along X relative to the spot.
pub const BED_OFFSET_X: Span = Span::new(-0.4, 0.4);
/// Headboard top above the mattress top.
pub const HEADBOARD_HEIGHT: Span = Span::new(0.3, 0.7);
pub const HEADBOARD_THICKNESS: f32 = 0.05;
/// Half width (X) of the bed's Seat rectangle around the spot.
pub const BED_SEAT_HALF_WIDTH: f32 = 0.30;

// ---- Sofas -------------------------------------------------------------------------------
/// Seat cushion top above the floor.
pub const SOFA_SEAT_HEIGHT: DimRange = DimRange::new(0.37, 0.40, 0.46, 0.49);
/// From the back cushion's face to the front edge of the seat.
pub const SOFA_SEAT_DEPTH: DimRange = DimRange::new(0.45, 0.50, 0.60, 0.66);
pub const SOFA_CUSHION_WIDTH: DimRange = DimRange::new(0.50, 0.55, 0.70, 0.78);
pub const SOFA_CUSHION_THICKNESS: DimRange = DimRange::new(0.08, 0.10, 0.16, 0.19);
/// Back top above the seat top.
pub const SOFA_BACK_HEIGHT: DimRange = DimRange::new(0.32, 0.38, 0.50, 0.56);
/// Back frame plus back cushion, front to rear.
pub const SOFA_BACK_THICKNESS: DimRange = DimRange::new(0.16, 0.18, 0.26, 0.30);
/// Arm top above the seat top.
pub const SOFA_ARM_HEIGHT: DimRange = DimRange::new(0.12, 0.16, 0.24, 0.28);
pub const SOFA_ARM_WIDTH: DimRange = DimRange::new(0.10, 0.12, 0.22, 0.26);
/// Distance from the back cushion's face to the sitting spot.
pub const SOFA_SIT_SETBACK: Span = Span::new(0.20, 0.25);
pub const SOFA_BACK_TILT_DEG: Span = Span::new(3.0, 8.0);
pub const SOFA_LEG_HEIGHT: Span = Span::new(0.03, 0.12);

// ---- Whiteboards -------------------------------------------------------------------------
pub const BOARD_WIDTH: DimRange = DimRange::new(0.90, 1.20, 1.80, 2.20);
/// Bottom edge of the writing face (issue: about 0.8).
pub const BOARD_BOTTOM: DimRange = DimRange::new(0.78, 0.85, 0.95, 1.02);
/// Top edge of the writing face (issue: about 2.0).
pub const BOARD_TOP: DimRange = DimRange::new(1.70, 1.80, 1.95, 2.05);
pub const BOARD_THICKNESS: DimRange = DimRange::new(0.012, 0.015, 0.030, 0.040);
pub const BOARD_FRAME_WIDTH: DimRange = DimRange::new(0.015, 0.020, 0.040, 0.050);
/// Writing face in front of the spot (z).
pub const BOARD_DISTANCE: Span = Span::new(0.45, 0.70);
pub const BOARD_POST_THICKNESS: Span = Span::new(0.03, 0.05);
pub const BOARD_FOOT_LENGTH: Span = Span::new(0.45, 0.70);
pub const WALL_THICKNESS: Span = Span::new(0.08, 0.15);
/// How far the wall reaches past the board's frame on each side.
pub const WALL_MARGIN: Span = Span::new(0.3, 1.2);
pub const WALL_HEIGHT: Span = Span::new(2.4, 2.8);
