use super::ranges::*;
use super::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::collections::HashMap;

const SEEDS: u64 = 24;

fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Every (kind, split, seed) layout the tests look at.
fn all_layouts() -> impl Iterator<Item = (LayoutKind, Split, u64, Layout)> {
    LayoutKind::ALL.into_iter().flat_map(|kind| {
        Split::ALL.into_iter().flat_map(move |split| {
            (0..SEEDS).map(move |seed| {
                (
                    kind,
                    split,
                    seed,
                    Layout::sample(kind, split, &mut rng(seed)),
                )
            })
        })
    })
}

fn roles(kind: LayoutKind) -> &'static [SurfaceRole] {
    use SurfaceRole::*;
    match kind {
        LayoutKind::Chair => &[Seat],
        LayoutKind::ChairDesk | LayoutKind::HighChairHighDesk => &[Seat, DeskTop],
        LayoutKind::Desk | LayoutKind::HighDesk => &[DeskTop],
        LayoutKind::Board => &[BoardFace],
        LayoutKind::Bed => &[Seat, BedTop],
        LayoutKind::Sofa => &[Seat, Backrest, ArmrestLeft, ArmrestRight],
        LayoutKind::Empty => &[],
    }
}

#[test]
fn every_layout_builds_a_scene_with_its_surfaces() {
    for (kind, split, seed, layout) in all_layouts() {
        let what = format!("{kind} {split:?} seed {seed}");
        assert_eq!(layout.kind, kind, "{what}");
        assert_eq!(layout.params.kind(), kind, "{what}");
        let scene = layout.scene().unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(scene.stats().degenerate_skipped, 0, "{what}");
        assert_eq!(
            layout.meshes.is_empty(),
            kind == LayoutKind::Empty,
            "{what}"
        );
        for &role in roles(kind) {
            assert!(layout.surface(role).is_some(), "{what}: no {role:?}");
        }
        assert_eq!(
            kind.is_seated(),
            layout.surface(SurfaceRole::Seat).is_some(),
            "{what}"
        );
        if kind == LayoutKind::Empty {
            assert!(layout.surfaces.is_empty());
            assert!(scene.bounds().is_none());
        }
    }
}

#[test]
fn surfaces_lie_on_the_mesh() {
    for (kind, split, seed, layout) in all_layouts() {
        let scene = layout.scene().unwrap();
        for s in &layout.surfaces {
            let what = format!("{kind} {split:?} seed {seed} {:?}", s.role);
            assert!(
                (s.normal.length() - 1.0).abs() < 1e-5,
                "{what}: normal not unit"
            );
            assert!(
                s.half_u.dot(s.normal).abs() < 1e-5,
                "{what}: half_u not in plane"
            );
            assert!(
                s.half_v.dot(s.normal).abs() < 1e-5,
                "{what}: half_v not in plane"
            );
            assert!(
                s.half_u.dot(s.half_v).abs() < 1e-5,
                "{what}: axes not perpendicular"
            );
            assert!(
                s.half_u.length() > 0.01 && s.half_v.length() > 0.01,
                "{what}"
            );
            for (a, b) in [
                (0.0, 0.0),
                (-0.9, -0.9),
                (0.9, -0.9),
                (0.9, 0.9),
                (-0.9, 0.9),
            ] {
                let p = s.point(a, b);
                let hit = scene
                    .cast_ray(p + s.normal * 0.3, -s.normal)
                    .unwrap_or_else(|| panic!("{what} ({a}, {b}): ray missed"));
                assert!(
                    (hit.point - p).length() < 0.01,
                    "{what} ({a}, {b}): hit {} instead of {p}",
                    hit.point
                );
                assert_eq!(hit.label, s.label, "{what} ({a}, {b})");
            }
        }
    }
}

