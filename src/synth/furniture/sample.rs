//! Drawing layout parameters for a split. Shape dimensions come from the `DimRange`s of
//! `ranges` (test: outside the train ranges); placements and details from the `Span`s.

use super::params::{
    ArmrestParams, BackrestParams, BedParams, BoardMount, BoardParams, ChairBase, ChairClass,
    ChairParams, DeskBase, DeskParams, FOOTREST_BAR, LayoutParams, SofaParams, leg_room,
};
use super::ranges::*;
use super::{LayoutKind, Split};
use rand::Rng;

/// Margin kept inside the hard limits the sampler works to.
const MARGIN: f32 = 0.005;

impl LayoutParams {
    /// Draw the dimensions of a `kind` layout for `split`. The result always validates.
    pub fn sample(kind: LayoutKind, split: Split, rng: &mut impl Rng) -> LayoutParams {
        match kind {
            LayoutKind::Chair => {
                let class = if chance(rng, 0.3) {
                    ChairClass::High
                } else {
                    ChairClass::Standard
                };
                LayoutParams::Chair {
                    chair: sample_chair(class, split, rng, f32::INFINITY),
                }
            }
            LayoutKind::ChairDesk => {
                let (chair, desk) = sample_seated_desk(ChairClass::Standard, split, rng);
                LayoutParams::ChairDesk { chair, desk }
            }
            LayoutKind::HighChairHighDesk => {
                let (chair, desk) = sample_seated_desk(ChairClass::High, split, rng);
                LayoutParams::HighChairHighDesk { chair, desk }
            }
            LayoutKind::Desk => LayoutParams::Desk {
                desk: sample_desk(false, split, rng, DESK_NEAR_EDGE_STANDING),
            },
            LayoutKind::HighDesk => LayoutParams::HighDesk {
                desk: sample_desk(true, split, rng, DESK_NEAR_EDGE_STANDING),
            },
            LayoutKind::Board => LayoutParams::Board {
                board: sample_board(split, rng),
            },
            LayoutKind::Bed => LayoutParams::Bed {
                bed: sample_bed(split, rng),
            },
            LayoutKind::Sofa => LayoutParams::Sofa {
                sofa: sample_sofa(split, rng),
            },
            LayoutKind::Empty => LayoutParams::Empty,
        }
    }
}

/// The seat-height range a chair class draws from.
pub fn seat_height_range(class: ChairClass) -> DimRange {
    match class {
        ChairClass::Standard => CHAIR_SEAT_HEIGHT,
        ChairClass::High => HIGH_CHAIR_SEAT_HEIGHT,
    }
}

/// The top-height range a desk draws from.
pub fn desk_top_range(high: bool) -> DimRange {
    if high {
        HIGH_DESK_TOP_HEIGHT
    } else {
        DESK_TOP_HEIGHT
    }
}

