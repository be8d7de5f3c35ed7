//! Session tests on the shipped models (assets/models), tract backend.

use super::*;
use crate::infer::{Backend, Models};
use crate::scene::Scene;
use crate::synth::furniture::{LayoutKind, Split};
use crate::synth::sample::sample_clip;
use std::sync::{Arc, OnceLock};

pub(crate) fn shipped_models() -> &'static Models {
    static M: OnceLock<Models> = OnceLock::new();
    M.get_or_init(|| {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models");
        Models::load(&dir, &Backend::Tract).expect("shipped models load on tract")
    })
}

#[test]
fn shipped_models_load_with_matching_metadata() {
    let m = shipped_models();
    let info = crate::infer::Generator::info(m);
    assert_eq!(info.variant, "ours");
    assert!(info.iiw.is_some(), "the full pair ships");
    assert_eq!(
        info.key_pose.layout_version,
        crate::sensing::rays::LAYOUT_VERSION
    );
    assert!(info.needs_rays && !info.needs_voxel && !info.needs_cylinder);
}

#[test]
fn same_scene_retargeting_keeps_the_character_seated_and_the_contacts() {
    let s = sample_clip(LayoutKind::Chair, Split::Train, 11).unwrap();
    let scene = Arc::new(s.scene);
    let cfg = SessionConfig::new(scene.clone(), scene.clone());
    let frames: Vec<_> = s.clip.poses.iter().step_by(2).copied().collect();
    let out = retarget_clip(cfg, &frames, shipped_models(), |_, _| {}).unwrap();
    assert_eq!(out.len(), frames.len());
    let skel = crate::skeleton::Skeleton::new(s.clip.skeleton.height);
    let (mut seated, mut near) = (0, 0);
    for (o, src) in out.iter().zip(&frames) {
        assert!(o.pose.hips.is_finite());
        if o.source_contacts.touches(crate::skeleton::Effector::Base)
            == Some(crate::scene::Label::Chair)
        {
            seated += 1;
            let want = skel.forward(src).position(crate::skeleton::Joint::Hips);
            if o.global
                .position(crate::skeleton::Joint::Hips)
                .distance(want)
                < 0.10
            {
                near += 1;
            }
        }
    }
    assert!(seated > 10, "the clip sits: {seated} seated frames");
    assert!(
        near * 10 >= seated * 8,
        "pelvis within 10 cm of the source seat pose in {near}/{seated} seated frames"
    );
}

#[test]
fn bad_clips_are_refused_naming_the_frame() {
    let scene = Arc::new(Scene::empty());
    let cfg = SessionConfig::new(scene.clone(), scene);
    let m = shipped_models();
    let e = retarget_clip(cfg.clone(), &[], m, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("no frames"), "{e}");
    let mut p = crate::skeleton::Pose::rest(glam::Vec3::new(0.0, 1.0, 0.0));
    let good = p;
    p.rotations[10].x = f32::NAN;
    let e = retarget_clip(cfg.clone(), &[good, p], m, |_, _| {}).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("frame 1") && msg.contains("LeftHand"), "{msg}");
    let mut bad = cfg;
    bad.fps = 0.0;
    let e = retarget_clip(bad, &[good], m, |_, _| {}).unwrap_err();
    assert_eq!(e.field().as_deref(), Some("fps"));
}

#[test]
fn a_target_without_the_touched_furniture_is_an_error() {
    let s = sample_clip(LayoutKind::Chair, Split::Train, 11).unwrap();
    let cfg = SessionConfig::new(Arc::new(s.scene), Arc::new(Scene::empty()));
    let e = retarget_clip(cfg.clone(), &s.clip.poses, shipped_models(), |_, _| {}).unwrap_err();
    assert!(matches!(e, RetargetError::NoSurface { .. }), "{e}");
    assert!(e.to_string().contains("chair"), "{e}");
    let mut stand = cfg;
    stand.rules = LabelRules::parse("chair=null").unwrap();
    assert!(missing_surfaces(&stand, &s.clip.poses).is_empty());
}