/// The split-drawn headline dimensions of a layout, with their ranges.
fn headline_dims(params: &LayoutParams) -> Vec<(&'static str, f32, DimRange)> {
    let chair = |c: &ChairParams| ("seat_height", c.seat_height, seat_height_range(c.class));
    match params {
        LayoutParams::Chair { chair: c } => vec![chair(c)],
        LayoutParams::ChairDesk { chair: c, desk } => {
            vec![
                chair(c),
                ("desk.top_height", desk.top_height, DESK_TOP_HEIGHT),
            ]
        }
        LayoutParams::HighChairHighDesk { chair: c, desk } => vec![
            chair(c),
            ("desk.top_height", desk.top_height, HIGH_DESK_TOP_HEIGHT),
        ],
        LayoutParams::Desk { desk } => vec![
            ("desk.top_height", desk.top_height, DESK_TOP_HEIGHT),
            ("desk.width", desk.width, DESK_WIDTH),
            ("desk.depth", desk.depth, DESK_DEPTH),
        ],
        LayoutParams::HighDesk { desk } => vec![
            ("desk.top_height", desk.top_height, HIGH_DESK_TOP_HEIGHT),
            ("desk.width", desk.width, HIGH_DESK_WIDTH),
        ],
        LayoutParams::Board { board } => vec![
            ("board.bottom", board.bottom, BOARD_BOTTOM),
            ("board.top", board.top, BOARD_TOP),
            ("board.width", board.width, BOARD_WIDTH),
        ],
        LayoutParams::Bed { bed } => vec![
            ("bed.mattress_top", bed.mattress_top, BED_MATTRESS_TOP),
            ("bed.length", bed.length, BED_LENGTH),
            ("bed.width", bed.width, BED_WIDTH),
        ],
        LayoutParams::Sofa { sofa } => vec![
            ("sofa.seat_height", sofa.seat_height, SOFA_SEAT_HEIGHT),
            ("sofa.seat_depth", sofa.seat_depth, SOFA_SEAT_DEPTH),
        ],
        LayoutParams::Empty => vec![],
    }
}

#[test]
fn shape_dimensions_follow_the_split() {
    for (kind, split, seed, layout) in all_layouts() {
        for (name, value, range) in headline_dims(&layout.params) {
            let what = format!("{kind} {split:?} seed {seed}: {name} = {value}");
            assert!(
                range.contains(split, value),
                "{what} not in {split:?} range {range:?}"
            );
            if split == Split::Test {
                assert!(!range.in_train(value), "{what} inside the train range");
            }
        }
        // The seat surface is at the sampled seat height.
        if let Some(seat) = layout.surface(SurfaceRole::Seat) {
            let h = match &layout.params {
                LayoutParams::Chair { chair }
                | LayoutParams::ChairDesk { chair, .. }
                | LayoutParams::HighChairHighDesk { chair, .. } => chair.seat_height,
                LayoutParams::Bed { bed } => bed.mattress_top,
                LayoutParams::Sofa { sofa } => sofa.seat_height,
                _ => unreachable!(),
            };
            assert_eq!(seat.center, Vec3::new(0.0, h, 0.0), "{kind} seed {seed}");
        }
    }
}

#[test]
fn both_splits_see_both_ends_of_their_ranges() {
    // Over enough seeds the test split draws from both outer bands.
    let (mut low, mut high) = (false, false);
    for seed in 0..64 {
        let p = LayoutParams::sample(LayoutKind::Bed, Split::Test, &mut rng(seed));
        let LayoutParams::Bed { bed } = p else {
            unreachable!()
        };
        low |= bed.mattress_top < BED_MATTRESS_TOP.train_lo;
        high |= bed.mattress_top > BED_MATTRESS_TOP.train_hi;
    }
    assert!(low && high);
}

#[test]
fn sampled_params_always_validate() {
    // Cheap (no geometry), so many more seeds than the scene tests.
    for kind in LayoutKind::ALL {
        for split in Split::ALL {
            let mut g = rng(1000);
            for i in 0..400 {
                let p = LayoutParams::sample(kind, split, &mut g);
                if let Err(e) = p.validate() {
                    panic!("{kind} {split:?} draw {i}: {e}\n{p:?}");
                }
                for (name, value, range) in headline_dims(&p) {
                    assert!(
                        range.contains(split, value),
                        "{kind} {split:?} {name} = {value}"
                    );
                }
            }
        }
    }
}

#[test]
fn sample_below_keeps_to_the_cap_and_the_bands() {
    let r = CHAIR_SEAT_HEIGHT;
    let mut g = rng(7);
    for _ in 0..500 {
        let t = r.sample_below(Split::Test, &mut g, 0.53);
        assert!(r.in_test(t) && t <= 0.53, "{t}");
        let v = r.sample_below(Split::Train, &mut g, 0.45);
        assert!(r.in_train(v) && v <= 0.45, "{v}");
        assert!(r.in_test(r.sample(Split::Test, &mut g)));
    }
}

