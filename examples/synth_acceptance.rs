//! Acceptance of the synthesizer per layout kind: for N seeds per kind, bind + perform + check
//! one script and report which checks fail. `cargo run --release --example synth_acceptance [N]`

use interfacerays::synth::catalog::sample_script;
use interfacerays::synth::check::check;
use interfacerays::synth::furniture::{Layout, LayoutKind, Split};
use interfacerays::synth::motion::perform::perform;
use interfacerays::synth::script::bind;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    println!("| kind | split | accepted | first failing check (count) |\n|---|---|---:|---|");
    for kind in LayoutKind::ALL {
        for split in Split::ALL {
            let mut ok = 0;
            let mut why: BTreeMap<String, usize> = BTreeMap::new();
            for seed in 0..n {
                let mut rng = ChaCha8Rng::seed_from_u64(seed * 31 + kind as u64);
                let layout = Layout::sample(kind, split, &mut rng);
                let scene = layout.scene().expect("sampled layouts build");
                let script = sample_script(kind, split, &mut rng);
                let reason = match bind(&script, &layout, &scene) {
                    Err(interfacerays::synth::script::BindError::NoRoomToStand) => {
                        Some("bind_no_room".into())
                    }
                    Err(interfacerays::synth::script::BindError::Unreachable { .. }) => {
                        Some("bind_unreachable".into())
                    }
                    Err(e) => Some(format!("bind: {e}")),
                    Ok(b) => check(&perform(&b.plan), &scene).0.rejection(),
                };
                match reason {
                    None => ok += 1,
                    Some(r) => *why.entry(r).or_default() += 1,
                }
            }
            let why: Vec<String> = why.iter().map(|(k, v)| format!("{k} ({v})")).collect();
            println!(
                "| {} | {split:?} | {ok}/{n} | {} |",
                kind.name(),
                why.join(", ")
            );
        }
    }
}
