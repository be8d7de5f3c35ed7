//! Pictures of synthesized clips: a few frames of each, with rays coloured by IIW.

use crate::render::{self, RenderError, sheet};
use crate::scene::Scene;
use crate::synth::motion::perform::Clip;

/// Render frames `frames` of `clip` (each a top + side view) at `size` px per view.
pub fn clip_cells(
    clip: &Clip,
    scene: &Scene,
    frames: &[usize],
    size: u32,
    title: &str,
) -> Result<Vec<tiny_skia::Pixmap>, RenderError> {
    frames
        .iter()
        .filter(|&&i| i < clip.len())
        .map(|&i| {
            let title = format!("{title} f{i} {}", clip.segments[i]);
            render::pose_cell(scene, &clip.global(i), clip.skeleton.height, title, size)
        })
        .collect()
}

/// `n` evenly spaced frame indices of a clip, skipping the walk at both ends.
pub fn spread(clip: &Clip, n: usize) -> Vec<usize> {
    let at: Vec<usize> = (0..clip.len())
        .filter(|&i| clip.segments[i] != "walk")
        .collect();
    let (lo, hi) = (
        at.first().copied().unwrap_or(0),
        at.last().copied().unwrap_or(0),
    );
    (0..n)
        .map(|k| lo + (hi - lo) * k / (n.max(2) - 1))
        .collect()
}

/// A contact sheet of several clips, one row each.
pub fn sheet_png(rows: &[Vec<tiny_skia::Pixmap>], columns: usize) -> Result<Vec<u8>, RenderError> {
    let cells: Vec<tiny_skia::Pixmap> = rows.iter().flatten().cloned().collect();
    sheet::tile_png(&cells, columns)
}

/// One row per layout kind (train split, first clip that passes the checks for `seed`), `n`
/// frames each.
pub fn catalog_sheet(seed: u64, n: usize, size: u32) -> Result<Vec<u8>, RenderError> {
    use crate::synth::catalog::sample_script;
    use crate::synth::check::check;
    use crate::synth::furniture::{Layout, LayoutKind, Split};
    use crate::synth::motion::perform::perform;
    use crate::synth::script::bind;
    use rand::SeedableRng;
    let mut rows = Vec::new();
    for kind in LayoutKind::ALL {
        for attempt in 0..20u64 {
            let mut rng =
                rand_chacha::ChaCha8Rng::seed_from_u64(seed * 1000 + kind as u64 * 50 + attempt);
            let layout = Layout::sample(kind, Split::Train, &mut rng);
            let Ok(scene) = layout.scene() else { continue };
            let script = sample_script(kind, Split::Train, &mut rng);
            let Ok(b) = bind(&script, &layout, &scene) else {
                continue;
            };
            let clip = perform(&b.plan);
            if !check(&clip, &scene).0.failures().is_empty() {
                continue;
            }
            rows.push(clip_cells(
                &clip,
                &scene,
                &spread(&clip, n),
                size,
                kind.name(),
            )?);
            break;
        }
    }
    sheet_png(&rows, n)
}

/// Paired execution at a glance: one row per pair rule, source and target at the same instants
/// (two frames each: mid-activity and late).
pub fn pairs_sheet(seed: u64, size: u32) -> Result<Vec<u8>, RenderError> {
    use crate::synth::catalog::sample_script;
    use crate::synth::check::check;
    use crate::synth::furniture::Split;
    use crate::synth::motion::perform::perform;
    use crate::synth::pairs::PAIR_RULES;
    use crate::synth::script::bind;
    use rand::SeedableRng;
    let mut rows = Vec::new();
    for (r, rule) in PAIR_RULES.iter().enumerate().skip(5) {
        for attempt in 0..30u64 {
            let mut rng =
                rand_chacha::ChaCha8Rng::seed_from_u64(seed * 1000 + r as u64 * 50 + attempt);
            let (src, dst) = rule.sample(&mut rng);
            let script = sample_script(src.kind, Split::Test, &mut rng);
            let made: Option<Vec<_>> = [&src, &dst]
                .iter()
                .map(|l| {
                    let scene = l.scene().ok()?;
                    let b = bind(&script, l, &scene).ok()?;
                    let clip = perform(&b.plan);
                    check(&clip, &scene)
                        .0
                        .failures()
                        .is_empty()
                        .then_some((clip, scene))
                })
                .collect();
            let Some(made) = made else { continue };
            // Instants inside the activities, the same for both (the pair shares its timings).
            let t_at = script.walk_in + script.turn + script.transition;
            let frames: Vec<usize> = [0.4f32, 0.8]
                .iter()
                .map(|f| ((t_at + f * script.activity_time()) * 30.0) as usize)
                .collect();
            let mut cells = Vec::new();
            for (i, (clip, scene)) in made.iter().enumerate() {
                let role = if i == 0 { "source" } else { "target" };
                cells.extend(clip_cells(
                    clip,
                    scene,
                    &frames,
                    size,
                    &format!("{} {role}", rule.name()),
                )?);
            }
            // Order: source f0, target f0, source f1, target f1.
            let [a, b, c, d]: [tiny_skia::Pixmap; 4] = cells
                .try_into()
                .map_err(|_| RenderError::Encode("pair cells".into()))?;
            rows.push(vec![a, c, b, d]);
            break;
        }
    }
    sheet_png(&rows, 4)
}

/// Performance styles at a glance (docs/DATA.md "Variety"): one row per style on a chair (test
/// shapes), three frames: early and late in its rest step, and walking away.
pub fn style_sheet(seed: u64, size: u32) -> Result<Vec<u8>, RenderError> {
    use crate::synth::catalog::{sample_script, with_style};
    use crate::synth::check::check;
    use crate::synth::furniture::{Layout, LayoutKind, Split};
    use crate::synth::motion::perform::perform;
    use crate::synth::script::{Activity, bind};
    use crate::synth::style::{StyleKind, style_of};
    use rand::SeedableRng;
    let mut rows = Vec::new();
    for (k, kind) in StyleKind::VARIED.into_iter().enumerate() {
        for attempt in 0..40u64 {
            let mut rng =
                rand_chacha::ChaCha8Rng::seed_from_u64(seed * 1000 + k as u64 * 50 + attempt);
            let layout = Layout::sample(LayoutKind::Chair, Split::Test, &mut rng);
            let Ok(scene) = layout.scene() else { continue };
            let script = sample_script(LayoutKind::Chair, Split::Test, &mut rng);
            let script = with_style(script, style_of(kind, &mut rng), 3.5);
            let Ok(b) = bind(&script, &layout, &scene) else {
                continue;
            };
            let clip = perform(&b.plan);
            if !check(&clip, &scene).0.failures().is_empty() {
                continue;
            }
            let Some(i) = b.activities.iter().position(|&a| a == Activity::Rest) else {
                continue;
            };
            let t0 = script.walk_in
                + script.turn
                + script.transition
                + script.steps[..i].iter().map(|s| s.duration).sum::<f32>();
            let t1 = t0 + script.steps[i].duration;
            let walk = script.duration() - 0.5 * script.walk_out;
            let frames: Vec<usize> = [t0 + 0.35 * (t1 - t0), t0 + 0.75 * (t1 - t0), walk]
                .iter()
                .map(|t| (t * 30.0) as usize)
                .collect();
            rows.push(clip_cells(&clip, &scene, &frames, size, kind.name())?);
            break;
        }
    }
    sheet_png(&rows, 3)
}