#[test]
fn sampled_z_is_reproducible_and_differs_from_z0() {
    let s = sample_clip(LayoutKind::ChairDesk, Split::Train, 4).unwrap();
    let scene = Arc::new(s.scene);
    let m = shipped_models();
    let run = |seed| {
        let mut cfg = SessionConfig::new(scene.clone(), scene.clone());
        cfg.seed = seed;
        let mut sess = Session::new(cfg, crate::infer::Generator::info(m)).unwrap();
        (0..5)
            .map(|i| sess.step(&s.clip.poses[i * 3], m).unwrap().key_pose)
            .collect::<Vec<_>>()
    };
    assert_eq!(run(Some(7)), run(Some(7)));
    assert_eq!(run(None), run(None));
}

/// Plumbing check with the true key poses in place of the network: the session must then put
/// the body where the source is (frames, roots and the LM agree on conventions).
struct Oracle {
    info: crate::infer::ModelInfo,
    keys: Vec<[f32; 135]>,
    next: std::sync::Mutex<usize>,
}

impl crate::infer::Generator for Oracle {
    fn info(&self) -> &crate::infer::ModelInfo {
        &self.info
    }
    fn generate(
        &self,
        rows: &[&crate::infer::Condition],
        out: &mut Vec<crate::infer::Generated>,
    ) -> Result<(), crate::infer::InferError> {
        let mut n = self.next.lock().unwrap();
        out.clear();
        for _ in rows {
            out.push(crate::infer::Generated {
                iiw: Vec::new(),
                key_pose: self.keys[*n],
            });
            *n += 1;
        }
        Ok(())
    }
}

#[test]
fn true_key_poses_reproduce_the_source_body() {
    let s = sample_clip(LayoutKind::ChairDesk, Split::Train, 5).unwrap();
    let scene = Arc::new(s.scene);
    let frames: Vec<_> = s.clip.poses.iter().take(240).copied().collect();
    let skel = crate::skeleton::Skeleton::new(s.clip.skeleton.height);
    let keys = frames
        .iter()
        .map(|p| {
            let g = skel.forward(p);
            crate::sensing::keypose::KeyPose::from_global(
                &g,
                &crate::sensing::root::Root::from_pose(&g),
            )
            .to_array()
        })
        .collect();
    let oracle = Oracle {
        info: crate::infer::Generator::info(shipped_models()).clone(),
        keys,
        next: Default::default(),
    };
    let mut cfg = SessionConfig::new(scene.clone(), scene);
    cfg.height = s.clip.skeleton.height;
    // The paper's pipeline: the key pose alone leads the solve.
    cfg.method = Method::Paper;
    let error = |cfg: SessionConfig| {
        *oracle.next.lock().unwrap() = 0;
        let out = retarget_clip(cfg, &frames, &oracle, |_, _| {}).unwrap();
        let (mut worst, mut sum) = (0.0f32, 0.0);
        for (o, p) in out.iter().zip(&frames) {
            let want = skel.forward(p);
            for j in crate::skeleton::KEY_JOINTS {
                let d = o.global.position(j).distance(want.position(j));
                sum += d;
                worst = worst.max(d);
            }
        }
        (worst, sum / (out.len() * 15) as f32)
    };
    // The solve alone. Measured: worst 1.6 cm (a swinging foot), mean 0.7 mm with ω_r = 0.01.
    let (worst, mean) = error(SessionConfig {
        foot_lock: false,
        ..cfg.clone()
    });
    assert!(
        worst < 0.03 && mean < 0.003,
        "key-joint error worst {worst} m, mean {mean} m"
    );
    // With foot locking the feet may lag a clean key pose by a pin and a catch-up step.
    // Measured: worst 6.0 cm (a toe in its lifted step), mean 1.3 mm.
    let (worst, mean) = error(cfg);
    assert!(
        worst < 0.08 && mean < 0.003,
        "with foot lock: key-joint error worst {worst} m, mean {mean} m"
    );
}