fn sample_chair(class: ChairClass, split: Split, rng: &mut impl Rng, max_seat: f32) -> ChairParams {
    let high = class == ChairClass::High;
    let (width, depth, back_height) = if high {
        (
            HIGH_CHAIR_SEAT_WIDTH,
            HIGH_CHAIR_SEAT_DEPTH,
            HIGH_CHAIR_BACKREST_HEIGHT,
        )
    } else {
        (CHAIR_SEAT_WIDTH, CHAIR_SEAT_DEPTH, CHAIR_BACKREST_HEIGHT)
    };
    let seat_height = seat_height_range(class).sample_below(split, rng, max_seat);
    let seat_width = width.sample(split, rng);
    let seat_depth = depth.sample(split, rng);
    let seat_thickness = SEAT_THICKNESS.sample(split, rng);
    let pedestal = chance(rng, if high { 0.35 } else { 0.2 });
    let base = if pedestal {
        ChairBase::Pedestal {
            column_radius: PEDESTAL_COLUMN_RADIUS.sample(split, rng),
            foot_radius: PEDESTAL_FOOT_RADIUS.sample(rng),
            foot_thickness: PEDESTAL_FOOT_THICKNESS.sample(rng),
        }
    } else {
        ChairBase::Posts {
            thickness: CHAIR_LEG_THICKNESS.sample(split, rng),
            inset: CHAIR_LEG_INSET.sample(rng),
        }
    };
    let footrest_height = (high && chance(rng, 0.85)).then(|| {
        let floor = match base {
            ChairBase::Pedestal { foot_thickness, .. } => foot_thickness,
            ChairBase::Posts { .. } => 0.0,
        };
        let lo = (floor + FOOTREST_BAR + MARGIN).max(FOOTREST_HEIGHT.lo);
        let hi = (seat_height - seat_thickness - FOOTREST_BAR - MARGIN).min(FOOTREST_HEIGHT.hi);
        Span::new(lo, hi.max(lo)).sample(rng)
    });
    let backrest = chance(rng, if high { 0.4 } else { 0.8 }).then(|| BackrestParams {
        height: back_height.sample(split, rng),
        thickness: BACKREST_THICKNESS.sample(split, rng),
        tilt_deg: BACKREST_TILT_DEG.sample(split, rng),
        gap: BACKREST_GAP.sample(rng),
    });
    let armrests = chance(rng, if high { 0.1 } else { 0.4 }).then(|| ArmrestParams {
        height: ARMREST_HEIGHT.sample(split, rng),
        bar_width: ARMREST_WIDTH.sample(split, rng),
        bar_thickness: ARMREST_BAR_THICKNESS.sample(rng),
        length: ARMREST_LENGTH_FRACTION.sample(rng) * seat_depth,
    });
    ChairParams {
        class,
        seat_height,
        seat_width,
        seat_depth,
        seat_thickness,
        base,
        footrest_height,
        backrest,
        armrests,
    }
}

fn sample_desk(high: bool, split: Split, rng: &mut impl Rng, near: Span) -> DeskParams {
    let (width, depth) = if high {
        (HIGH_DESK_WIDTH, HIGH_DESK_DEPTH)
    } else {
        (DESK_WIDTH, DESK_DEPTH)
    };
    let top_height = desk_top_range(high).sample(split, rng);
    let width = width.sample(split, rng);
    let depth = depth.sample(split, rng);
    let top_thickness = DESK_TOP_THICKNESS.sample(split, rng);
    let near_edge = near.sample(rng);
    let base = if chance(rng, 0.7) {
        DeskBase::Legs {
            thickness: DESK_LEG_THICKNESS.sample(split, rng),
            inset: DESK_LEG_INSET.sample(rng),
        }
    } else {
        DeskBase::Panels {
            thickness: DESK_PANEL_THICKNESS.sample(rng),
        }
    };
    DeskParams {
        top_height,
        width,
        depth,
        top_thickness,
        near_edge,
        base,
    }
}

/// A chair and the desk in front of it: the seat at least `SEAT_TO_DESK_MIN` below the desk
/// top, the desk clear of the chair and of the seated character's thighs.
fn sample_seated_desk(
    class: ChairClass,
    split: Split,
    rng: &mut impl Rng,
) -> (ChairParams, DeskParams) {
    let high = class == ChairClass::High;
    let mut desk = sample_desk(high, split, rng, DESK_NEAR_EDGE_SEATED);
    let max_seat = desk.top_height - SEAT_TO_DESK_MIN - MARGIN;
    let chair = sample_chair(class, split, rng, max_seat);
    // Nearest edge that clears the chair and leaves leg room: the probe sits at z =
    // LEG_ROOM_AHEAD, so the edge must be far enough ahead of it given the vertical gap.
    let (lo, hi) = desk.top_box();
    let probe_y = chair.seat_height + LEG_ROOM_RISE;
    let dy = (lo.y - probe_y).max(probe_y - hi.y).max(0.0);
    let clearance = LEG_ROOM_CLEARANCE + MARGIN;
    let dz = (clearance * clearance - dy * dy).max(0.0).sqrt();
    let min_edge = (LEG_ROOM_AHEAD + dz)
        .max(chair.front_z() + if high { STAND_GAP_HIGH } else { STAND_GAP })
        .max(DESK_NEAR_EDGE_SEATED.lo);
    // Standing room varies a little above the minimum.
    desk.near_edge = Span::new(min_edge, min_edge + 0.08).sample(rng);
    debug_assert!(leg_room(&chair, &desk) >= LEG_ROOM_CLEARANCE);
    (chair, desk)
}