#[test]
fn sampling_is_deterministic() {
    for kind in LayoutKind::ALL {
        for split in Split::ALL {
            for seed in 0..4 {
                let a = Layout::sample(kind, split, &mut rng(seed));
                let b = Layout::sample(kind, split, &mut rng(seed));
                assert_eq!(a.params, b.params);
                assert_eq!(a.surfaces, b.surfaces);
                assert_eq!(a.meshes.len(), b.meshes.len());
                for (ma, mb) in a.meshes.iter().zip(&b.meshes) {
                    assert_eq!(ma.name, mb.name);
                    assert_eq!(ma.label, mb.label);
                    assert_eq!(ma.triangles, mb.triangles);
                    let bits = |m: &Mesh| -> Vec<[u32; 3]> {
                        m.positions
                            .iter()
                            .map(|p| p.to_array().map(f32::to_bits))
                            .collect()
                    };
                    assert_eq!(bits(ma), bits(mb));
                }
                assert_eq!(a.scene().unwrap().id(), b.scene().unwrap().id());
            }
        }
    }
    // Different seeds give different furniture.
    let a = LayoutParams::sample(LayoutKind::ChairDesk, Split::Train, &mut rng(1));
    let b = LayoutParams::sample(LayoutKind::ChairDesk, Split::Train, &mut rng(2));
    assert_ne!(a, b);
}

#[test]
fn sampled_values_are_pinned_for_a_seed() {
    // Guards the platform- and version-stable draw (ChaCha8 + `ranges::unit`): if these change,
    // every dataset drawn from a seed changes with them.
    let p = LayoutParams::sample(LayoutKind::Bed, Split::Train, &mut rng(42));
    let LayoutParams::Bed { bed } = p else {
        unreachable!()
    };
    let bits = [bed.mattress_top, bed.length, bed.width].map(f32::to_bits);
    assert_eq!(bits, [1057391848, 1074119542, 1066666116], "{bed:?}");
}

