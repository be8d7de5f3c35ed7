//! Geometry from validated parameters: one closed-box mesh per piece of furniture, in scene
//! coordinates, plus the semantic surfaces on it.

use super::params::{
    BedParams, BoardMount, BoardParams, ChairBase, ChairParams, DeskBase, DeskParams, FOOTREST_BAR,
    LayoutParams, SofaParams, TRAY_DEPTH, TRAY_HEIGHT,
};
use super::ranges::{BED_SEAT_HALF_WIDTH, HEADBOARD_THICKNESS};
use super::shapes::MeshShapes;
use super::{Surface, SurfaceRole};
use crate::scene::{Label, Mesh};
use glam::Vec3;

/// Sides of the round parts (pedestal columns, foot plates, footrest rings).
const CYLINDER_SEGMENTS: u32 = 20;
/// Width of the backrest uprights (capped at a quarter of the seat width).
const BACKREST_UPRIGHT: f32 = 0.03;
/// Side of the bed's and the sofa's legs, and their inset from the footprint's corners.
const SHORT_LEG: f32 = 0.06;
const SHORT_LEG_INSET: f32 = 0.03;
/// Below this a leg is not built.
const MIN_LEG: f32 = 0.005;
/// Gap between neighbouring sofa cushions (half on each side).
const CUSHION_GAP: f32 = 0.01;
/// How far the board's frame stands proud of the writing face, toward the character.
const FRAME_PROUD: f32 = 0.008;
/// How far the board stand's posts rise above the frame.
const POST_CAP: f32 = 0.05;
const BOARD_FOOT_HEIGHT: f32 = 0.04;
/// Height of the back panel of a panel desk (capped at half the leg room).
const DESK_BACK_PANEL: f32 = 0.30;

pub(super) fn build(params: &LayoutParams) -> (Vec<Mesh>, Vec<Surface>) {
    let mut meshes = Vec::new();
    let mut surfaces = Vec::new();
    match params {
        LayoutParams::Chair { chair } => meshes.push(build_chair(chair, &mut surfaces)),
        LayoutParams::ChairDesk { chair, desk }
        | LayoutParams::HighChairHighDesk { chair, desk } => {
            meshes.push(build_chair(chair, &mut surfaces));
            meshes.push(build_desk(desk, &mut surfaces));
        }
        LayoutParams::Desk { desk } | LayoutParams::HighDesk { desk } => {
            meshes.push(build_desk(desk, &mut surfaces))
        }
        LayoutParams::Board { board } => meshes.extend(build_board(board, &mut surfaces)),
        LayoutParams::Bed { bed } => meshes.push(build_bed(bed, &mut surfaces)),
        LayoutParams::Sofa { sofa } => meshes.push(build_sofa(sofa, &mut surfaces)),
        LayoutParams::Empty => {}
    }
    (meshes, surfaces)
}

