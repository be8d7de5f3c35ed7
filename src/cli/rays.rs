//! `rays`: cast the 540 InterFaceRays from a root on a scene and print them (with a pose, also
//! contacts, IIW and the key pose), as one JSON object or as a short summary. The JSON layout is
//! documented in docs/SENSING.md; change both together.

use super::pose_args::{load_pose, parse_root, pose_help};
use super::scene_args::{SceneArgs, scene_help};
use crate::scene::{Label, Scene};
use crate::sensing::contact::ContactLabels;
use crate::sensing::iiw::Iiw;
use crate::sensing::keypose::KeyPose;
use crate::sensing::rays::{
    HEIGHTS, InterFaceRays, LAYOUT_VERSION, MAX_HEIGHT, MAX_RADIUS, RADII, RAY_COUNT, VERTICAL_RAYS,
};
use crate::sensing::root::Root;
use crate::skeleton::{EFFECTOR_COUNT, Effector, FRAME_DIM, GlobalPose};
use anyhow::bail;
use serde::Serialize;
use std::io::Write;

const HELP: &str = concat!(
    r#"OUTPUT
  --json prints one JSON object (layout in docs/SENSING.md): layout_version, scene_id, root,
  the 540 rays (index, kind, dir, radius_or_height, point in the root frame, label), and with
  --pose also height, contacts, iiw [540 x 6] and key_pose [15 x 9]. Misses are the point
  [10, 10, 10] with label null. Without --json: hit counts per label, contacts, top IIW rays.

"#,
    pose_help!(),
    "\n\n",
    scene_help!(),
    r#"

EXAMPLE
  interfacerays rays --scene builtin:chair_desk --pose builtin:seated --json"#
);

/// How many of the strongest IIW rays the summary lists per effector.
const TOP_IIW: usize = 3;

#[derive(Debug, clap::Args)]
#[command(after_long_help = HELP)]
pub struct Args {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Root as X,Z,YAW: metres, metres, degrees (yaw 0 faces +Z, positive turns toward +X).
    /// Default with --pose: the pelvis on the ground, turned to the pelvis heading; required
    /// without a pose.
    #[arg(long, value_parser = parse_root, allow_hyphen_values = true)]
    pub root: Option<Root>,
    /// Pose JSON file (format in --help), or builtin:seated | builtin:standing. Adds contacts,
    /// IIW and the key pose.
    #[arg(long)]
    pub pose: Option<String>,
    /// Character height h in metres, for the contact spheres (radii × h/1.83) and IIW's
    /// u_b = h/4. Default: the pose's height (the file's "height", 1.8 for built-ins).
    #[arg(long, requires = "pose")]
    pub height: Option<f32>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let out = sense(&args)?;
    let text = if args.json {
        let mut t = serde_json::to_string(&out.json())?;
        t.push('\n');
        t
    } else {
        out.summary()
    };
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        // The reader went away (`| head`): nothing left to tell anyone.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.map_err(|e| anyhow::anyhow!("stdout: {e}")),
    }
}

/// Everything one `rays` run senses.
struct Sensed {
    spec: String,
    scene: Scene,
    root: Root,
    root_from_pose: bool,
    rays: InterFaceRays,
    posed: Option<Posed>,
}

/// What a pose adds.
struct Posed {
    height: f32,
    contacts: ContactLabels,
    iiw: Iiw,
    key_pose: KeyPose,
}

fn sense(args: &Args) -> anyhow::Result<Sensed> {
    if let Some(h) = args.height
        && !(h.is_finite() && h > 0.0)
    {
        bail!("--height must be a positive number of metres, got {h}");
    }
    let pose: Option<(f32, GlobalPose)> = match &args.pose {
        Some(spec) => {
            let (s, g) = load_pose(spec)?;
            Some((args.height.unwrap_or(s.height), g))
        }
        None => None,
    };
    let (root, root_from_pose) = match (args.root, &pose) {
        (Some(r), _) => (r, false),
        (None, Some((_, g))) => (Root::from_pose(g), true),
        (None, None) => bail!(
            "--root X,Z,YAW is required without --pose (with a pose it defaults to the pelvis' ground projection and heading)"
        ),
    };
    let scene = args.scene.load()?;
    let rays = InterFaceRays::sense(&scene, &root);
    let posed = pose.map(|(height, g)| {
        let contacts = ContactLabels::sense(&scene, &g, height);
        Posed {
            height,
            iiw: Iiw::sense(&rays, &g, &root, &contacts, height),
            contacts,
            key_pose: KeyPose::from_global(&g, &root),
        }
    });
    Ok(Sensed {
        spec: args.scene.scene.clone(),
        scene,
        root,
        root_from_pose,
        rays,
        posed,
    })
}

/// Where ray `index` sits in the pattern: vertical or horizontal, direction, r_j or y_k.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RaySlot {
    vertical: bool,
    dir: usize,
    radius_or_height: f32,
}