#[test]
fn params_round_trip_through_json() {
    for (kind, split, seed, layout) in all_layouts() {
        let json = serde_json::to_string(&layout.params).unwrap();
        let back: LayoutParams = serde_json::from_str(&json)
            .unwrap_or_else(|e| panic!("{kind} {split:?} seed {seed}: {e}\n{json}"));
        assert_eq!(back, layout.params, "{json}");
        let rebuilt = Layout::from_params(back).unwrap();
        assert_eq!(rebuilt.surfaces, layout.surfaces);
    }
    let empty = serde_json::to_string(&LayoutParams::Empty).unwrap();
    assert_eq!(empty, r#"{"kind":"empty"}"#);
}

fn sampled(kind: LayoutKind) -> LayoutParams {
    LayoutParams::sample(kind, Split::Train, &mut rng(3))
}

fn chair_desk() -> (ChairParams, DeskParams) {
    match sampled(LayoutKind::ChairDesk) {
        LayoutParams::ChairDesk { chair, desk } => (chair, desk),
        _ => unreachable!(),
    }
}

#[test]
fn impossible_parameters_are_rejected_by_name() {
    let (chair, desk) = chair_desk();
    let cd = |f: &dyn Fn(&mut ChairParams, &mut DeskParams)| {
        let (mut c, mut d) = (chair.clone(), desk.clone());
        f(&mut c, &mut d);
        LayoutParams::ChairDesk { chair: c, desk: d }
    };
    let LayoutParams::Board { board } = sampled(LayoutKind::Board) else {
        unreachable!()
    };
    let LayoutParams::Bed { bed } = sampled(LayoutKind::Bed) else {
        unreachable!()
    };
    let LayoutParams::Sofa { sofa } = sampled(LayoutKind::Sofa) else {
        unreachable!()
    };
    let armrests = ArmrestParams {
        height: 0.2,
        bar_width: 0.05,
        bar_thickness: 0.03,
        length: 0.3,
    };
    let cases: Vec<(LayoutParams, &str)> = vec![
        (cd(&|c, _| c.seat_height = f32::NAN), "chair.seat_height"),
        (cd(&|c, _| c.seat_height = -0.4), "chair.seat_height"),
        (cd(&|c, _| c.seat_width = 0.0), "chair.seat_width"),
        (cd(&|c, _| c.seat_depth = -0.1), "chair.seat_depth"),
        (cd(&|c, _| c.seat_thickness = 1.0), "chair.seat_thickness"),
        (
            cd(&|c, _| {
                c.base = ChairBase::Posts {
                    thickness: -0.03,
                    inset: 0.0,
                }
            }),
            "chair.base.thickness",
        ),
        (
            cd(&|c, _| {
                c.base = ChairBase::Posts {
                    thickness: 0.3,
                    inset: 0.0,
                }
            }),
            "chair.base.thickness",
        ),
        (
            cd(&|c, _| {
                c.base = ChairBase::Pedestal {
                    column_radius: 0.03,
                    foot_radius: 0.02,
                    foot_thickness: 0.03,
                }
            }),
            "chair.base.foot_radius",
        ),
        (
            cd(&|c, _| c.footrest_height = Some(2.0)),
            "chair.footrest_height",
        ),
        (
            cd(&|c, _| {
                c.armrests = Some(ArmrestParams {
                    height: -0.05,
                    ..armrests
                })
            }),
            "chair.armrests.height",
        ),
        (
            cd(&|c, _| {
                c.armrests = Some(ArmrestParams {
                    length: 5.0,
                    ..armrests
                })
            }),
            "chair.armrests.length",
        ),
        (
            cd(&|c, _| {
                c.backrest = Some(BackrestParams {
                    height: 0.4,
                    thickness: 0.03,
                    tilt_deg: 60.0,
                    gap: 0.0,
                })
            }),
            "chair.backrest.tilt_deg",
        ),
        (
            cd(&|_, d| d.top_height = chair.seat_height + 0.05),
            "desk.top_height",
        ),
        (cd(&|_, d| d.width = -1.0), "desk.width"),
        (
            cd(&|_, d| d.top_thickness = f32::INFINITY),
            "desk.top_thickness",
        ),
        (cd(&|_, d| d.near_edge = 0.0), "desk.near_edge"),
        (
            cd(&|c, d| {
                // Thighs at the height of the desk top, 1 cm short of its edge.
                c.seat_height = d.top_height - SEAT_TO_DESK_MIN - 0.01;
                d.near_edge = LEG_ROOM_AHEAD + 0.01;
            }),
            "desk.near_edge",
        ),
        (
            LayoutParams::Board {
                board: BoardParams {
                    bottom: 1.9,
                    top: 1.2,
                    ..board.clone()
                },
            },
            "board.bottom",
        ),
        (
            LayoutParams::Board {
                board: BoardParams {
                    width: 0.0,
                    ..board.clone()
                },
            },
            "board.width",
        ),
        (
            LayoutParams::Board {
                board: BoardParams {
                    distance: -0.5,
                    ..board.clone()
                },
            },
            "board.distance",
        ),
        (
            LayoutParams::Board {
                board: BoardParams {
                    mount: BoardMount::Wall {
                        margin: 0.5,
                        height: 1.0,
                        thickness: 0.1,
                    },
                    ..board.clone()
                },
            },
            "board.mount.height",
        ),
        (
            LayoutParams::Bed {
                bed: BedParams {
                    mattress_thickness: 0.9,
                    ..bed.clone()
                },
            },
            "bed.mattress_thickness",
        ),
        (
            LayoutParams::Bed {
                bed: BedParams {
                    leg_height: -0.1,
                    ..bed.clone()
                },
            },
            "bed.leg_height",
        ),
        (
            LayoutParams::Bed {
                bed: BedParams {
                    offset_x: 3.0,
                    ..bed.clone()
                },
            },
            "bed.offset_x",
        ),
        (
            LayoutParams::Sofa {
                sofa: SofaParams {
                    sit_index: 9,
                    ..sofa.clone()
                },
            },
            "sofa.sit_index",
        ),
        (
            LayoutParams::Sofa {
                sofa: SofaParams {
                    cushion_count: 0,
                    ..sofa.clone()
                },
            },
            "sofa.cushion_count",
        ),
        (
            LayoutParams::Sofa {
                sofa: SofaParams {
                    arm_height: -0.1,
                    ..sofa.clone()
                },
            },
            "sofa.arm_height",
        ),
        (
            LayoutParams::Sofa {
                sofa: SofaParams {
                    seat_depth: f32::NAN,
                    ..sofa.clone()
                },
            },
            "sofa.seat_depth",
        ),
    ];
    for (params, name) in cases {
        let err = Layout::from_params(params.clone())
            .map(|_| ())
            .expect_err(&format!("{name}: accepted {params:?}"));
        assert_eq!(err.param(), name, "{err}");
        assert!(
            err.to_string().contains(name),
            "message does not name {name}: {err}"
        );
    }
    // The unmodified parameters are fine.
    assert!(Layout::from_params(cd(&|_, _| {})).is_ok());
}

#[test]
fn seat_above_desk_reads_clearly() {
    let (chair, desk) = chair_desk();
    let err = Layout::from_params(LayoutParams::ChairDesk {
        desk: DeskParams {
            top_height: chair.seat_height,
            ..desk
        },
        chair,
    })
    .unwrap_err();
    assert!(matches!(err, FurnitureError::SeatAboveDesk { .. }), "{err}");
    assert!(err.to_string().contains("chair.seat_height"), "{err}");
}

#[test]
fn desk_is_above_and_in_front_of_the_seat() {
    for (kind, split, seed, layout) in all_layouts() {
        if !matches!(kind, LayoutKind::ChairDesk | LayoutKind::HighChairHighDesk) {
            continue;
        }
        let what = format!("{kind} {split:?} seed {seed}");
        let seat = layout.surface(SurfaceRole::Seat).unwrap();
        let top = layout.surface(SurfaceRole::DeskTop).unwrap();
        assert!(top.center.y >= seat.center.y + SEAT_TO_DESK_MIN, "{what}");
        assert!(top.center.z > seat.center.z, "{what}");
        let near = top.center.z - top.half_v.z.abs();
        assert!(
            (DESK_NEAR_EDGE_SEATED.lo..=DESK_NEAR_EDGE_SEATED.hi).contains(&near),
            "{what}: near edge {near}"
        );
        // The chair ends before the desk starts.
        let chair_max_z = layout.meshes[0]
            .positions
            .iter()
            .map(|p| p.z)
            .fold(f32::MIN, f32::max);
        assert!(
            chair_max_z < near,
            "{what}: chair reaches {chair_max_z}, desk starts {near}"
        );
    }
}

#[test]
fn standing_desks_and_boards_are_in_reach() {
    for (kind, split, seed, layout) in all_layouts() {
        let what = format!("{kind} {split:?} seed {seed}");
        if matches!(kind, LayoutKind::Desk | LayoutKind::HighDesk) {
            let top = layout.surface(SurfaceRole::DeskTop).unwrap();
            let near = top.center.z - top.half_v.z.abs();
            assert!((0.25..=0.35).contains(&near), "{what}: {near}");
        }
        if kind == LayoutKind::Board {
            let face = layout.surface(SurfaceRole::BoardFace).unwrap();
            assert!((0.45..=0.70).contains(&face.center.z), "{what}");
            assert_eq!(face.normal, Vec3::NEG_Z);
            let (bottom, top) = (face.point(0.0, -1.0).y, face.point(0.0, 1.0).y);
            assert!(
                (0.75..=0.95 + 0.1).contains(&bottom) && (1.7..=2.05).contains(&top),
                "{what}"
            );
        }
    }
}

#[test]
fn seated_character_has_leg_room() {
    for (kind, split, seed, layout) in all_layouts() {
        let (LayoutParams::ChairDesk { chair, .. } | LayoutParams::HighChairHighDesk { chair, .. }) =
            &layout.params
        else {
            continue;
        };
        let scene = layout.scene().unwrap();
        let probe = leg_room_probe(chair);
        assert_eq!(probe, Vec3::new(0.0, chair.seat_height + 0.15, 0.25));
        let near = scene.closest_furniture_point(probe, LEG_ROOM_CLEARANCE);
        assert!(
            near.is_none(),
            "{kind} {split:?} seed {seed}: furniture at {near:?}"
        );
    }
}

#[test]
fn meshes_are_closed_and_outward() {
    for (kind, split, seed, layout) in all_layouts() {
        for m in &layout.meshes {
            let what = format!("{kind} {split:?} seed {seed} mesh {}", m.name);
            // Every directed edge is matched by its reverse: a union of closed shells.
            let mut edges: HashMap<(u32, u32), i32> = HashMap::new();
            let mut volume = 0.0f64;
            for t in &m.triangles {
                for k in 0..3 {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    *edges.entry((a.min(b), a.max(b))).or_default() += if a < b { 1 } else { -1 };
                }
                let [a, b, c] = t.map(|i| m.positions[i as usize].as_dvec3());
                volume += a.dot(b.cross(c)) / 6.0;
            }
            assert!(edges.values().all(|&n| n == 0), "{what}: open edges");
            assert!(volume > 0.0, "{what}: inward or empty ({volume})");
        }
    }
}

#[test]
fn shapes_have_the_expected_volume() {
    use super::shapes::MeshShapes;
    let volume = |m: &Mesh| -> f32 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    };
    let mut m = Mesh::new("box", Label::Chair);
    let axes = [Vec3::X, Vec3::new(0.0, 0.8, -0.6), Vec3::new(0.0, 0.6, 0.8)];
    m.push_oriented_box(Vec3::new(1.0, 2.0, 3.0), axes, Vec3::new(0.1, 0.2, 0.3));
    assert!((volume(&m) - 8.0 * 0.1 * 0.2 * 0.3).abs() < 1e-4);
    let mut c = Mesh::new("cylinder", Label::Chair);
    c.push_cylinder(Vec3::new(0.5, 0.0, -0.5), 0.2, 1.0, 64);
    let exact = std::f32::consts::PI * 0.04;
    assert!((volume(&c) - exact).abs() < 0.01 * exact, "{}", volume(&c));
}

