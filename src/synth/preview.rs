//! Pictures of synthesized clips: a few frames of each, with rays coloured by IIW.

use crate::render::{self, Frame, RenderError, RenderOptions, sheet};
use crate::scene::Scene;
use crate::sensing::contact::ContactLabels;
use crate::sensing::iiw::Iiw;
use crate::sensing::rays::InterFaceRays;
use crate::sensing::root::Root;
use crate::synth::motion::perform::Clip;

/// Render frames `frames` of `clip` (each a top + side view) at `size` px per view.
pub fn clip_cells(
    clip: &Clip,
    scene: &Scene,
    frames: &[usize],
    size: u32,
    title: &str,
) -> Result<Vec<tiny_skia::Pixmap>, RenderError> {
    let h = clip.skeleton.height;
    let opts = RenderOptions {
        extent: render::Extent::Fixed { side: 3.2 },
        ..RenderOptions::square(size)
    };
    frames
        .iter()
        .filter(|&&i| i < clip.len())
        .map(|&i| {
            let g = clip.global(i);
            let root = Root::from_pose(&g);
            let rays = InterFaceRays::sense(scene, &root);
            let contacts = ContactLabels::sense(scene, &g, h);
            let iiw = Iiw::sense(&rays, &g, &root, &contacts, h);
            let frame = Frame {
                pose: Some(&g),
                height: h,
                root: Some(root),
                rays: Some(&rays),
                iiw: Some(&iiw),
                contacts: Some(&contacts),
                title: Some(format!("{title} f{i} {}", clip.segments[i])),
                ..Frame::new(scene)
            };
            render::pixmap(&frame, &opts)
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
