use super::catalog::sample_script;
use super::check::check;
use super::furniture::{Layout, LayoutKind, Split};
use super::motion::perform::perform;
use super::script::bind;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

#[test]
#[ignore]
fn explore_kinds() {
    for kind in LayoutKind::ALL {
        let mut ok = 0;
        let mut fails = Vec::new();
        for seed in 0..12u64 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + kind as u64);
            let layout = Layout::sample(kind, Split::Train, &mut rng);
            let scene = layout.scene().unwrap();
            let script = sample_script(kind, Split::Train, &mut rng);
            match bind(&script, &layout, &scene) {
                Err(e) => fails.push(format!("bind: {e}")),
                Ok(b) => {
                    let clip = perform(&b.plan);
                    let (r, _) = check(&clip, &scene);
                    let f = r.failures();
                    println!(
                        "      speed {:.2} acc {:.1} at {:?} {kind:?} seed {seed}",
                        r.max_joint_speed, r.max_joint_acceleration, r.worst_acceleration
                    );
                    if f.is_empty() {
                        ok += 1
                    } else {
                        fails.push(format!("seed {seed} {:?} {}", b.activities, f.join("; ")))
                    }
                }
            }
        }
        println!("{kind:?}: {ok}/12");
        // One picture row for the first seed of each kind.
        let mut rng = ChaCha8Rng::seed_from_u64(kind as u64);
        let layout = Layout::sample(kind, Split::Train, &mut rng);
        let scene = layout.scene().unwrap();
        let script = sample_script(kind, Split::Train, &mut rng);
        if let Ok(b) = bind(&script, &layout, &scene) {
            let clip = perform(&b.plan);
            let cells = super::preview::clip_cells(
                &clip,
                &scene,
                &super::preview::spread(&clip, 4),
                300,
                kind.name(),
            )
            .unwrap();
            std::fs::write(
                format!("/tmp/explore-{}.png", kind.name()),
                super::preview::sheet_png(&[cells], 2).unwrap(),
            )
            .unwrap();
        }
        for f in fails.iter().take(6) {
            println!("    {f}");
        }
    }
}

