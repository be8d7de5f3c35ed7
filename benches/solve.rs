//! Whole-body LM (paper settings: ≤ 15 iterations, tolerance 0.3, step 0.7) on one core.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use interfacerays::skeleton::{Joint, Skeleton};
use interfacerays::solve::{LmSettings, Solver, Targets, Weights};
use std::hint::black_box;

fn lm(c: &mut Criterion) {
    let skel = Skeleton::default();
    let mut truth = skel.rest_pose();
    truth.hips = Vec3::new(0.0, 0.6, 0.0);
    truth.rotations[Joint::LeftUpLeg.index()] = Quat::from_rotation_x(-1.4);
    truth.rotations[Joint::LeftLeg.index()] = Quat::from_rotation_x(1.5);
    truth.rotations[Joint::RightUpLeg.index()] = Quat::from_rotation_x(-1.4);
    truth.rotations[Joint::RightLeg.index()] = Quat::from_rotation_x(1.5);
    truth.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(-1.0);
    truth.rotations[Joint::RightArm.index()] = Quat::from_rotation_z(1.0);
    let key = skel.forward(&truth).key_frames();
    // The previous frame's pose: the start, one small step away (as in a stream).
    let mut prev = truth;
    prev.hips += Vec3::new(0.01, 0.0, 0.005);
    for r in prev.rotations.iter_mut() {
        *r = (*r * Quat::from_rotation_x(0.03)).normalize();
    }
    let hand = skel.forward(&truth).position(Joint::RightHand);
    let mut solver = Solver::default();
    c.bench_function("lm/paper_settings", |b| {
        b.iter(|| {
            let mut pose = prev;
            let t = Targets {
                key: &key,
                hands: [None, Some(hand)],
                previous: Some(&prev),
            };
            black_box(solver.solve(
                &skel,
                &mut pose,
                &t,
                &Weights::default(),
                &LmSettings::default(),
            ))
        })
    });
}

criterion_group!(benches, lm);
criterion_main!(benches);
