use super::curve::GroundPath;
use super::perform::perform;
use super::plan::{HandGoal, HandMotion, Plan, RootSegment};
use crate::scene::{Label, Mesh, Scene, SceneLimits};
use crate::synth::check::check;
use glam::{Vec2, Vec3, vec3};

/// A plain chair: seat top at `seat_h`, centred on the origin, 0.46 m square.
pub(crate) fn chair_scene(seat_h: f32) -> Scene {
    let mut m = Mesh::new("chair", Label::Chair);
    m.push_box(vec3(-0.23, seat_h - 0.04, -0.23), vec3(0.23, seat_h, 0.23));
    for (x, z) in [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2), (0.2, 0.2)] {
        m.push_box(
            vec3(x - 0.02, 0.0, z - 0.02),
            vec3(x + 0.02, seat_h - 0.04, z + 0.02),
        );
    }
    Scene::build("chair", vec![m], &SceneLimits::default()).unwrap()
}

/// Walk in from the front-left, turn, sit with hands on the thighs, stand, walk off.
pub(crate) fn sit_plan(height: f32, seat_h: f32) -> Plan {
    let s = height / 1.8;
    // Clear of the chair's front legs while turning: seat front edge + 0.17 m.
    let stand = Vec2::new(0.0, 0.23 + 0.17 * s);
    let start = Vec2::new(-2.0, 2.6);
    let pelvis_r = 0.15 * height / 1.83;
    let seat = Vec3::new(0.0, seat_h + pelvis_r - 0.01, -0.02);
    let mid = stand + Vec2::new(-0.9, 0.5);
    let walk_in = GroundPath::cubic(start, start.lerp(mid, 0.6), mid, stand);
    let exit = Vec2::new(2.5, 2.0);
    let walk_out = GroundPath::cubic(
        stand,
        stand + Vec2::new(0.6, 0.2),
        exit - Vec2::new(0.6, 0.6),
        exit,
    );
    let (_, arrive) = walk_in.at(walk_in.length());
    let arrive_yaw = arrive.x.atan2(arrive.y);
    let (_, leave) = walk_out.at(0.0);
    let leave_yaw = leave.x.atan2(leave.y);
    let root = vec![
        RootSegment::Walk {
            t0: 0.0,
            t1: 3.5,
            path: walk_in,
            ramp: 0.8,
        },
        RootSegment::Turn {
            t0: 3.5,
            t1: 4.6,
            at: stand,
            from: arrive_yaw,
            to: 0.0,
        },
        RootSegment::SitDown {
            t0: 4.6,
            t1: 5.9,
            from: stand,
            seat,
            yaw: 0.0,
        },
        RootSegment::Sit {
            t0: 5.9,
            t1: 9.0,
            seat,
            yaw: 0.0,
        },
        RootSegment::StandUp {
            t0: 9.0,
            t1: 10.3,
            seat,
            to: stand,
            yaw: 0.0,
        },
        RootSegment::Turn {
            t0: 10.3,
            t1: 11.2,
            at: stand,
            from: 0.0,
            to: leave_yaw,
        },
        RootSegment::Walk {
            t0: 11.2,
            t1: 14.5,
            path: walk_out,
            ramp: 0.8,
        },
    ];
    // Hands on the thighs while seated: a little in front of the hips, above the seat.
    let lap = |x: f32| HandMotion::Fixed(seat + Vec3::new(x, 0.12 * s, 0.28 * s));
    let hands = [
        vec![HandGoal {
            t0: 4.8,
            t1: 9.6,
            blend: 0.8,
            motion: lap(0.12 * s),
            touches: None,
        }],
        vec![HandGoal {
            t0: 4.8,
            t1: 9.6,
            blend: 0.8,
            motion: lap(-0.12 * s),
            touches: None,
        }],
    ];
    Plan {
        height,
        fps: 30.0,
        root,
        hands,
        feet: [vec![], vec![]],
        lean: vec![],
        gaze: vec![],
        seat_label: Some(Label::Chair),
        gait: Default::default(),
    }
}

#[test]
fn sitting_on_a_chair_is_plausible() {
    for (height, seat_h) in [(1.8, 0.45), (1.6, 0.42), (1.92, 0.52)] {
        let scene = chair_scene(seat_h);
        let plan = sit_plan(height, seat_h);
        let clip = perform(&plan);
        assert_eq!(clip.len(), plan.frame_count());
        let (report, _) = check(&clip, &scene);
        assert!(
            report.failures().is_empty(),
            "h {height} seat {seat_h}: {:?}\n{report:?}",
            report.failures()
        );
    }
}

/// Every layout kind yields plausible clips within the dataset writer's attempt budget, and
/// each accepted clip meets every bound (penetration, FS, seat gap, bends, smoothness, contacts).
#[test]
fn every_layout_kind_yields_plausible_clips() {
    use crate::synth::catalog::sample_script;
    use crate::synth::dataset::MAX_ATTEMPTS;
    use crate::synth::furniture::{Layout, LayoutKind, Split};
    use crate::synth::script::bind;
    use rand::SeedableRng;
    for kind in LayoutKind::ALL {
        for split in [Split::Train, Split::Test] {
            let accepted = (0..MAX_ATTEMPTS as u64).find_map(|a| {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(a * 97 + kind as u64);
                let layout = Layout::sample(kind, split, &mut rng);
                let scene = layout.scene().ok()?;
                let script = sample_script(kind, split, &mut rng);
                let b = bind(&script, &layout, &scene).ok()?;
                let clip = perform(&b.plan);
                let (r, _) = check(&clip, &scene);
                r.failures().is_empty().then_some(r)
            });
            let r = accepted.unwrap_or_else(|| {
                panic!("{kind:?} {split:?}: no plausible clip in {MAX_ATTEMPTS} attempts")
            });
            assert!(r.max_penetration <= crate::synth::check::MAX_PENETRATION);
            assert!(r.foot_sliding <= crate::synth::check::MAX_FOOT_SLIDING);
            assert!(r.contact_agreement >= crate::synth::check::MIN_CONTACT_AGREEMENT);
        }
    }
}