/// Render the worst frames of one failing clip: EXPLORE_KIND=high_desk EXPLORE_SEED=0.
#[test]
#[ignore]
fn explore_one() {
    let kind_name = std::env::var("EXPLORE_KIND").unwrap_or("high_desk".into());
    let kind = LayoutKind::ALL
        .into_iter()
        .find(|k| k.name() == kind_name)
        .unwrap();
    let seed: u64 = std::env::var("EXPLORE_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + kind as u64);
    let layout = Layout::sample(kind, Split::Train, &mut rng);
    let scene = layout.scene().unwrap();
    let script = sample_script(kind, Split::Train, &mut rng);
    let b = match bind(&script, &layout, &scene) {
        Ok(b) => b,
        Err(e) => {
            let seat = layout.surface(super::furniture::SurfaceRole::Seat);
            let desk = layout.surface(super::furniture::SurfaceRole::DeskTop);
            println!(
                "bind failed: {e}\nseat {seat:?}\ndesk {desk:?}\nparams {}",
                serde_json::to_string(&layout.params).unwrap()
            );
            // Which sensors block standing along z in front of the seat?
            let skel = crate::skeleton::Skeleton::new(script.height);
            for k in 0..30 {
                let z = seat.map_or(0.0, |s| s.center.z + s.half_v.z.abs() + s.half_u.z.abs())
                    + 0.015 * k as f32;
                let yaw = -1.58f32;
                let rot = glam::Quat::from_rotation_y(yaw);
                let t = super::motion::body::BodyTargets {
                    hips: glam::Vec3::new(0.0, 0.93 * script.height / 1.8, z),
                    yaw,
                    pelvis_pitch: 0.0,
                    lean: 0.0,
                    twist: 0.0,
                    feet: [1.0f32, -1.0].map(|sd| super::motion::body::FootTarget {
                        ankle: glam::Vec3::new(0.0, 0.0, z)
                            + rot * glam::Vec3::new(sd * 0.1, 0.08, 0.0),
                        yaw,
                        pitch: 0.0,
                    }),
                    hands: [super::motion::body::HandTarget::NONE; 2],
                    arm_swing: [0.0; 2],
                    look_at: None,
                };
                let g = skel.forward(&super::motion::body::solve(
                    &skel,
                    &t,
                    &mut Default::default(),
                ));
                let hits: Vec<String> = crate::skeleton::CONTACT_SENSORS
                    .iter()
                    .filter_map(|c| {
                        scene
                            .closest_furniture_point(
                                g.position(c.joint),
                                c.radius(skel.height) - 0.008,
                            )
                            .map(|p| format!("{}:{:?}", c.joint.name(), p.label))
                    })
                    .collect();
                println!("z {z:.3}: {hits:?}");
            }
            return;
        }
    };
    let clip = perform(&b.plan);
    let (r, _) = check(&clip, &scene);
    println!(
        "{:?}\n{:?}\n{:?}",
        b.activities,
        r.failures(),
        r.worst_penetration
    );
    let w = if std::env::var_os("EXPLORE_ACC").is_some() {
        r.worst_acceleration.map_or(0, |x| x.0)
    } else {
        r.worst_penetration.map_or(clip.len() / 2, |x| x.0)
    };
    println!("worst acc {:?} {}", r.worst_acceleration, clip.segments[w]);
    for i in w.saturating_sub(3)..(w + 3).min(clip.len()) {
        let g = clip.global(i);
        println!(
            "{i} {} knee {:.3} ankle {:.3} hips {:.3}",
            clip.segments[i],
            g.position(crate::skeleton::Joint::LeftLeg),
            g.position(crate::skeleton::Joint::LeftFoot),
            g.position(crate::skeleton::Joint::Hips)
        );
    }
    let frames = [w.saturating_sub(2), w.saturating_sub(1), w, w + 1];
    let cells = super::preview::clip_cells(&clip, &scene, &frames, 360, kind.name()).unwrap();
    std::fs::write(
        "/tmp/explore-one.png",
        super::preview::sheet_png(&[cells], 2).unwrap(),
    )
    .unwrap();
}

#[test]
#[ignore]
fn explore_seat() {
    let kind = LayoutKind::Chair;
    let seed = 4u64;
    let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + kind as u64);
    let layout = Layout::sample(kind, Split::Train, &mut rng);
    let scene = layout.scene().unwrap();
    println!("{}", serde_json::to_string(&layout.params).unwrap());
    println!("{:?}", layout.surface(super::furniture::SurfaceRole::Seat));
    for z in [-0.1f32, -0.02, 0.0, 0.1] {
        println!(
            "z {z}: {:?}",
            scene.cast_ray(glam::Vec3::new(0.0, 4.0, z), glam::Vec3::NEG_Y)
        );
    }
    let p = glam::Vec3::new(0.0, 0.768, -0.02);
    println!("closest {:?}", scene.closest_furniture_point(p, 0.3));
}

#[test]
#[ignore]
fn explore_sliding() {
    let kind_name = std::env::var("EXPLORE_KIND").unwrap_or("chair".into());
    let kind = LayoutKind::ALL
        .into_iter()
        .find(|k| k.name() == kind_name)
        .unwrap();
    let seed: u64 = std::env::var("EXPLORE_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + kind as u64);
    let layout = Layout::sample(kind, Split::Train, &mut rng);
    let scene = layout.scene().unwrap();
    let script = sample_script(kind, Split::Train, &mut rng);
    let b = bind(&script, &layout, &scene).unwrap();
    let clip = perform(&b.plan);
    let th = super::check::TOE_GROUND_HEIGHT * clip.skeleton.height / 1.8;
    let mut prev: Option<crate::skeleton::GlobalPose> = None;
    for i in 0..clip.len() {
        let g = clip.global(i);
        if let Some(p) = prev {
            for j in [
                crate::skeleton::Joint::LeftToeBase,
                crate::skeleton::Joint::RightToeBase,
            ] {
                let v = (g.position(j) - p.position(j)).with_y(0.0).length() * 30.0;
                if g.position(j).y < th && v > 0.01 {
                    println!(
                        "{i} {} {j:?} y {:.3} v {:.3}",
                        clip.segments[i],
                        g.position(j).y,
                        v
                    );
                }
            }
        }
        prev = Some(g);
    }
}