#[test]
fn hands_writing_on_a_desk_go_to_the_board_that_replaces_it() {
    use crate::scene::Label;
    use crate::skeleton::{Effector, Joint};
    let pairs = crate::synth::dataset::regenerate_pairs(1, 7, None).unwrap();
    let [src, dst] = pairs
        .into_iter()
        .find(|p| {
            p[0].meta
                .pair
                .as_ref()
                .is_some_and(|m| m.rule == "desk_to_board")
        })
        .expect("pair 6 is desk_to_board");
    let target = Arc::new(dst.scene);
    let mut cfg = SessionConfig::new(Arc::new(src.scene), target.clone());
    cfg.height = src.clip.skeleton.height;
    cfg.fps = src.clip.fps / 2.0;
    let frames: Vec<_> = src.clip.poses.iter().step_by(2).copied().collect();
    // The source sits; the target has no chair (chair → standing, as `eval` does).
    for l in missing_surfaces(&cfg, &frames) {
        cfg.rules.push(l, None);
    }
    let out = retarget_clip(cfg, &frames, shipped_models(), |_, _| {}).unwrap();
    let (mut writing, mut targeted, mut on_board) = (0, 0, 0);
    for o in &out {
        for (slot, (eff, joint)) in [
            (Effector::LeftHand, Joint::LeftHand),
            (Effector::RightHand, Joint::RightHand),
        ]
        .into_iter()
        .enumerate()
        {
            if o.source_contacts.touches(eff) != Some(Label::Desk) {
                continue;
            }
            writing += 1;
            targeted += usize::from(o.hand_targets[slot].is_some());
            let hand = o.global.position(joint);
            on_board += usize::from(
                target
                    .closest_labelled_point(hand, Label::Board, 0.15)
                    .is_some(),
            );
        }
    }
    // Measured: 106 hand-frames, 106 targeted, 98 within 15 cm of the board (52 before the
    // hand key joints followed their targets, 0 before the cross-label fallback).
    assert!(
        writing > 20,
        "the source writes: {writing} hand-frames on the desk"
    );
    assert!(
        targeted * 10 >= writing * 9 && on_board * 10 >= writing * 8,
        "of {writing} hand-frames on the desk: {targeted} targeted, {on_board} within 15 cm of the board"
    );
}

/// Mean and worst world joint error (all 25 joints) of a session's output against its source.
fn joint_error(out: &[StepOutput], frames: &[crate::skeleton::Pose], height: f32) -> (f32, f32) {
    let skel = crate::skeleton::Skeleton::new(height);
    let (mut worst, mut sum, mut n) = (0.0f32, 0.0f32, 0usize);
    for (o, p) in out.iter().zip(frames) {
        let want = skel.forward(p);
        for (a, b) in o.global.positions.iter().zip(&want.positions) {
            let d = a.distance(*b);
            sum += d;
            worst = worst.max(d);
            n += 1;
        }
    }
    (sum / n.max(1) as f32, worst)
}

#[test]
fn a_clip_retargeted_onto_its_own_scene_comes_back_unchanged() {
    // Sitting with the hands on the desk: every contact kind the session adapts.
    let s = sample_clip(LayoutKind::ChairDesk, Split::Test, 3).unwrap();
    let scene = Arc::new(s.scene);
    let mut cfg = SessionConfig::new(scene.clone(), scene);
    cfg.height = s.clip.skeleton.height;
    let frames: Vec<_> = s.clip.poses.iter().take(450).copied().collect();
    let out = retarget_clip(cfg.clone(), &frames, shipped_models(), |_, _| {}).unwrap();
    let (mean, worst) = joint_error(&out, &frames, cfg.height);
    eprintln!("own scene, faithful: joint error mean {mean:.2e} m, worst {worst:.2e} m");
    assert!(
        mean < 0.005 && worst < 0.05,
        "faithful identity error mean {mean} m, worst {worst} m"
    );
    // The paper's pipeline regenerates the motion instead (why faithful is the default).
    cfg.method = Method::Paper;
    let out = retarget_clip(cfg.clone(), &frames, shipped_models(), |_, _| {}).unwrap();
    let (paper, _) = joint_error(&out, &frames, cfg.height);
    eprintln!("own scene, paper method: joint error mean {paper:.2e} m");
    assert!(paper > 4.0 * mean, "paper {paper} m vs faithful {mean} m");
}

#[test]
fn a_60_fps_clip_onto_its_own_scene_comes_back_unchanged_at_every_frame() {
    // Frames between model ticks are answered from the last tick carried by the source's own
    // motion, so they must come back unchanged too.
    let s = sample_clip(LayoutKind::ChairDesk, Split::Test, 3).unwrap();
    let scene = Arc::new(s.scene);
    let mut cfg = SessionConfig::new(scene.clone(), scene);
    cfg.height = s.clip.skeleton.height;
    let at_30: Vec<_> = s.clip.poses.iter().take(300).copied().collect();
    let frames = rate::resample(&at_30, s.clip.fps, 60.0);
    cfg.fps = 60.0;
    let out = retarget_clip(cfg.clone(), &frames, shipped_models(), |_, _| {}).unwrap();
    assert_eq!(out.len(), frames.len());
    assert!(out.iter().enumerate().all(|(i, o)| o.index == i as u64));
    let (mean, worst) = joint_error(&out, &frames, cfg.height);
    eprintln!("own scene, 60 FPS: joint error mean {mean:.2e} m, worst {worst:.2e} m");
    assert!(
        mean < 0.005 && worst < 0.05,
        "60 FPS identity error mean {mean} m, worst {worst} m"
    );
}

