//! The per-frame pipeline on the shipped models, one thread: each decoder at batch 1/8/32 and the
//! pair in turn (as a batch runs them), the folded label table's sum for one row, the sensing
//! stage alone (rays on both scenes, contacts, remapping, hand targets, condition), and
//! `Session::step` whole, with p50/p99 printed from a separate timed loop.
//!
//! Backend from IR_BACKEND (tract | onnxruntime, with ORT_DYLIB_PATH); one per process because
//! ort's API table is process-global:
//!   taskset -c 1 cargo bench --bench pipeline -- --warm-up-time 1 --measurement-time 3
//!   IR_BACKEND=onnxruntime ORT_DYLIB_PATH=.venv/lib/python3.11/site-packages/onnxruntime/capi/libonnxruntime.so.1.31.1 taskset -c 1 cargo bench --bench pipeline -- …

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use interfacerays::infer::{Backend, Condition, Generated, Generator, Models};
use interfacerays::retarget::{Method, Session, SessionConfig};
use interfacerays::synth::furniture::{LayoutKind, Split};
use interfacerays::synth::sample::sample_clip;
use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

fn models() -> Models {
    let backend = Backend::parse(
        &std::env::var("IR_BACKEND").unwrap_or_else(|_| "tract".into()),
        None,
        1,
    )
    .expect("backend");
    Models::load(std::path::Path::new("assets/models"), &backend).expect("assets/models loads")
}

fn pipeline(c: &mut Criterion) {
    let m = models();
    let backend = m.info().backend;
    let s = sample_clip(LayoutKind::ChairDesk, Split::Test, 2).expect("clip");
    let scene = Arc::new(s.scene);
    let target = Arc::new(
        sample_clip(LayoutKind::ChairDesk, Split::Test, 9)
            .expect("clip")
            .scene,
    );
    let mut cfg = SessionConfig::new(scene, target);
    cfg.height = s.clip.skeleton.height;
    // IR_METHOD=paper measures the paper's pipeline; the default is the session default.
    if let Ok(m) = std::env::var("IR_METHOD") {
        cfg.method = Method::parse(&m).expect("IR_METHOD is faithful or paper");
    }
    let poses = &s.clip.poses;

    // Conditions from a real session, for the decoder benches.
    let mut sess = Session::new(cfg.clone(), m.info()).unwrap();
    let mut conds: Vec<Condition> = Vec::new();
    for p in poses.iter().take(32) {
        conds.push(sess.prepare(p).unwrap().clone());
        let mut out = Vec::new();
        m.generate(&[conds.last().unwrap()], &mut out).unwrap();
        sess.finish(&out[0]).unwrap();
    }
    let mut g = c.benchmark_group(format!("decoders/{backend}"));
    if let Some(t) = m.iiw_decoder().and_then(|d| d.label_table()) {
        let mut sum = vec![0.0; t.width()];
        g.bench_function("label_sum", |bench| {
            bench.iter(|| t.sum_into(black_box(&conds[0].ray_label_onehot), &mut sum))
        });
    }
    for b in [1usize, 8, 32] {
        let rows: Vec<&Condition> = conds.iter().take(b).collect();
        let mut flat = Vec::new();
        let iiw = m
            .iiw_decoder()
            .expect("the shipped pair has an IIW decoder");
        g.bench_with_input(BenchmarkId::new("iiw", b), &b, |bench, _| {
            bench.iter(|| {
                iiw.run(black_box(&rows), &[], |c| &c.z_iiw, &mut flat)
                    .unwrap()
            })
        });
        let mut out: Vec<Generated> = Vec::new();
        // Both decoders in turn, as a batch runs them: each evicts the other's weights.
        g.bench_with_input(BenchmarkId::new("pair", b), &b, |bench, _| {
            bench.iter(|| m.generate(black_box(&rows), &mut out).unwrap())
        });
        let iiws: Vec<f32> = out.iter().flat_map(|o| o.iiw.iter().copied()).collect();
        g.bench_with_input(BenchmarkId::new("keypose", b), &b, |bench, _| {
            bench.iter(|| {
                m.key_pose_decoder()
                    .run(black_box(&rows), &iiws, |c| &c.z_key, &mut flat)
                    .unwrap()
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group(format!("session/{backend}/{}", cfg.method.name()));
    let mut sess = Session::new(cfg.clone(), m.info()).unwrap();
    let mut i = 0;
    g.bench_function("prepare (sensing only)", |b| {
        b.iter(|| {
            i = (i + 1) % poses.len();
            black_box(sess.prepare(&poses[i]).unwrap());
        })
    });
    let mut sess = Session::new(cfg.clone(), m.info()).unwrap();
    let mut i = 0;
    g.bench_function("step", |b| {
        b.iter(|| {
            i = (i + 1) % poses.len();
            black_box(sess.step(&poses[i], &m).unwrap());
        })
    });
    g.finish();

    // p50/p99 over the whole clip in order (the autoregressive case), stage by stage.
    let mut sess = Session::new(cfg, m.info()).unwrap();
    let mut t = Vec::with_capacity(poses.len());
    let mut stages = [Vec::new(), Vec::new(), Vec::new()];
    for p in poses {
        let t0 = Instant::now();
        let o = sess.step(p, &m).unwrap();
        t.push(t0.elapsed().as_secs_f64() * 1e3);
        stages[0].push(o.timings.sensing.as_secs_f64() * 1e3);
        stages[1].push(o.timings.inference.as_secs_f64() * 1e3);
        stages[2].push(o.timings.solve.as_secs_f64() * 1e3);
    }
    let pct = |v: &mut Vec<f64>, q: f64| {
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * q).round() as usize]
    };
    println!(
        "Session::step [{backend}] over {} frames: p50 {:.3} ms, p99 {:.3} ms; p50 sensing {:.3} / inference {:.3} / solve {:.3} ms",
        t.len(),
        pct(&mut t.clone(), 0.5),
        pct(&mut t, 0.99),
        pct(&mut stages[0], 0.5),
        pct(&mut stages[1], 0.5),
        pct(&mut stages[2], 0.5)
    );
}

criterion_group!(benches, pipeline);
criterion_main!(benches);
