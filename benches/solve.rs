//! Whole-body LM (paper settings: ≤ 15 iterations, tolerance 0.3, step 0.7) on one core, and
//! its Cholesky alone: dense, and over the profile of the LM's system.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::{Quat, Vec3};
use interfacerays::skeleton::{Joint, Skeleton};
use interfacerays::solve::linalg::{cholesky_solve, profile_cholesky_solve};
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
                prior: None,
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

/// The factorisation alone, at the size of the LM's coupled system (69 unknowns), on a JᵀJ-like
/// matrix: the solve's largest share (one per LM iteration).
fn cholesky(c: &mut Criterion) {
    let n = 69;
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let rows = 3 * n;
    let j: Vec<f64> = (0..rows * n).map(|_| rnd()).collect();
    let mut a = vec![0.0; n * n];
    for r in 0..rows {
        for p in 0..n {
            for q in 0..n {
                a[p * n + q] += j[r * n + p] * j[r * n + q];
            }
        }
    }
    let b: Vec<f64> = (0..n).map(|_| rnd()).collect();
    let (mut f, mut x) = (a.clone(), b.clone());
    c.bench_function("lm/cholesky_69", |bench| {
        bench.iter(|| {
            f.copy_from_slice(&a);
            x.copy_from_slice(&b);
            black_box(cholesky_solve(black_box(&mut f), &mut x, n))
        })
    });
    // The same matrix with the entries outside the LM system's profile zeroed (and a diagonal
    // that keeps it positive definite): what the solver factorises.
    let start = Solver::profile();
    assert_eq!(start.len(), n);
    let mut p = a.clone();
    for (i, &s) in start.iter().enumerate() {
        p[i * n..i * n + s].fill(0.0);
        p[i * n + i] += n as f64;
    }
    c.bench_function("lm/profile_cholesky_69", |bench| {
        bench.iter(|| {
            f.copy_from_slice(&p);
            x.copy_from_slice(&b);
            black_box(profile_cholesky_solve(black_box(&mut f), &mut x, start))
        })
    });
}

criterion_group!(benches, lm, cholesky);
criterion_main!(benches);