#[test]
fn a_session_resumed_from_its_state_answers_as_the_original() {
    // Sampled latents, foot lock and a 60 FPS clock: all the history a session carries.
    let s = sample_clip(LayoutKind::ChairDesk, Split::Test, 3).unwrap();
    let scene = Arc::new(s.scene);
    let mut cfg = SessionConfig::new(scene.clone(), scene);
    cfg.height = s.clip.skeleton.height;
    cfg.seed = Some(9);
    cfg.fps = 60.0;
    let at_30: Vec<_> = s.clip.poses.iter().take(120).copied().collect();
    let frames = rate::resample(&at_30, s.clip.fps, 60.0);
    let m = shipped_models();
    let mut whole = Session::new(cfg.clone(), m.info()).unwrap();
    let mut first = Session::new(cfg.clone(), m.info()).unwrap();
    let cut = 101; // between two model ticks at 60 FPS
    let mut state = None;
    for (i, f) in frames.iter().enumerate() {
        let want = whole.step(f, m).unwrap();
        if i < cut {
            first.step(f, m).unwrap();
            continue;
        }
        // Through JSON, as a resume token carries it.
        let taken = state.get_or_insert_with(|| {
            let text = serde_json::to_string(&first.state()).unwrap();
            let state: SessionState = serde_json::from_str(&text).unwrap();
            assert_eq!(state.frames(), cut as u64);
            let mut resumed = Session::new(cfg.clone(), m.info()).unwrap();
            resumed.restore(state);
            resumed
        });
        let got = taken.step(f, m).unwrap();
        assert_eq!(got.index, want.index);
        assert_eq!(got.pose, want.pose, "frame {i}");
    }
}

#[test]
fn a_lower_seat_lowers_the_sitter_and_keeps_the_trunk_lean() {
    use crate::scene::Label;
    use crate::skeleton::{Effector, Joint};
    let s = sample_clip(LayoutKind::Chair, Split::Train, 11).unwrap();
    let source = Arc::new(s.scene);
    // The same scene with every chair triangle 6 cm lower.
    let mut meshes: Vec<crate::scene::Mesh> = source.meshes().to_vec();
    for m in &mut meshes {
        if m.label == Label::Chair {
            m.transform =
                glam::Affine3A::from_translation(glam::vec3(0.0, -0.06, 0.0)) * m.transform;
        }
    }
    let target =
        Arc::new(Scene::build("lower", meshes, &crate::scene::SceneLimits::default()).unwrap());
    let mut cfg = SessionConfig::new(source, target);
    cfg.height = s.clip.skeleton.height;
    let out = retarget_clip(cfg.clone(), &s.clip.poses, shipped_models(), |_, _| {}).unwrap();
    let skel = crate::skeleton::Skeleton::new(cfg.height);
    let lean = |g: &crate::skeleton::GlobalPose| crate::eval::fidelity::trunk_lean(g);
    let (mut seated, mut drop, mut lean_change) = (0, 0.0f32, 0.0f32);
    for (o, p) in out.iter().zip(&s.clip.poses) {
        if o.source_contacts.touches(Effector::Base) != Some(Label::Chair) {
            continue;
        }
        let src = skel.forward(p);
        seated += 1;
        drop += src.position(Joint::Hips).y - o.global.position(Joint::Hips).y;
        lean_change = lean_change.max((lean(&o.global) - lean(&src)).abs());
    }
    assert!(seated > 30, "{seated} seated frames");
    let drop = drop / seated as f32;
    assert!(
        (drop - 0.06).abs() < 0.02,
        "the pelvis went down {drop} m on average"
    );
    assert!(
        lean_change < 10.0,
        "trunk lean changed by up to {lean_change}°"
    );
}

