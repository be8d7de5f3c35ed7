//! One plausible clip of a layout kind from a seed: sample layout + script, bind, perform, check,
//! retry with the next attempt seed. Used by `synth-clip`, the retargeting tests and examples.

use super::catalog::sample_script;
use super::check::{ClipReport, check};
use super::dataset::MAX_ATTEMPTS;
use super::furniture::{Layout, LayoutKind, Split};
use super::motion::perform::{Clip, perform};
use super::script::bind;
use crate::scene::Scene;
use rand::SeedableRng;

/// A checked clip with the furniture it was performed against.
pub struct SampledClip {
    pub layout: Layout,
    pub scene: Scene,
    pub clip: Clip,
    pub report: ClipReport,
    pub activities: Vec<String>,
}

/// The first of up to `MAX_ATTEMPTS` attempts (seeds `seed·1000 + attempt`) that binds and passes
/// every plausibility check; the error names the last failure.
pub fn sample_clip(kind: LayoutKind, split: Split, seed: u64) -> Result<SampledClip, String> {
    let mut last = String::new();
    for attempt in 0..MAX_ATTEMPTS as u64 {
        let mut rng =
            rand_chacha::ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1000).wrapping_add(attempt));
        let layout = Layout::sample(kind, split, &mut rng);
        let scene = layout.scene().map_err(|e| e.to_string())?;
        let script = sample_script(kind, split, &mut rng);
        let bound = match bind(&script, &layout, &scene) {
            Ok(b) => b,
            Err(e) => {
                last = e.to_string();
                continue;
            }
        };
        let clip = perform(&bound.plan);
        let (report, _) = check(&clip, &scene);
        if let Some(f) = report.failures().first() {
            last = f.clone();
            continue;
        }
        return Ok(SampledClip {
            layout,
            scene,
            clip,
            report,
            activities: bound.activities.iter().map(|a| format!("{a:?}")).collect(),
        });
    }
    Err(format!(
        "no plausible {} clip for seed {seed} in {MAX_ATTEMPTS} attempts (last: {last})",
        kind.name()
    ))
}