impl RaySlot {
    /// The same formulas as `sensing::rays::LOCAL_RAYS`, so the numbers are bit-identical.
    fn of(index: usize) -> RaySlot {
        if index < VERTICAL_RAYS {
            let j = index % RADII;
            RaySlot {
                vertical: true,
                dir: index / RADII,
                radius_or_height: MAX_RADIUS * (j + 1) as f32 / RADII as f32,
            }
        } else {
            let k = (index - VERTICAL_RAYS) % HEIGHTS;
            RaySlot {
                vertical: false,
                dir: (index - VERTICAL_RAYS) / HEIGHTS,
                radius_or_height: MAX_HEIGHT * (k + 1) as f32 / HEIGHTS as f32,
            }
        }
    }

    fn kind(self) -> &'static str {
        if self.vertical {
            "vertical"
        } else {
            "horizontal"
        }
    }
}

// The `--json` document (docs/SENSING.md). Field order is the order printed.

#[derive(Serialize)]
struct JsonReport<'a> {
    layout_version: u32,
    scene_id: &'a str,
    root: JsonRoot,
    rays: Vec<JsonRay>,
    #[serde(skip_serializing_if = "Option::is_none")]
    height: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    contacts: Option<JsonContacts>,
    #[serde(skip_serializing_if = "Option::is_none")]
    iiw: Option<Vec<[f32; EFFECTOR_COUNT]>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    key_pose: Option<Vec<[f32; FRAME_DIM]>>,
}

#[derive(Serialize)]
struct JsonRoot {
    x: f32,
    z: f32,
    yaw_deg: f32,
    yaw_rad: f32,
}

#[derive(Serialize)]
struct JsonRay {
    index: usize,
    kind: &'static str,
    dir: usize,
    radius_or_height: f32,
    point: [f32; 3],
    label: Label,
}

#[derive(Serialize)]
struct JsonContacts {
    body: [bool; EFFECTOR_COUNT],
    furniture: [Label; EFFECTOR_COUNT],
    effectors: [&'static str; EFFECTOR_COUNT],
}

impl Sensed {
    fn json(&self) -> JsonReport<'_> {
        let rays = (0..RAY_COUNT)
            .map(|index| {
                let slot = RaySlot::of(index);
                JsonRay {
                    index,
                    kind: slot.kind(),
                    dir: slot.dir,
                    radius_or_height: slot.radius_or_height,
                    point: self.rays.points[index].to_array(),
                    label: self.rays.labels[index],
                }
            })
            .collect();
        let p = self.posed.as_ref();
        JsonReport {
            layout_version: LAYOUT_VERSION,
            scene_id: self.scene.id().as_str(),
            root: JsonRoot {
                x: self.root.position.x,
                z: self.root.position.z,
                yaw_deg: self.root.yaw.to_degrees(),
                yaw_rad: self.root.yaw,
            },
            rays,
            height: p.map(|p| p.height),
            contacts: p.map(|p| JsonContacts {
                body: p.contacts.body,
                furniture: p.contacts.furniture,
                effectors: Effector::ALL.map(Effector::name),
            }),
            iiw: p.map(|p| p.iiw.w.to_vec()),
            key_pose: p.map(|p| p.key_pose.joints.iter().map(|f| f.to_array()).collect()),
        }
    }

    /// The human-readable report.
    fn summary(&self) -> String {
        let stats = self.scene.stats();
        let id = self.scene.id().as_str();
        let mut s = format!(
            "scene {} (id {}…, {} meshes, {} triangles)\n",
            self.spec,
            &id[..id.len().min(12)],
            stats.meshes,
            stats.triangles
        );
        s += &format!(
            "root x={} z={} yaw={}°{}\n",
            self.root.position.x,
            self.root.position.z,
            self.root.yaw.to_degrees(),
            if self.root_from_pose {
                " (from the pose)"
            } else {
                ""
            }
        );
        for (name, range) in [
            ("vertical rays", 0..VERTICAL_RAYS),
            ("horizontal rays", VERTICAL_RAYS..RAY_COUNT),
        ] {
            let mut counts = [0usize; crate::scene::LABEL_COUNT];
            for i in range.clone() {
                counts[self.rays.labels[i].index()] += 1;
            }
            let parts: Vec<String> = Label::ALL
                .iter()
                .filter(|l| counts[l.index()] > 0)
                .map(|l| format!("{} {}", l.name(), counts[l.index()]))
                .collect();
            s += &format!("{name} ({}): {}\n", range.len(), parts.join(", "));
        }
        let Some(p) = &self.posed else {
            return s;
        };
        let contacts: Vec<String> = Effector::ALL
            .iter()
            .map(|&e| {
                format!(
                    "{}={}",
                    e.name(),
                    p.contacts.touches(e).map_or("-", Label::name)
                )
            })
            .collect();
        s += &format!("height {} m\ncontacts: {}\n", p.height, contacts.join(" "));
        s += "top IIW rays per effector (ray: kind dir r|y label weight):\n";
        for e in Effector::ALL {
            let top = top_iiw(&p.iiw, e, TOP_IIW);
            let parts: Vec<String> = top
                .iter()
                .map(|&(i, w)| {
                    let slot = RaySlot::of(i);
                    format!(
                        "#{i}: {} d{} {}={:.3} {} {w:.3}",
                        slot.kind(),
                        slot.dir,
                        if slot.vertical { "r" } else { "y" },
                        slot.radius_or_height,
                        self.rays.labels[i],
                    )
                })
                .collect();
            let list = if parts.is_empty() {
                "none".to_string()
            } else {
                parts.join("; ")
            };
            s += &format!("  {:<10} {list}\n", e.name());
        }
        s
    }
}