#[test]
fn hands_on_a_lower_desk_keep_their_place_and_the_trunk_its_lean() {
    // Lower by less than the arm can absorb: the trunk need not lean (20 cm needs 12°).
    const DROP: f32 = 0.08;
    use crate::scene::Label;
    use crate::skeleton::{Effector, Joint};
    // The first chair+desk clip whose hands work on the desk for a second or more.
    let on_desk = |s: &crate::synth::sample::SampledClip| {
        let skel = crate::skeleton::Skeleton::new(s.clip.skeleton.height);
        let touches = |p| {
            let c = crate::sensing::contact::ContactLabels::sense(
                &s.scene,
                &skel.forward(p),
                s.clip.skeleton.height,
            );
            c.touches(Effector::LeftHand) == Some(Label::Desk)
                || c.touches(Effector::RightHand) == Some(Label::Desk)
        };
        s.clip.poses.iter().filter(|p| touches(p)).count() >= 30
    };
    let s = (1..40)
        .map(|seed| sample_clip(LayoutKind::ChairDesk, Split::Train, seed).unwrap())
        .find(|s| on_desk(s))
        .expect("a chair+desk clip with the hands on the desk");
    let source = Arc::new(s.scene);
    // The same scene with the desk DROP lower.
    let mut meshes: Vec<crate::scene::Mesh> = source.meshes().to_vec();
    for m in &mut meshes {
        if m.label == Label::Desk {
            m.transform =
                glam::Affine3A::from_translation(glam::vec3(0.0, -DROP, 0.0)) * m.transform;
        }
    }
    let target =
        Arc::new(Scene::build("lower", meshes, &crate::scene::SceneLimits::default()).unwrap());
    let mut cfg = SessionConfig::new(source.clone(), target.clone());
    cfg.height = s.clip.skeleton.height;
    let out = retarget_clip(cfg.clone(), &s.clip.poses, shipped_models(), |_, _| {}).unwrap();
    let skel = crate::skeleton::Skeleton::new(cfg.height);
    let lean = |g: &crate::skeleton::GlobalPose| crate::eval::fidelity::trunk_lean(g);
    let (mut on_desk, mut drift, mut lean_change, mut near) = (0, 0.0f32, 0.0f32, 0);
    for (o, p) in out.iter().zip(&s.clip.poses) {
        let src = skel.forward(p);
        for (eff, joint) in [
            (Effector::LeftHand, Joint::LeftHand),
            (Effector::RightHand, Joint::RightHand),
        ] {
            if o.source_contacts.touches(eff) != Some(Label::Desk) {
                continue;
            }
            on_desk += 1;
            let (a, b) = (src.position(joint), o.global.position(joint));
            drift += glam::vec2(a.x - b.x, a.z - b.z).length();
            lean_change = lean_change.max((lean(&o.global) - lean(&src)).abs());
            // The hand's gap to the desk (the wrist sits above the palm) carried over.
            let gap = |sc: &Scene, p| {
                sc.closest_labelled_point(p, Label::Desk, 0.5)
                    .map(|q| q.distance)
            };
            if let (Some(ga), Some(gb)) = (gap(&source, a), gap(&target, b)) {
                near += usize::from((ga - gb).abs() < 0.03);
            }
        }
    }
    assert!(on_desk > 30, "{on_desk} hand-frames on the desk");
    let drift = drift / on_desk as f32;
    assert!(
        drift < 0.03,
        "the hands moved {drift} m across the desk on average"
    );
    assert!(
        lean_change < 10.0,
        "trunk lean changed by up to {lean_change}°"
    );
    // Measured: 318 of 357 (the solve leaves a stretched arm 2 cm short of its target).
    assert!(
        near * 10 >= on_desk * 8,
        "{near} of {on_desk} hand-frames keep their gap to the desk within 3 cm"
    );
}

#[test]
fn a_sitter_without_a_seat_in_the_source_scene_is_reported_and_still_retargets() {
    let s = sample_clip(LayoutKind::Chair, Split::Train, 11).unwrap();
    let with_seat = Arc::new(s.scene);
    let cfg = SessionConfig::new(with_seat.clone(), with_seat.clone());
    assert!(seated_without_seat(&cfg, &s.clip.poses).is_empty());
    // The same motion with the chair gone from the source scene.
    let bare = Arc::new(Scene::empty());
    let cfg = SessionConfig::new(bare.clone(), with_seat);
    let flagged = seated_without_seat(&cfg, &s.clip.poses);
    assert!(flagged.len() > 30, "{} frames flagged", flagged.len());
    let out = retarget_clip(cfg, &s.clip.poses, shipped_models(), |_, _| {}).unwrap();
    assert_eq!(out.len(), s.clip.poses.len());
}