/// Not a check: `cargo test --lib furniture::tests::show -- --ignored --nocapture` prints
/// sampled params with a side view (across: z, cast along +X) and a front view (across: x,
/// cast along +Z) of one layout of each kind. `SHOW_SEED` picks the seed.
#[test]
#[ignore]
fn show() {
    let seed = std::env::var("SHOW_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let glyph = |hit: Option<crate::scene::RayHit>| match hit.map(|h| h.label) {
        Some(Label::Chair) => 'c',
        Some(Label::Desk) => 'd',
        Some(Label::Bed) => 'b',
        Some(Label::Board) => 'w',
        _ => '.',
    };
    for kind in LayoutKind::ALL {
        let layout = Layout::sample(kind, Split::Train, &mut rng(seed));
        println!("{kind}: {}", serde_json::to_string(&layout.params).unwrap());
        let scene = layout.scene().unwrap();
        for row in (0..45).rev() {
            let y = row as f32 * 0.05 + 0.025;
            let side: String = (0..50)
                .map(|col| {
                    let z = -1.25 + col as f32 * 0.05 + 0.025;
                    glyph(scene.cast_ray(Vec3::new(-3.0, y, z), Vec3::X))
                })
                .collect();
            let front: String = (0..50)
                .map(|col| {
                    let x = -1.25 + col as f32 * 0.05 + 0.025;
                    glyph(scene.cast_ray(Vec3::new(x, y, -3.0), Vec3::Z))
                })
                .collect();
            println!("{y:5.3} {side}   {front}");
        }
    }
}

#[test]
fn every_layout_exports_to_glb_and_reads_back_identically() {
    use crate::scene::export::to_glb_bytes;
    use crate::scene::import::{Format, ImportOptions, load_bytes};
    for (kind, split, seed, layout) in all_layouts().filter(|(k, ..)| *k != LayoutKind::Empty) {
        let what = format!("{kind} {split:?} seed {seed}");
        let scene = layout.scene().unwrap();
        let glb = to_glb_bytes(&layout.meshes).unwrap();
        let back = load_bytes("layout.glb", &glb, Format::Glb, &ImportOptions::default())
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(back.id(), scene.id(), "{what}");
        assert_eq!(back.stats().triangles, scene.stats().triangles, "{what}");
    }
}