/// The `n` rays with the largest non-zero weight for `e`, strongest first (ties: lower index).
fn top_iiw(iiw: &Iiw, e: Effector, n: usize) -> Vec<(usize, f32)> {
    let mut all: Vec<(usize, f32)> = iiw
        .w
        .iter()
        .enumerate()
        .map(|(i, row)| (i, row[e.index()]))
        .filter(|&(_, w)| w > 0.0)
        .collect();
    all.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    all.truncate(n);
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensing::rays::{LOCAL_RAYS, MISS_POINT};

    fn args(scene: &str, pose: Option<&str>, root: Option<Root>) -> Args {
        Args {
            scene: SceneArgs::new(scene),
            root,
            pose: pose.map(str::to_string),
            height: None,
            json: true,
        }
    }

    #[test]
    fn slots_match_the_ray_pattern() {
        for (i, ray) in LOCAL_RAYS.iter().enumerate() {
            let slot = RaySlot::of(i);
            let yaw = slot.dir as f32 * 18f32.to_radians();
            let out = glam::Vec3::new(yaw.sin(), 0.0, yaw.cos());
            if slot.vertical {
                let horiz = ray.origin.with_y(0.0);
                assert!((horiz - out * slot.radius_or_height).length() < 1e-5, "{i}");
            } else {
                assert_eq!(ray.origin.y, slot.radius_or_height, "{i}");
                assert!((ray.dir - out).length() < 1e-5, "{i}");
            }
        }
        assert_eq!(RaySlot::of(139).kind(), "vertical");
        assert_eq!(RaySlot::of(140).kind(), "horizontal");
        assert_eq!(RaySlot::of(539).dir, 19);
    }

    #[test]
    fn json_has_every_part_with_a_pose() {
        let out = sense(&args("builtin:chair_desk", Some("builtin:seated"), None)).unwrap();
        assert!(out.root_from_pose);
        let v = serde_json::to_value(out.json()).unwrap();
        assert_eq!(v["layout_version"], LAYOUT_VERSION);
        assert_eq!(v["scene_id"].as_str().unwrap().len(), 64);
        assert_eq!(v["rays"].as_array().unwrap().len(), RAY_COUNT);
        assert_eq!(v["iiw"].as_array().unwrap().len(), RAY_COUNT);
        assert_eq!(v["key_pose"].as_array().unwrap().len(), 15);
        assert_eq!(v["key_pose"][0].as_array().unwrap().len(), FRAME_DIM);
        assert_eq!(v["contacts"]["furniture"][0], "chair");
        assert_eq!(v["contacts"]["effectors"][2], "right_hand");
        assert_eq!(v["height"], 1.8f32 as f64);
        let s = out.summary();
        assert!(
            s.contains("base=chair") && s.contains("(from the pose)"),
            "{s}"
        );
        assert!(s.contains("desk"), "{s}");
    }

    #[test]
    fn json_without_a_pose_has_rays_only() {
        let root = Root::new(5.0, 5.0, 0.0);
        let out = sense(&args("builtin:empty", None, Some(root))).unwrap();
        let v = serde_json::to_value(out.json()).unwrap();
        assert!(v.get("iiw").is_none() && v.get("contacts").is_none());
        assert_eq!(v["root"]["x"], 5.0);
        let last = &v["rays"][539];
        assert_eq!(last["label"], "null");
        assert_eq!(last["point"][0], MISS_POINT.x as f64);
        assert!(out.summary().contains("horizontal rays (400): null 400"));
    }

    #[test]
    fn root_is_required_without_a_pose_and_height_is_checked() {
        let e = sense(&args("builtin:empty", None, None)).err().unwrap();
        assert!(e.to_string().contains("--root"), "{e}");
        let mut a = args("builtin:empty", Some("builtin:standing"), None);
        a.height = Some(-1.0);
        let e = sense(&a).err().unwrap();
        assert!(e.to_string().contains("--height"), "{e}");
        a.height = Some(1.5);
        let out = sense(&a).unwrap();
        assert_eq!(out.posed.unwrap().height, 1.5);
    }

    #[test]
    fn top_iiw_is_strongest_first() {
        let mut iiw = Iiw::default();
        iiw.w[7][0] = 0.5;
        iiw.w[3][0] = 0.9;
        iiw.w[9][0] = 0.9;
        iiw.w[1][1] = 1.0;
        assert_eq!(top_iiw(&iiw, Effector::Base, 2), vec![(3, 0.9), (9, 0.9)]);
        assert!(top_iiw(&iiw, Effector::LeftFoot, 3).is_empty());
    }
}
