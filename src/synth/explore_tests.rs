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
                    if f.is_empty() { ok += 1 } else { fails.push(format!("{:?} {}", b.activities, f.join("; "))) }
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
            let cells = super::preview::clip_cells(&clip, &scene, &super::preview::spread(&clip, 4), 300, kind.name()).unwrap();
            std::fs::write(format!("/tmp/explore-{}.png", kind.name()), super::preview::sheet_png(&[cells], 2).unwrap()).unwrap();
        }
        for f in fails.iter().take(6) {
            println!("    {f}");
        }
    }
}