fn v3(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

/// A box from its centre and half extents.
fn push_centered(m: &mut Mesh, center: Vec3, half: Vec3) {
    m.push_box(center - half, center + half);
}

fn flat(role: SurfaceRole, label: Label, center: Vec3, half_x: f32, half_z: f32) -> Surface {
    Surface {
        role,
        label,
        center,
        normal: Vec3::Y,
        half_u: Vec3::X * half_x,
        half_v: Vec3::Z * half_z,
    }
}

/// Axes of a slab leaning back (toward −Z) by `tilt` radians: along X, up its slope, out of
/// its front face.
fn leaning_axes(tilt: f32) -> [Vec3; 3] {
    let (s, c) = tilt.sin_cos();
    [Vec3::X, v3(0.0, c, -s), v3(0.0, s, c)]
}

fn build_chair(p: &ChairParams, surfaces: &mut Vec<Surface>) -> Mesh {
    let mut m = Mesh::new("chair", Label::Chair);
    let (h, hw, hd) = (p.seat_height, p.seat_width / 2.0, p.seat_depth / 2.0);
    let bottom = h - p.seat_thickness;
    m.push_box(v3(-hw, bottom, -hd), v3(hw, h, hd));
    surfaces.push(flat(
        SurfaceRole::Seat,
        Label::Chair,
        v3(0.0, h, 0.0),
        hw,
        hd,
    ));

    match p.base {
        ChairBase::Posts {
            thickness: t,
            inset,
        } => {
            let (lx, lz) = (hw - inset - t / 2.0, hd - inset - t / 2.0);
            for (sx, sz) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                let c = v3(sx * lx, bottom / 2.0, sz * lz);
                push_centered(&mut m, c, v3(t / 2.0, bottom / 2.0, t / 2.0));
            }
            if let Some(f) = p.footrest_height {
                // Stretchers between the legs on all four sides.
                let bar = (0.6 * t).min(FOOTREST_BAR);
                let y = f - bar / 2.0;
                for s in [-1.0, 1.0] {
                    push_centered(&mut m, v3(0.0, y, s * lz), v3(lx, bar / 2.0, bar / 2.0));
                    push_centered(&mut m, v3(s * lx, y, 0.0), v3(bar / 2.0, bar / 2.0, lz));
                }
            }
        }
        ChairBase::Pedestal {
            column_radius,
            foot_radius,
            foot_thickness,
        } => {
            m.push_cylinder(Vec3::ZERO, foot_radius, foot_thickness, CYLINDER_SEGMENTS);
            m.push_cylinder(
                v3(0.0, foot_thickness, 0.0),
                column_radius,
                bottom - foot_thickness,
                CYLINDER_SEGMENTS,
            );
            if let Some(f) = p.footrest_height {
                let r = (0.8 * foot_radius).max(column_radius + 0.05);
                m.push_cylinder(
                    v3(0.0, f - FOOTREST_BAR, 0.0),
                    r,
                    FOOTREST_BAR,
                    CYLINDER_SEGMENTS,
                );
            }
        }
    }

    if let Some(b) = &p.backrest {
        let tilt = b.tilt_deg.to_radians();
        let axes @ [_, up, out] = leaning_axes(tilt);
        // Mid-thickness of the panel's bottom edge, just behind the seat so the whole seat top
        // stays free.
        let foot = v3(0.0, h + b.gap, -hd - b.thickness / 2.0);
        m.push_oriented_box(
            foot + up * (b.height / 2.0),
            axes,
            v3(hw, b.height / 2.0, b.thickness / 2.0),
        );
        // Two uprights in the panel's plane, from the seat bottom to the panel top.
        let s0 = -(b.gap + p.seat_thickness) / tilt.cos();
        let uw = BACKREST_UPRIGHT.min(p.seat_width / 4.0);
        for sx in [-1.0, 1.0] {
            let c = foot + Vec3::X * (sx * (hw - uw / 2.0)) + up * ((s0 + b.height) / 2.0);
            let half = v3(uw / 2.0, (b.height - s0) / 2.0, 0.4 * b.thickness);
            m.push_oriented_box(c, axes, half);
        }
        surfaces.push(Surface {
            role: SurfaceRole::Backrest,
            label: Label::Chair,
            center: foot + up * (b.height / 2.0) + out * (b.thickness / 2.0),
            normal: out,
            half_u: Vec3::X * hw,
            half_v: up * (b.height / 2.0),
        });
    }

    if let Some(a) = &p.armrests {
        let top = h + a.height;
        let bar_bottom = top - a.bar_thickness;
        let (z0, z1) = (-hd, -hd + a.length);
        let support = 0.6 * a.bar_width;
        for (sx, role) in [
            (1.0, SurfaceRole::ArmrestLeft),
            (-1.0, SurfaceRole::ArmrestRight),
        ] {
            let x = sx * (hw + a.bar_width / 2.0);
            push_centered(
                &mut m,
                v3(x, top - a.bar_thickness / 2.0, (z0 + z1) / 2.0),
                v3(a.bar_width / 2.0, a.bar_thickness / 2.0, a.length / 2.0),
            );
            // A rear and a front support, from the seat bottom up to the bar.
            let sy = (bottom + bar_bottom) / 2.0;
            let half = v3(support / 2.0, (bar_bottom - bottom) / 2.0, support / 2.0);
            for z in [
                z0 + support / 2.0,
                (z1 - support / 2.0 - 0.01).max(z0 + support / 2.0),
            ] {
                push_centered(&mut m, v3(x, sy, z), half);
            }
            surfaces.push(flat(
                role,
                Label::Chair,
                v3(x, top, (z0 + z1) / 2.0),
                a.bar_width / 2.0,
                a.length / 2.0,
            ));
        }
    }
    m
}