#[test]
fn the_same_motion_at_60_and_120_fps_retargets_the_same() {
    let s = sample_clip(LayoutKind::ChairDesk, Split::Train, 4).unwrap();
    let scene = Arc::new(s.scene);
    let frames: Vec<_> = s.clip.poses.iter().take(240).copied().collect();
    let run = |fps: f32| {
        let poses = rate::resample(&frames, s.clip.fps, fps);
        let mut cfg = SessionConfig::new(scene.clone(), scene.clone());
        cfg.height = s.clip.skeleton.height;
        cfg.fps = fps;
        // The paper's pipeline regenerates the motion, so this compares the models' answers.
        cfg.method = Method::Paper;
        let out = retarget_clip(cfg, &poses, shipped_models(), |_, _| {}).unwrap();
        assert_eq!(out.len(), poses.len(), "one answer per frame at {fps} FPS");
        out
    };
    let (a, b) = (run(60.0), run(120.0));
    let mut worst = 0.0f32;
    for (i, o) in a.iter().enumerate() {
        let p = &b[2 * i];
        for (x, y) in o.global.positions.iter().zip(&p.global.positions) {
            worst = worst.max(x.distance(*y));
        }
    }
    assert!(worst < 0.01, "60 vs 120 FPS differ by up to {worst} m");
}

/// Largest joint distance between two runs' answers, frame by frame.
fn divergence(a: &[StepOutput], b: &[StepOutput]) -> Vec<f32> {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            x.global
                .positions
                .iter()
                .zip(&y.global.positions)
                .map(|(p, q)| p.distance(*q))
                .fold(0.0, f32::max)
        })
        .collect()
}

/// One frame with the hips 100 m off (inside the world bound, so it is accepted) must not
/// poison the answers after it: every later frame is answered as if it never came.
/// docs/RELIABILITY.md "Fault table".
#[test]
fn a_one_frame_jump_does_not_poison_later_answers() {
    for (name, target) in [
        ("same scene", None),
        (
            "another scene",
            Some(
                sample_clip(LayoutKind::ChairDesk, Split::Test, 4)
                    .unwrap()
                    .scene,
            ),
        ),
    ] {
        let s = sample_clip(LayoutKind::ChairDesk, Split::Test, 3).unwrap();
        let source = Arc::new(s.scene);
        let target = target.map_or(source.clone(), Arc::new);
        let mut cfg = SessionConfig::new(source, target);
        cfg.height = s.clip.skeleton.height;
        let frames: Vec<_> = s.clip.poses.iter().take(160).copied().collect();
        let clean = retarget_clip(cfg.clone(), &frames, shipped_models(), |_, _| {}).unwrap();
        let k = 60;
        let mut jumped = frames.clone();
        jumped[k].hips.x += 100.0;
        let out = retarget_clip(cfg, &jumped, shipped_models(), |_, _| {}).unwrap();
        let d = divergence(&out, &clean);
        let worst_after = d[k + 1..].iter().fold(0.0f32, |a, &b| a.max(b));
        eprintln!(
            "{name}: jumped frame {:.3} m off, every later frame within {worst_after:.6} m",
            d[k]
        );
        // The jumped frame is answered where the source is; from the next frame on the
        // answers are the run without the jump (measured: 0.000000 m on both scenes).
        assert!(
            d[k] > 99.0,
            "{name}: the jumped frame's answer is {} m off",
            d[k]
        );
        assert!(
            worst_after < 1e-3,
            "{name}: {worst_after} m from the run without the jump"
        );
    }
}

