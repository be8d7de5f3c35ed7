//! The decoders' ONNX `metadata_props`, read straight from the file bytes (the tract backend does
//! not expose model metadata, so both backends share this reader), and the check that a model was
//! trained for the feature layout this build computes.

use super::InferError;
use crate::sensing::rays::{LAYOUT_VERSION, PATTERN, RayPatternParams};
use std::collections::BTreeMap;
use std::path::Path;

/// What a shipped decoder says about itself (`training/interfacerays_training/export.py`).
#[derive(Clone, Debug, PartialEq)]
pub struct DecoderMeta {
    pub kind: String,
    pub variant: String,
    pub layout_version: u32,
    pub latent_dim: usize,
    pub training_data_sha256: String,
    pub git_commit: String,
    pub props: BTreeMap<String, String>,
}

/// `ModelProto.metadata_props` (field 14, repeated `StringStringEntryProto {key = 1, value = 2}`).
pub fn read_props(bytes: &[u8]) -> Result<BTreeMap<String, String>, String> {
    let mut out = BTreeMap::new();
    let mut r = Wire { b: bytes, i: 0 };
    while !r.done() {
        let (field, wire) = r.key()?;
        match (field, wire) {
            (14, 2) => {
                let entry = r.bytes()?;
                let mut e = Wire { b: entry, i: 0 };
                let (mut k, mut v) = (String::new(), String::new());
                while !e.done() {
                    let (f, w) = e.key()?;
                    match (f, w) {
                        (1, 2) => k = utf8(e.bytes()?)?,
                        (2, 2) => v = utf8(e.bytes()?)?,
                        _ => e.skip(w)?,
                    }
                }
                out.insert(k, v);
            }
            _ => r.skip(wire)?,
        }
    }
    Ok(out)
}

fn utf8(b: &[u8]) -> Result<String, String> {
    String::from_utf8(b.to_vec()).map_err(|_| "metadata string is not UTF-8".to_string())
}

/// Minimal protobuf wire-format walker: enough to find one repeated message field.
struct Wire<'a> {
    b: &'a [u8],
    i: usize,
}

impl<'a> Wire<'a> {
    fn done(&self) -> bool {
        self.i >= self.b.len()
    }

    fn varint(&mut self) -> Result<u64, String> {
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let byte = *self.b.get(self.i).ok_or("truncated varint")?;
            self.i += 1;
            v |= u64::from(byte & 0x7f) << shift;
            if byte & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err("varint longer than 10 bytes".into())
    }

    fn key(&mut self) -> Result<(u64, u8), String> {
        let k = self.varint()?;
        Ok((k >> 3, (k & 7) as u8))
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.i.checked_add(n).filter(|&e| e <= self.b.len());
        let end = end.ok_or("field runs past the end of the file")?;
        let s = &self.b[self.i..end];
        self.i = end;
        Ok(s)
    }

    fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.varint()? as usize;
        self.take(n)
    }

    fn skip(&mut self, wire: u8) -> Result<(), String> {
        match wire {
            0 => self.varint().map(|_| ()),
            1 => self.take(8).map(|_| ()),
            2 => self.bytes().map(|_| ()),
            5 => self.take(4).map(|_| ()),
            w => Err(format!("unsupported protobuf wire type {w}")),
        }
    }
}

impl DecoderMeta {
    /// Read and check the metadata of the decoder file at `path` (bytes already loaded).
    pub fn parse(path: &Path, bytes: &[u8]) -> Result<DecoderMeta, InferError> {
        let bad = |msg: String| InferError::Model {
            file: path.display().to_string(),
            msg,
        };
        let props = read_props(bytes).map_err(|e| bad(format!("not an ONNX model: {e}")))?;
        let get = |k: &str| {
            props.get(k).cloned().ok_or_else(|| {
                bad(format!(
                    "metadata_props has no `{k}` (not exported by our training package?)"
                ))
            })
        };
        let layout_version: u32 = get("feature_layout_version")?
            .parse()
            .map_err(|_| bad("feature_layout_version is not an integer".into()))?;
        if layout_version != LAYOUT_VERSION {
            return Err(bad(format!(
                "feature layout version {layout_version}, this build computes version {LAYOUT_VERSION}: retrain or use a matching server"
            )));
        }
        let pattern: RayPatternParams = serde_json::from_str(&get("ray_pattern")?)
            .map_err(|e| bad(format!("ray_pattern metadata is not valid: {e}")))?;
        if pattern != PATTERN {
            return Err(bad(format!(
                "trained with ray pattern {pattern:?}, this build casts {PATTERN:?}"
            )));
        }
        let latent_dim = get("latent_dim")?
            .parse()
            .map_err(|_| bad("latent_dim is not an integer".into()))?;
        Ok(DecoderMeta {
            kind: get("model_kind")?,
            variant: get("variant")?,
            layout_version,
            latent_dim,
            training_data_sha256: get("training_data_sha256")?,
            git_commit: get("git_commit")?,
            props,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn varint(mut n: usize, out: &mut Vec<u8>) {
        while n >= 0x80 {
            out.push((n as u8 & 0x7f) | 0x80);
            n >>= 7;
        }
        out.push(n as u8);
    }

    /// One `metadata_props` entry as field 14 of a ModelProto.
    fn prop(k: &str, v: &str) -> Vec<u8> {
        let mut e = vec![0x0a];
        varint(k.len(), &mut e);
        e.extend_from_slice(k.as_bytes());
        e.push(0x12);
        varint(v.len(), &mut e);
        e.extend_from_slice(v.as_bytes());
        let mut out = vec![0x72];
        varint(e.len(), &mut out);
        out.extend(e);
        out
    }

    #[test]
    fn reads_metadata_props_and_skips_other_fields() {
        // ir_version (1, varint), producer_name (2, bytes), two metadata entries, opset (8, bytes)
        let mut b = vec![0x08, 0x08, 0x12, 0x03, b'a', b'b', b'c'];
        for (k, v) in [("model_kind", "iiw"), ("variant", "ours")] {
            b.extend(prop(k, v));
        }
        b.extend([0x42, 0x02, 0x08, 0x12]);
        let p = read_props(&b).unwrap();
        assert_eq!(p.get("model_kind").map(String::as_str), Some("iiw"));
        assert_eq!(p.get("variant").map(String::as_str), Some("ours"));
    }

    #[test]
    fn truncated_bytes_are_an_error() {
        assert!(read_props(&[0x72, 0x10, 0x0a]).is_err());
        assert!(read_props(&[0xff]).is_err());
    }

    #[test]
    fn layout_mismatch_is_refused_with_the_file_name() {
        let pattern = serde_json::to_string(&PATTERN).unwrap();
        let mut b = Vec::new();
        for (k, v) in [
            ("feature_layout_version", "999"),
            ("ray_pattern", pattern.as_str()),
            ("latent_dim", "32"),
        ] {
            b.extend(prop(k, v));
        }
        let err = DecoderMeta::parse(Path::new("m/iiw.onnx"), &b)
            .unwrap_err()
            .to_string();
        assert!(err.contains("m/iiw.onnx") && err.contains("999"), "{err}");
    }
}