fn build_desk(p: &DeskParams, surfaces: &mut Vec<Surface>) -> Mesh {
    let mut m = Mesh::new("desk", Label::Desk);
    let (lo, hi) = p.top_box();
    m.push_box(lo, hi);
    let under = lo.y;
    let hw = p.width / 2.0;
    let (z0, z1) = (lo.z, hi.z);
    match p.base {
        DeskBase::Legs {
            thickness: t,
            inset,
        } => {
            let lx = hw - inset - t / 2.0;
            for x in [-lx, lx] {
                for z in [z0 + inset + t / 2.0, z1 - inset - t / 2.0] {
                    push_centered(
                        &mut m,
                        v3(x, under / 2.0, z),
                        v3(t / 2.0, under / 2.0, t / 2.0),
                    );
                }
            }
        }
        DeskBase::Panels { thickness: t } => {
            let inset = (0.02f32).min(p.depth / 4.0);
            for s in [-1.0, 1.0] {
                let x = s * (hw - t / 2.0);
                m.push_box(
                    v3(x - t / 2.0, 0.0, z0 + inset),
                    v3(x + t / 2.0, under, z1 - inset),
                );
            }
            let back = DESK_BACK_PANEL.min(under / 2.0);
            m.push_box(
                v3(-hw + t, under - back, z1 - inset - t),
                v3(hw - t, under, z1 - inset),
            );
        }
    }
    surfaces.push(flat(
        SurfaceRole::DeskTop,
        Label::Desk,
        v3(0.0, p.top_height, (z0 + z1) / 2.0),
        hw,
        p.depth / 2.0,
    ));
    m
}

fn build_bed(p: &BedParams, surfaces: &mut Vec<Surface>) -> Mesh {
    let mut m = Mesh::new("bed", Label::Bed);
    let (cx, hl) = (p.offset_x, p.length / 2.0);
    let (front, back) = (p.edge_setback, p.edge_setback - p.width);
    let frame_top = p.mattress_top - p.mattress_thickness;
    if p.leg_height > MIN_LEG {
        let (lx, lz) = (
            hl - SHORT_LEG_INSET - SHORT_LEG / 2.0,
            SHORT_LEG_INSET + SHORT_LEG / 2.0,
        );
        for x in [cx - lx, cx + lx] {
            for z in [front - lz, back + lz] {
                let c = v3(x, p.leg_height / 2.0, z);
                push_centered(
                    &mut m,
                    c,
                    v3(SHORT_LEG / 2.0, p.leg_height / 2.0, SHORT_LEG / 2.0),
                );
            }
        }
    }
    m.push_box(
        v3(cx - hl, p.leg_height, back),
        v3(cx + hl, frame_top, front),
    );
    m.push_box(
        v3(cx - hl, frame_top, back),
        v3(cx + hl, p.mattress_top, front),
    );
    if let Some(hh) = p.headboard_height {
        m.push_box(
            v3(cx - hl - HEADBOARD_THICKNESS, 0.0, back),
            v3(cx - hl, p.mattress_top + hh, front),
        );
    }
    surfaces.push(flat(
        SurfaceRole::Seat,
        Label::Bed,
        v3(0.0, p.mattress_top, 0.0),
        BED_SEAT_HALF_WIDTH,
        p.edge_setback,
    ));
    surfaces.push(flat(
        SurfaceRole::BedTop,
        Label::Bed,
        v3(cx, p.mattress_top, (front + back) / 2.0),
        hl,
        p.width / 2.0,
    ));
    m
}