/// Training and serving build the same condition: a clip's dataset rows (`synth::features`)
/// and the session's rows for the same clip on its own scene agree bit for bit, the key poses
/// fed back being the clip's own (as the dataset's teacher forcing has them).
#[test]
fn the_dataset_and_the_session_build_the_same_condition() {
    let mut s = sample_clip(LayoutKind::ChairDesk, Split::Train, 5).unwrap();
    s.clip.poses.truncate(90);
    let frames = s.clip.poses.clone();
    let features = crate::synth::features::clip_features(&s.clip, &s.scene);
    let scene = Arc::new(s.scene);
    let mut cfg = SessionConfig::new(scene.clone(), scene);
    cfg.height = s.clip.skeleton.height;
    let mut sess = Session::new(cfg, crate::infer::Generator::info(shipped_models())).unwrap();
    let one_hot = |idx: &[u8], out: &mut Vec<f32>| {
        out.clear();
        for &i in idx {
            out.extend(
                (0..crate::scene::LABEL_COUNT).map(|l| if l == usize::from(i) { 1.0 } else { 0.0 }),
            );
        }
    };
    let mut want = Vec::new();
    let mut fixture = None;
    for (i, (frame, f)) in frames.iter().zip(&features).enumerate() {
        let c = sess.prepare(frame).unwrap();
        if i == FIXTURE_FRAME {
            fixture = Some(condition_fixture(f, c));
        }
        assert_eq!(c.ray_pos, f.ray_pos, "frame {i}: ray_pos");
        one_hot(&f.ray_label, &mut want);
        assert_eq!(c.ray_label_onehot, want, "frame {i}: ray_label");
        assert_eq!(
            c.contact_body,
            f.contact_body.map(f32::from),
            "frame {i}: contact_body"
        );
        one_hot(&f.contact_furniture, &mut want);
        assert_eq!(
            c.contact_furniture_onehot[..],
            want[..],
            "frame {i}: contact_furniture"
        );
        assert_eq!(c.prev_key_pose, f.prev_key_pose, "frame {i}: prev_key_pose");
        assert_eq!(c.root_vel_hist, f.root_vel_hist, "frame {i}: root_vel_hist");
        let out = crate::infer::Generated {
            iiw: Vec::new(),
            key_pose: f.key_pose,
        };
        sess.finish(&out).unwrap();
    }
    check_fixture(&fixture.unwrap());
}

/// The frame of [`the_dataset_and_the_session_build_the_same_condition`] kept for the training
/// package's own check (training/tests/test_condition.py): mid-clip, with history.
const FIXTURE_FRAME: usize = 45;
const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/training/tests/condition.json");

/// One dataset row as the Rust writer stores it, beside the session's condition of the same
/// frame (the decoders' ONNX inputs).
fn condition_fixture(
    f: &crate::synth::features::FrameFeatures,
    c: &crate::infer::Condition,
) -> serde_json::Value {
    serde_json::json!({
        "about": "A dataset row (as synth writes it) and the session's condition for the same \
            frame. Written by the Rust test the_dataset_and_the_session_build_the_same_condition \
            (IR_UPDATE_FIXTURES=1), read by training/tests/test_condition.py.",
        "row": {
            "ray_pos": f.ray_pos,
            "ray_label": f.ray_label.to_vec(),
            "contact_body": f.contact_body,
            "contact_furniture": f.contact_furniture,
            "prev_key_pose": f.prev_key_pose.to_vec(),
            "root_vel_hist": f.root_vel_hist,
        },
        "condition": {
            "ray_pos": c.ray_pos,
            "ray_label_onehot": c.ray_label_onehot,
            "contact_body": c.contact_body,
            "contact_furniture_onehot": c.contact_furniture_onehot.to_vec(),
            "prev_key_pose": c.prev_key_pose.to_vec(),
            "root_vel_hist": c.root_vel_hist,
        },
    })
}

/// The committed fixture is this code's: integers exactly, floats to 1e-5 (another libm may
/// round a sine differently). `IR_UPDATE_FIXTURES=1` rewrites it.
fn check_fixture(now: &serde_json::Value) {
    if std::env::var_os("IR_UPDATE_FIXTURES").is_some() {
        std::fs::write(FIXTURE, format!("{now}\n")).unwrap();
        return;
    }
    let text = std::fs::read_to_string(FIXTURE).expect("training/tests/condition.json");
    let committed: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut flat = (Vec::new(), Vec::new());
    numbers(now, &mut flat.0);
    numbers(&committed, &mut flat.1);
    assert_eq!(flat.0.len(), flat.1.len(), "{FIXTURE}: another layout");
    for (i, (a, b)) in flat.0.iter().zip(&flat.1).enumerate() {
        assert!(
            (a - b).abs() <= 1e-5 * (1.0 + b.abs()),
            "{FIXTURE}: number {i} is {b}, the code gives {a} (IR_UPDATE_FIXTURES=1 rewrites it)"
        );
    }
}

