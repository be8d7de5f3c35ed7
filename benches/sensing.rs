//! Per-frame sensing costs on the chair+desk fixture (`scene::fixtures`), one core:
//! 540 InterFaceRays from each bench root (and its vertical and horizontal rays apart), contact
//! labels and IIW for a seated pose, the two baseline sensors, and BVH builds of 30k and 300k triangles (alone and with the column grid
//! that the first straight-down ray builds).
//!
//! `cargo bench --bench sensing -- --warm-up-time 1 --measurement-time 3`

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use interfacerays::scene::{Mesh, Scene, SceneLimits, fixtures};
use interfacerays::sensing::contact::ContactLabels;
use interfacerays::sensing::cylinder::Cylinder;
use interfacerays::sensing::iiw::Iiw;
use interfacerays::sensing::rays::{
    HORIZONTAL_RAYS, InterFaceRays, LOCAL_RAYS, RAY_COUNT, VERTICAL_RAYS,
};
use interfacerays::sensing::root::Root;
use interfacerays::sensing::voxel::Voxel;
use interfacerays::skeleton::{GlobalPose, Joint, Skeleton};
use std::f32::consts::FRAC_PI_2;
use std::hint::black_box;

fn scene(triangles: usize) -> Scene {
    Scene::build(
        "fixture",
        fixtures::chair_desk(triangles),
        &SceneLimits::default(),
    )
    .expect("fixture builds")
}

fn roots() -> Vec<Root> {
    fixtures::BENCH_ROOTS
        .iter()
        .map(|&(x, z, yaw)| Root::new(x, z, yaw))
        .collect()
}

/// Seated on the fixture chair: pelvis just above the seat, thighs forward, shins down, arms
/// forward toward the desk.
fn seated(s: &Skeleton) -> GlobalPose {
    let (x, z) = fixtures::CHAIR_SEAT_CENTER;
    let mut pose = s.rest_pose();
    pose.hips = Vec3::new(x, fixtures::CHAIR_SEAT_HEIGHT + 0.07, z - 0.05);
    for (hip, knee) in [
        (Joint::LeftUpLeg, Joint::LeftLeg),
        (Joint::RightUpLeg, Joint::RightLeg),
    ] {
        pose.rotations[hip.index()] = Quat::from_rotation_x(-FRAC_PI_2);
        pose.rotations[knee.index()] = Quat::from_rotation_x(FRAC_PI_2);
    }
    s.forward(&pose)
}

fn rays(c: &mut Criterion) {
    let mut g = c.benchmark_group("rays540");
    g.throughput(Throughput::Elements(RAY_COUNT as u64));
    for (tris, label) in [(30_000, "30k"), (300_000, "300k")] {
        let scene = scene(tris);
        let mut buf = InterFaceRays::default();
        for (i, root) in roots().iter().enumerate() {
            g.bench_with_input(
                BenchmarkId::new(label, format!("root{i}")),
                root,
                |b, root| {
                    b.iter(|| {
                        buf.sense_into(black_box(&scene), black_box(root));
                        black_box(&buf);
                    })
                },
            );
        }
    }
    g.finish();
}

/// The vertical (140, column grid) and horizontal (400, BVH) rays of one frame separately, as
/// world-space rays built the way `InterFaceRays::sense_into` builds them.
fn rays_by_kind(c: &mut Criterion) {
    let scene = scene(30_000);
    let mut g = c.benchmark_group("rays_by_kind30k");
    for (i, root) in roots().iter().enumerate() {
        let rot = root.rotation();
        let world: Vec<(Vec3, Vec3)> = LOCAL_RAYS
            .iter()
            .map(|r| (root.position + rot * r.origin, rot * r.dir))
            .collect();
        let (vertical, horizontal) = world.split_at(VERTICAL_RAYS);
        for (kind, rays, n) in [
            ("vertical", vertical, VERTICAL_RAYS),
            ("horizontal", horizontal, HORIZONTAL_RAYS),
        ] {
            g.throughput(Throughput::Elements(n as u64));
            g.bench_function(BenchmarkId::new(kind, format!("root{i}")), |b| {
                b.iter(|| {
                    for &(o, d) in rays {
                        black_box(scene.cast_ray(black_box(o), d));
                    }
                })
            });
        }
    }
    g.finish();
}

fn sensors(c: &mut Criterion) {
    let scene = scene(30_000);
    let s = Skeleton::default();
    let pose = seated(&s);
    let root = Root::from_pose(&pose);
    let rays = InterFaceRays::sense(&scene, &root);
    let contacts = ContactLabels::sense(&scene, &pose, s.height);
    let mut g = c.benchmark_group("sensors30k");
    g.bench_function("contacts", |b| {
        b.iter(|| ContactLabels::sense(black_box(&scene), black_box(&pose), s.height))
    });
    let mut iiw = Iiw::default();
    g.bench_function("iiw", |b| {
        b.iter(|| {
            iiw.sense_into(
                black_box(&rays),
                black_box(&pose),
                &root,
                &contacts,
                s.height,
            );
            black_box(&iiw);
        })
    });
    let mut voxel = Voxel::default();
    g.bench_function("voxel", |b| {
        b.iter(|| {
            voxel.sense_into(black_box(&scene), black_box(&root));
            black_box(&voxel);
        })
    });
    let mut cylinder = Cylinder::default();
    g.bench_function("cylinder", |b| {
        b.iter(|| {
            cylinder.sense_into(black_box(&scene), black_box(&root));
            black_box(&cylinder);
        })
    });
    g.finish();
}

fn bvh_build(c: &mut Criterion) {
    let mut g = c.benchmark_group("bvh_build");
    g.sample_size(10);
    for (tris, label) in [(30_000, "30k"), (300_000, "300k")] {
        let meshes: Vec<Mesh> = fixtures::chair_desk(tris);
        g.bench_function(label, |b| {
            b.iter_batched(
                || meshes.clone(),
                |m| Scene::build("fixture", m, &SceneLimits::default()).expect("builds"),
                BatchSize::LargeInput,
            )
        });
        // The first straight-down ray also builds the column grid.
        g.bench_function(format!("{label}+grid"), |b| {
            b.iter_batched(
                || meshes.clone(),
                |m| {
                    let s = Scene::build("fixture", m, &SceneLimits::default()).expect("builds");
                    black_box(s.cast_ray(Vec3::new(0.0, 100.0, 0.2), Vec3::NEG_Y));
                    s
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, rays, rays_by_kind, sensors, bvh_build);
criterion_main!(benches);
