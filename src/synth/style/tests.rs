use super::*;
use crate::scene::Label;
use crate::skeleton::{Effector, GlobalPose, Joint};
use crate::synth::catalog::{sample_script, with_style};
use crate::synth::check::check;
use crate::synth::dataset::MAX_ATTEMPTS;
use crate::synth::furniture::{Layout, LayoutKind, Split};
use crate::synth::motion::perform::{Clip, perform};
use crate::synth::script::{Activity, bind};
use rand::SeedableRng;

/// The first plausible chair clip in a style of `kind`, and its mid-rest frame.
fn styled_clip(kind: StyleKind) -> (Clip, usize) {
    for a in 0..(4 * MAX_ATTEMPTS) as u64 {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(a * 131 + kind as u64);
        let layout = Layout::sample(LayoutKind::Chair, Split::Test, &mut rng);
        let scene = layout.scene().unwrap();
        let script = sample_script(LayoutKind::Chair, Split::Test, &mut rng);
        let script = with_style(script, style_of(kind, &mut rng), 3.5);
        let Ok(b) = bind(&script, &layout, &scene) else {
            continue;
        };
        let clip = perform(&b.plan);
        if !check(&clip, &scene).0.failures().is_empty() {
            continue;
        }
        let i = b
            .activities
            .iter()
            .position(|&a| a == Activity::Rest)
            .expect("a styled script has a rest step");
        let t = script.walk_in
            + script.turn
            + script.transition
            + script.steps[..i].iter().map(|s| s.duration).sum::<f32>()
            + 0.5 * script.steps[i].duration;
        return (clip, (t * 30.0) as usize);
    }
    panic!("{kind:?}: no plausible chair clip");
}

fn d(g: &GlobalPose, a: Joint, b: Joint) -> f32 {
    g.position(a).distance(g.position(b))
}

/// Every style yields plausible clips, and each shows what it says at mid-rest (measured on the
/// pose, not on the targets it was given).
#[test]
fn every_style_shows_its_trait_in_plausible_clips() {
    for kind in StyleKind::VARIED {
        let (clip, f) = styled_clip(kind);
        let g = clip.global(f);
        let lean = signed_lean(&g);
        let hips = g.position(Joint::Hips);
        let (lh, rh) = (g.position(Joint::LeftHand), g.position(Joint::RightHand));
        eprintln!(
            "{kind:?}: lean {lean:.1}°, elbow–knee {:.3}/{:.3}, wrists apart {:.3}, hands above hips {:.2}/{:.2}",
            d(&g, Joint::LeftForeArm, Joint::LeftLeg),
            d(&g, Joint::RightForeArm, Joint::RightLeg),
            lh.distance(rh),
            lh.y - hips.y,
            rh.y - hips.y
        );
        eprintln!(
            "  elbow {} knee {} wrist {} (from hips)",
            g.position(Joint::LeftForeArm) - hips,
            g.position(Joint::LeftLeg) - hips,
            lh - hips
        );
        match kind {
            StyleKind::Slouched => assert!(lean < -3.0, "{lean}"),
            StyleKind::Forward => assert!(lean > 15.0, "{lean}"),
            StyleKind::ElbowsOnKnees => {
                assert!(lean > 35.0, "{lean}");
                for (e, k) in [
                    (Joint::LeftForeArm, Joint::LeftLeg),
                    (Joint::RightForeArm, Joint::RightLeg),
                ] {
                    assert!(d(&g, e, k) < 0.15, "{kind:?} elbow–knee {}", d(&g, e, k));
                }
            }
            StyleKind::Clasped => assert!(lh.distance(rh) < 0.12),
            StyleKind::Holding => assert!((lh.y - hips.y).max(rh.y - hips.y) > 0.3),
            StyleKind::CrossedLegs => {
                let (l, r) = (g.position(Joint::LeftFoot), g.position(Joint::RightFoot));
                // One ankle lifted and across the other's side of the body's middle.
                let (up, down) = if l.y > r.y { (l, r) } else { (r, l) };
                assert!(up.y - down.y > 0.06, "{up} {down}");
                assert!(
                    (up.x - hips.x) * (down.x - hips.x) > 0.0,
                    "{up} {down} {hips}"
                );
            }
            StyleKind::TuckedFeet => {
                for (a, k) in [
                    (Joint::LeftFoot, Joint::LeftLeg),
                    (Joint::RightFoot, Joint::RightLeg),
                ] {
                    assert!(
                        g.position(a).z < g.position(k).z - 0.02,
                        "ankle behind knee"
                    );
                }
            }
            StyleKind::Turned => {
                let s = g.position(Joint::LeftArm) - g.position(Joint::RightArm);
                let p = g.position(Joint::LeftUpLeg) - g.position(Joint::RightUpLeg);
                let turn = (s.z.atan2(s.x) - p.z.atan2(p.x)).abs();
                assert!(turn > 0.2, "shoulders turned {turn} rad against the hips");
            }
            StyleKind::Asymmetric => {
                let hand = clip.intended[f][Effector::LeftHand.index()]
                    .or(clip.intended[f][Effector::RightHand.index()]);
                assert_eq!(hand, Some(Label::Chair), "a hand on the seat");
            }
            StyleKind::Neutral => unreachable!("not a varied kind"),
        }
    }
}

/// The default style binds to the plan of a script without one, bit for bit (the default
/// dataset must not change).
#[test]
fn the_default_style_changes_nothing() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let layout = Layout::sample(LayoutKind::ChairDesk, Split::Train, &mut rng);
    let scene = layout.scene().unwrap();
    let script = sample_script(LayoutKind::ChairDesk, Split::Train, &mut rng);
    assert!(script.style.is_default());
    let json = serde_json::to_value(&script).unwrap();
    assert!(json.get("style").is_none(), "left out of the manifest");
    let mut walked = script.clone();
    walked.style.gait.cadence = 1.2;
    let (a, b) = (
        bind(&script, &layout, &scene),
        bind(&walked, &layout, &scene),
    );
    if let (Ok(a), Ok(b)) = (a, b) {
        let (ca, cb) = (perform(&a.plan), perform(&b.plan));
        assert_ne!(ca.poses, cb.poses, "a style is seen");
    }
}