fn sample_bed(split: Split, rng: &mut impl Rng) -> BedParams {
    let mattress_top = BED_MATTRESS_TOP.sample(split, rng);
    let length = BED_LENGTH.sample(split, rng);
    let width = BED_WIDTH.sample(split, rng);
    let mattress_thickness = MATTRESS_THICKNESS.sample(split, rng);
    let max_leg = mattress_top - mattress_thickness - 0.06;
    let leg_height = BED_LEG_HEIGHT.sample(rng).min(max_leg).max(0.0);
    let edge_setback = BED_EDGE_SETBACK.sample(rng);
    let offset_x = BED_OFFSET_X.sample(rng);
    let headboard_height = chance(rng, 0.8).then(|| HEADBOARD_HEIGHT.sample(rng));
    BedParams {
        mattress_top,
        length,
        width,
        mattress_thickness,
        leg_height,
        edge_setback,
        offset_x,
        headboard_height,
    }
}

fn sample_sofa(split: Split, rng: &mut impl Rng) -> SofaParams {
    let seat_height = SOFA_SEAT_HEIGHT.sample(split, rng);
    let seat_depth = SOFA_SEAT_DEPTH.sample(split, rng);
    let cushion_count = match (unit(rng) * 5.0) as u32 {
        0 => 1,
        1 | 2 => 2,
        _ => 3,
    };
    let sit_index = ((unit(rng) * cushion_count as f32) as u32).min(cushion_count - 1);
    SofaParams {
        seat_height,
        seat_depth,
        cushion_count,
        cushion_width: SOFA_CUSHION_WIDTH.sample(split, rng),
        cushion_thickness: SOFA_CUSHION_THICKNESS.sample(split, rng),
        sit_index,
        sit_setback: SOFA_SIT_SETBACK.sample(rng),
        back_height: SOFA_BACK_HEIGHT.sample(split, rng),
        back_thickness: SOFA_BACK_THICKNESS.sample(split, rng),
        back_tilt_deg: SOFA_BACK_TILT_DEG.sample(rng),
        arm_height: SOFA_ARM_HEIGHT.sample(split, rng),
        arm_width: SOFA_ARM_WIDTH.sample(split, rng),
        leg_height: SOFA_LEG_HEIGHT.sample(rng),
    }
}

fn sample_board(split: Split, rng: &mut impl Rng) -> BoardParams {
    let distance = BOARD_DISTANCE.sample(rng);
    let width = BOARD_WIDTH.sample(split, rng);
    let bottom = BOARD_BOTTOM.sample(split, rng);
    let top = BOARD_TOP.sample(split, rng);
    let thickness = BOARD_THICKNESS.sample(split, rng);
    let frame_width = BOARD_FRAME_WIDTH.sample(split, rng);
    let tray = chance(rng, 0.6);
    let mount = if chance(rng, 0.5) {
        BoardMount::Stand {
            post_thickness: BOARD_POST_THICKNESS.sample(rng),
            foot_length: BOARD_FOOT_LENGTH.sample(rng),
        }
    } else {
        BoardMount::Wall {
            margin: WALL_MARGIN.sample(rng),
            height: WALL_HEIGHT.sample(rng).max(top + frame_width),
            thickness: WALL_THICKNESS.sample(rng),
        }
    };
    BoardParams {
        distance,
        width,
        bottom,
        top,
        thickness,
        frame_width,
        tray,
        mount,
    }
}