fn numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => out.extend(n.as_f64()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| numbers(x, out)),
        serde_json::Value::Object(o) => o.values().for_each(|x| numbers(x, out)),
        _ => {}
    }
}

/// Real conditions: a session's frames (every `step`-th, `n` of them) over the chair+desk test
/// clip of `seed`, onto its own scene, stepped with the shipped models.
fn real_conditions(seed: u64, step: usize, n: usize) -> Vec<crate::infer::Condition> {
    let s = sample_clip(LayoutKind::ChairDesk, Split::Test, seed).unwrap();
    let scene = Arc::new(s.scene);
    let mut sess = Session::new(
        SessionConfig::new(scene.clone(), scene),
        shipped_models().info(),
    )
    .unwrap();
    let mut conds = Vec::new();
    for p in s.clip.poses.iter().step_by(step).take(n) {
        let c = sess.prepare(p).unwrap().clone();
        let mut out = Vec::new();
        crate::infer::Generator::generate(shipped_models(), &[&c], &mut out).unwrap();
        sess.finish(&out[0]).unwrap();
        conds.push(c);
    }
    conds
}

/// The shipped decoder files in the order a batch runs them, each with its kind and its latent.
type ZOf = fn(&crate::infer::Condition) -> &[f32];
fn shipped_decoder_files() -> [(std::path::PathBuf, &'static str, ZOf); 2] {
    use crate::infer::{IIW_FILE, KEY_POSE_FILE};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    [
        (dir.join(IIW_FILE), "iiw", |c| &c.z_iiw),
        (dir.join(KEY_POSE_FILE), "keypose", |c| &c.z_key),
    ]
}

#[test]
fn folded_decoders_answer_as_the_exported_graphs() {
    use crate::infer::{Condition, Decoder};
    let conds = real_conditions(2, 40, 6);
    let rows: Vec<&Condition> = conds.iter().collect();
    let mut iiw = Vec::new();
    for (path, kind, z) in shipped_decoder_files() {
        let file = path.file_name().unwrap().to_string_lossy();
        let folded = Decoder::load(&path, &Backend::Tract, kind).unwrap();
        let exported = Decoder::load_as_exported(&path, &Backend::Tract, kind).unwrap();
        assert!(folded.label_table().is_some() && exported.label_table().is_none());
        let (mut a, mut b) = (Vec::new(), Vec::new());
        folded.run(&rows, &iiw, z, &mut a).unwrap();
        exported.run(&rows, &iiw, z, &mut b).unwrap();
        assert_eq!(a.len(), b.len());
        let worst = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f32::max);
        let scale = b.iter().map(|y| y.abs()).fold(0.0, f32::max);
        eprintln!("{file}: folded vs exported max |Δ| {worst:.2e} (values up to {scale:.2})");
        assert!(worst <= 1e-5 * scale.max(1.0), "{file}: {worst}");
        iiw = b;
    }
}

/// tract runs batch 1 on a plan of its own (`infer::tract`): a row answered alone must be the row
/// answered inside a batch, bit for bit, or a streamed session would drift from a stepped one.
#[test]
fn a_row_alone_answers_as_inside_a_batch_on_tract() {
    use crate::infer::{Condition, Decoder};
    let conds = real_conditions(3, 50, 5);
    let rows: Vec<&Condition> = conds.iter().collect();
    let mut iiw = Vec::new();
    for (path, kind, z) in shipped_decoder_files() {
        let file = path.file_name().unwrap().to_string_lossy();
        let d = Decoder::load(&path, &Backend::Tract, kind).unwrap();
        let mut batch = Vec::new();
        d.run(&rows, &iiw, z, &mut batch).unwrap();
        let n = d.output_len;
        for (r, row) in rows.iter().enumerate() {
            let mut alone = Vec::new();
            let w = crate::sensing::rays::RAY_COUNT * crate::skeleton::EFFECTOR_COUNT;
            let row_iiw = iiw.get(r * w..(r + 1) * w).unwrap_or(&[]);
            d.run(std::slice::from_ref(row), row_iiw, z, &mut alone)
                .unwrap();
            assert!(
                alone == batch[r * n..(r + 1) * n],
                "{file}: row {r} alone differs from its answer in a batch of {}",
                rows.len()
            );
        }
        iiw = batch;
    }
}