fn build_sofa(p: &SofaParams, surfaces: &mut Vec<Surface>) -> Mesh {
    let mut m = Mesh::new("sofa", Label::Chair);
    let h = p.seat_height;
    let cw = p.cushion_width;
    // Seat cushions span [x0, x1]; the spot's cushion is centred on x = 0.
    let x0 = -(p.sit_index as f32 + 0.5) * cw;
    let x1 = x0 + p.cushion_count as f32 * cw;
    let zb = -p.sit_setback; // back cushions' face at seat level
    let zf = zb + p.seat_depth;
    let bc = p.back_thickness / 2.0; // back cushion thickness
    let zr = zb - p.back_thickness; // rear of the sofa
    let seat_bottom = h - p.cushion_thickness;
    let leg = p.leg_height;
    let (ax0, ax1) = (x0 - p.arm_width, x1 + p.arm_width);

    if leg > MIN_LEG {
        let i = SHORT_LEG_INSET + SHORT_LEG / 2.0;
        for x in [ax0 + i, ax1 - i] {
            for z in [zr + i, zf - i] {
                push_centered(
                    &mut m,
                    v3(x, leg / 2.0, z),
                    v3(SHORT_LEG / 2.0, leg / 2.0, SHORT_LEG / 2.0),
                );
            }
        }
    }
    m.push_box(v3(x0, leg, zr), v3(x1, seat_bottom, zf)); // base
    m.push_box(v3(x0, leg, zr), v3(x1, h + p.back_height, zb - bc)); // back frame
    let arm_top = h + p.arm_height;
    m.push_box(v3(ax0, leg, zr), v3(x0, arm_top, zf));
    m.push_box(v3(x1, leg, zr), v3(ax1, arm_top, zf));

    let tilt = p.back_tilt_deg.to_radians();
    let axes @ [_, up, out] = leaning_axes(tilt);
    let len = p.back_cushion_length();
    let half_w = cw / 2.0 - CUSHION_GAP / 2.0;
    for i in 0..p.cushion_count {
        let xc = x0 + (i as f32 + 0.5) * cw;
        m.push_box(
            v3(xc - half_w, seat_bottom, zb - bc),
            v3(xc + half_w, h, zf),
        );
        let foot = v3(xc, h, zb - bc / 2.0);
        m.push_oriented_box(
            foot + up * (len / 2.0),
            axes,
            v3(half_w, len / 2.0, bc / 2.0),
        );
    }

    let foot = v3(0.0, h, zb - bc / 2.0);
    surfaces.push(flat(
        SurfaceRole::Seat,
        Label::Chair,
        v3(0.0, h, 0.0),
        cw / 2.0 - 0.02,
        p.sit_setback.min(p.seat_depth - p.sit_setback),
    ));
    surfaces.push(Surface {
        role: SurfaceRole::Backrest,
        label: Label::Chair,
        center: foot + up * (len / 2.0) + out * (bc / 2.0),
        normal: out,
        half_u: Vec3::X * half_w,
        half_v: up * (len / 2.0),
    });
    let zc = (zr + zf) / 2.0;
    let ha = p.arm_width / 2.0;
    surfaces.push(flat(
        SurfaceRole::ArmrestLeft,
        Label::Chair,
        v3(x1 + ha, arm_top, zc),
        ha,
        (zf - zr) / 2.0,
    ));
    surfaces.push(flat(
        SurfaceRole::ArmrestRight,
        Label::Chair,
        v3(x0 - ha, arm_top, zc),
        ha,
        (zf - zr) / 2.0,
    ));
    m
}

fn build_board(p: &BoardParams, surfaces: &mut Vec<Surface>) -> Vec<Mesh> {
    let mut m = Mesh::new("board", Label::Board);
    let (z, th, fw) = (p.distance, p.thickness, p.frame_width);
    let (hw, b, t) = (p.width / 2.0, p.bottom, p.top);
    m.push_box(v3(-hw, b, z), v3(hw, t, z + th));
    // Frame around the writing face, standing a little proud of it.
    let (fz0, fz1) = (z - FRAME_PROUD, z + th);
    m.push_box(v3(-hw - fw, t, fz0), v3(hw + fw, t + fw, fz1));
    m.push_box(v3(-hw - fw, b - fw, fz0), v3(hw + fw, b, fz1));
    m.push_box(v3(-hw - fw, b, fz0), v3(-hw, t, fz1));
    m.push_box(v3(hw, b, fz0), v3(hw + fw, t, fz1));
    if p.tray {
        let y = b - fw;
        m.push_box(
            v3(-0.6 * hw, y - TRAY_HEIGHT, z - TRAY_DEPTH),
            v3(0.6 * hw, y, fz1),
        );
    }
    let mut meshes = Vec::new();
    match p.mount {
        BoardMount::Stand {
            post_thickness: pt,
            foot_length: fl,
        } => {
            let zc = z + th / 2.0;
            let post_top = t + fw + POST_CAP;
            for s in [-1.0, 1.0] {
                let x = s * (hw + fw + pt / 2.0);
                push_centered(
                    &mut m,
                    v3(x, post_top / 2.0, zc),
                    v3(pt / 2.0, post_top / 2.0, pt / 2.0),
                );
                push_centered(
                    &mut m,
                    v3(x, BOARD_FOOT_HEIGHT / 2.0, zc),
                    v3(pt / 2.0, BOARD_FOOT_HEIGHT / 2.0, fl / 2.0),
                );
            }
        }
        BoardMount::Wall {
            margin,
            height,
            thickness,
        } => {
            let x = hw + fw + margin;
            meshes.push(Mesh::cuboid(
                "board_wall",
                Label::Board,
                v3(-x, 0.0, z + th),
                v3(x, height, z + th + thickness),
            ));
        }
    }
    meshes.insert(0, m);
    surfaces.push(Surface {
        role: SurfaceRole::BoardFace,
        label: Label::Board,
        center: v3(0.0, (b + t) / 2.0, z),
        normal: Vec3::NEG_Z,
        half_u: Vec3::X * hw,
        half_v: Vec3::Y * ((t - b) / 2.0),
    });
    meshes
}
