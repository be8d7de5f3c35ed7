//! Scene content id: SHA-256 over canonical triangles and labels, so the same furniture sent twice
//! (in any mesh or triangle order, any starting vertex) gets the same id.

use super::Label;
use obvhs::triangle::Triangle;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::fmt;

/// Hex SHA-256 of the canonical scene bytes.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(transparent)]
pub struct SceneId(String);

/// Canonical bytes of one triangle: label byte, then its three vertices as little-endian f32,
/// rotated (winding kept) so the lexicographically smallest vertex comes first; -0.0 becomes 0.0.
type CanonTri = [u8; 37];

impl SceneId {
    pub(super) fn of(tris: &[Triangle], labels: &[Label]) -> SceneId {
        let mut canon: Vec<CanonTri> = tris
            .iter()
            .zip(labels)
            .map(|(t, &l)| canonical(t, l))
            .collect();
        canon.sort_unstable();
        let mut h = Sha256::new();
        h.update(b"interfacerays-scene-v1");
        h.update((canon.len() as u64).to_le_bytes());
        for c in &canon {
            h.update(c);
        }
        SceneId(hex::encode(h.finalize()))
    }

    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// Parse a client-supplied id: 64 lower-case hex digits.
    pub fn parse(s: &str) -> Option<SceneId> {
        (s.len() == 64 && s.bytes().all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f')))
            .then(|| SceneId(s.to_string()))
    }
}

impl fmt::Display for SceneId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

fn vertex_bytes(v: glam::Vec3A) -> [u8; 12] {
    let mut out = [0u8; 12];
    for (i, c) in v.to_array().into_iter().enumerate() {
        let c = if c == 0.0 { 0.0f32 } else { c };
        out[i * 4..i * 4 + 4].copy_from_slice(&c.to_le_bytes());
    }
    out
}

fn canonical(t: &Triangle, label: Label) -> CanonTri {
    let v = [t.v0, t.v1, t.v2];
    let key = |i: usize| v[i].to_array().map(|c| if c == 0.0 { 0.0 } else { c });
    let start = (0..3)
        .min_by(|&a, &b| {
            key(a)
                .partial_cmp(&key(b))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let mut out = [0u8; 37];
    out[0] = label as u8;
    for k in 0..3 {
        let bytes = vertex_bytes(v[(start + k) % 3]);
        out[1 + k * 12..13 + k * 12].copy_from_slice(&bytes);
    }
    out
}
