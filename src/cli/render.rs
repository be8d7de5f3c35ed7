//! `render`: draw one frame (scene, skeleton, rays coloured by IIW) to SVG or PNG.
//!
//! Built-in scenes and poses live here so pictures can be made without any files; a scene
//! file goes through the importer (one call site, `load_scene`).

use crate::render::{self, Extent, Frame, RenderOptions, pose_file};
use crate::scene::{Label, Mesh, Scene, SceneLimits};
use crate::sensing::contact::ContactLabels;
use crate::sensing::iiw::Iiw;
use crate::sensing::rays::InterFaceRays;
use crate::sensing::root::Root;
use crate::skeleton::{Effector, GlobalPose, Joint, Pose, Skeleton};
use anyhow::{Context, bail};
use glam::{Quat, Vec3, vec3};
use std::path::{Path, PathBuf};

const POSE_HELP: &str = r#"POSE FILES (JSON; metres, Y up, rest pose is a T-pose facing +Z with the left on +X)

  Rotations form: pelvis world position, quaternions [x, y, z, w]; hips_rotation is the
  pelvis' world rotation (also accepted as rotations.Hips), others are parent-relative.
  Missing joints are the identity; non-unit quaternions are normalised.

    {"height": 1.8, "hips": [0, 0.53, -0.05], "hips_rotation": [0, 0, 0, 1],
     "rotations": {"LeftUpLeg": [-0.7071, 0, 0, 0.7071], "LeftLeg": [0.7071, 0, 0, 0.7071]}}

  Positions form: world joint positions (rotations identity; the hips face along the hip
  axis). All joints but Spine1 and the end joints (HeadEnd, *HandEnd, *ToeBase) are required.

    {"height": 1.8, "positions": {"Hips": [0, 0.95, 0], "Spine": [0, 1.05, 0], ...}}

  Joint names: Hips Spine Spine1 Spine2 Neck Head HeadEnd LeftShoulder LeftArm LeftForeArm
  LeftHand LeftHandEnd RightShoulder RightArm RightForeArm RightHand RightHandEnd LeftUpLeg
  LeftLeg LeftFoot LeftToeBase RightUpLeg RightLeg RightFoot RightToeBase

PICTURE
  Left: top view from above (+Z up the page, +X left, 0.5 m grid, dashed 1 m ray disc).
  Right: side view from the character's right (forward right, ground line, 0.5 m grid).
  Ray points: red = base, blue = spine, green = hands, cyan = feet (paper Fig. 5), grey = hit
  with IIW ~0; misses not drawn. Contact spheres are filled with the touched label's colour.

EXAMPLE
  interfacerays render --scene builtin:chair_desk --pose builtin:seated --out frame.png"#;

#[derive(Debug, clap::Args)]
#[command(after_long_help = POSE_HELP)]
pub struct Args {
    /// Scene: a glTF/OBJ file, or builtin:chair_desk | builtin:chair | builtin:empty.
    #[arg(long)]
    pub scene: String,
    /// Pose JSON file (format in --help), or builtin:seated | builtin:standing. Without a pose
    /// only the scene and the rays are drawn.
    #[arg(long)]
    pub pose: Option<String>,
    /// Output picture; the extension picks the format: .png or .svg.
    #[arg(long)]
    pub out: PathBuf,
    /// Root as X,Z,YAW: metres, metres, degrees (yaw 0 faces +Z, positive turns toward +X).
    /// Default: from the pose (pelvis on the ground, pelvis heading), else 0,0,0.
    #[arg(long, value_parser = parse_root, allow_hyphen_values = true)]
    pub root: Option<Root>,
    /// Also write the picture as SVG here.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Pixel size of each of the two square views.
    #[arg(long, default_value_t = 480)]
    pub size: u32,
    /// Show a fixed square of this many metres instead of fitting the content.
    #[arg(long)]
    pub extent: Option<f32>,
    /// Title in the top-left corner (default: scene, pose and contacts).
    #[arg(long)]
    pub title: Option<String>,
}

fn parse_root(s: &str) -> Result<Root, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let nums: Result<Vec<f32>, _> = parts.iter().map(|p| p.parse::<f32>()).collect();
    match nums.as_deref() {
        Ok([x, z, yaw]) if [x, z, yaw].iter().all(|v| v.is_finite()) => {
            Ok(Root::new(*x, *z, yaw.to_radians()))
        }
        _ => Err(format!(
            "expected X,Z,YAW (three finite numbers), got '{s}'"
        )),
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

fn format_of(path: &Path) -> anyhow::Result<Format> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "png" => Ok(Format::Png),
        Some(e) if e == "svg" => Ok(Format::Svg),
        _ => bail!("{}: output must end in .png or .svg", path.display()),
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let format = format_of(&args.out)?;
    if let Some(extent) = args.extent
        && !(extent.is_finite() && extent > 0.0)
    {
        bail!("--extent must be a positive number of metres, got {extent}");
    }
    let scene = load_scene(&args.scene)?;
    let pose = args.pose.as_deref().map(load_pose).transpose()?;
    let (height, global) = match &pose {
        Some((s, g)) => (s.height, Some(g)),
        None => (crate::skeleton::DEFAULT_HEIGHT, None),
    };
    let root = args
        .root
        .or_else(|| global.map(Root::from_pose))
        .unwrap_or_default();
    let rays = InterFaceRays::sense(&scene, &root);
    let contacts = global.map(|g| ContactLabels::sense(&scene, g, height));
    let iiw = global
        .zip(contacts.as_ref())
        .map(|(g, c)| Iiw::sense(&rays, g, &root, c, height));

    let title = args.title.clone().unwrap_or_else(|| {
        let mut t = args.scene.clone();
        if let Some(p) = &args.pose {
            t = format!("{t} + {p}");
        }
        if let Some(c) = &contacts {
            t = format!("{t}\n{}", contact_summary(c));
        }
        t
    });
    let frame = Frame {
        pose: global,
        height,
        root: Some(root),
        rays: Some(&rays),
        iiw: iiw.as_ref(),
        contacts: contacts.as_ref(),
        title: Some(title),
        ..Frame::new(&scene)
    };
    let mut opts = RenderOptions::square(args.size);
    if let Some(side) = args.extent {
        opts.extent = Extent::Fixed { side };
    }
    let svg_text = || render::svg(&frame, &opts);
    match format {
        Format::Png => {
            let bytes = render::png(&frame, &opts)
                .with_context(|| format!("{}: rendering failed", args.out.display()))?;
            write(&args.out, &bytes)?;
        }
        Format::Svg => write(&args.out, svg_text().as_bytes())?,
    }
    if let Some(path) = &args.svg {
        write(path, svg_text().as_bytes())?;
    }
    Ok(())
}

fn write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("{}: cannot write", path.display()))
}

/// "contact: base=chair spine=- rh=desk …" for the title.
fn contact_summary(c: &ContactLabels) -> String {
    let short = |e: Effector| match e {
        Effector::Base => "base",
        Effector::Spine => "spine",
        Effector::RightHand => "rh",
        Effector::LeftHand => "lh",
        Effector::RightFoot => "rf",
        Effector::LeftFoot => "lf",
    };
    let parts: Vec<String> = Effector::ALL
        .iter()
        .map(|&e| format!("{}={}", short(e), c.touches(e).map_or("-", Label::name)))
        .collect();
    format!("contact: {}", parts.join(" "))
}

/// The scene named on the command line.
fn load_scene(spec: &str) -> anyhow::Result<Scene> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        return builtin_scene(name);
    }
    let path = Path::new(spec);
    // import: crate::scene::import::load_path(path, &ImportOptions::default())
    //         .with_context(|| format!("{}: cannot load scene", path.display()))
    // (the glTF/OBJ importer is wired here at merge; until then files are refused)
    bail!(
        "{}: scene files need the glTF/OBJ importer, which is not built in yet; use builtin:chair_desk, builtin:chair or builtin:empty",
        path.display()
    )
}

/// Built-in scenes: a chair facing +Z at the origin (seat top 0.45 m), optionally a desk in
/// front of it (top 0.75 m), made of boxes.
pub fn builtin_scene(name: &str) -> anyhow::Result<Scene> {
    let meshes = match name {
        "empty" => Vec::new(),
        "chair" => vec![chair()],
        "chair_desk" => vec![chair(), desk()],
        _ => bail!(
            "builtin:{name}: unknown scene; expected builtin:chair_desk, builtin:chair or builtin:empty"
        ),
    };
    Scene::build(&format!("builtin:{name}"), meshes, &SceneLimits::default())
        .with_context(|| format!("builtin:{name}"))
}

/// Seat 0.46 × 0.45 m at 0.41–0.45 m, four legs, a backrest behind (−Z) up to 0.95 m.
fn chair() -> Mesh {
    let mut m = Mesh::new("chair", Label::Chair);
    let (x0, x1, z0, z1) = (-0.23, 0.23, -0.25, 0.2);
    m.push_box(vec3(x0, 0.41, z0), vec3(x1, 0.45, z1));
    let leg = 0.04;
    for (x, z) in [
        (x0, z0),
        (x1 - leg, z0),
        (x0, z1 - leg),
        (x1 - leg, z1 - leg),
    ] {
        m.push_box(vec3(x, 0.0, z), vec3(x + leg, 0.41, z + leg));
    }
    m.push_box(vec3(x0, 0.45, z0), vec3(x1, 0.95, z0 + 0.04));
    m
}

/// Top 1.2 × 0.7 m at 0.72–0.75 m, its front edge 0.3 m in front of the chair's centre.
fn desk() -> Mesh {
    let mut m = Mesh::new("desk", Label::Desk);
    let (x0, x1, z0, z1) = (-0.6, 0.6, 0.3, 1.0);
    m.push_box(vec3(x0, 0.72, z0), vec3(x1, 0.75, z1));
    let leg = 0.05;
    for (x, z) in [
        (x0, z0),
        (x1 - leg, z0),
        (x0, z1 - leg),
        (x1 - leg, z1 - leg),
    ] {
        m.push_box(vec3(x, 0.0, z), vec3(x + leg, 0.72, z + leg));
    }
    m
}

/// A pose file or a built-in pose: the skeleton and its world pose.
fn load_pose(spec: &str) -> anyhow::Result<(Skeleton, GlobalPose)> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        let s = Skeleton::default();
        let pose = builtin_pose(&s, name)?;
        let g = s.forward(&pose);
        return Ok((s, g));
    }
    let text = std::fs::read_to_string(spec).with_context(|| format!("{spec}: cannot read"))?;
    let f = pose_file::parse(&text).with_context(|| format!("{spec}: bad pose file"))?;
    Ok((f.skeleton, f.global))
}

/// Built-in poses for the built-in scenes: `seated` (on the chair, hands on the desk) and
/// `standing` (arms down, in front of the chair).
pub fn builtin_pose(s: &Skeleton, name: &str) -> anyhow::Result<Pose> {
    match name {
        "seated" => Ok(seated_at_desk(s)),
        "standing" => {
            let mut p = s.rest_pose();
            p.hips.z = 0.45;
            p.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(-75f32.to_radians());
            p.rotations[Joint::RightArm.index()] = Quat::from_rotation_z(75f32.to_radians());
            Ok(p)
        }
        _ => bail!("builtin:{name}: unknown pose; expected builtin:seated or builtin:standing"),
    }
}

/// Sitting on the built-in chair (pelvis 8 cm above the seat), thighs forward, shins down, feet
/// on the ground, torso leaning a little forward, both hands on the desk top.
fn seated_at_desk(s: &Skeleton) -> Pose {
    let mut p = s.rest_pose();
    p.hips = vec3(0.0, 0.53, -0.05);
    for (hip, knee) in [
        (Joint::LeftUpLeg, Joint::LeftLeg),
        (Joint::RightUpLeg, Joint::RightLeg),
    ] {
        // Hip flexion 90° puts the thigh forward; the knee bends it back down.
        p.rotations[hip.index()] = Quat::from_rotation_x(-90f32.to_radians());
        p.rotations[knee.index()] = Quat::from_rotation_x(90f32.to_radians());
    }
    p.rotations[Joint::Spine.index()] = Quat::from_rotation_x(8f32.to_radians());
    p.rotations[Joint::Spine2.index()] = Quat::from_rotation_x(4f32.to_radians());
    p.rotations[Joint::Neck.index()] = Quat::from_rotation_x(-6f32.to_radians());
    // Palms 3 cm above the desk top (0.75 m), shoulder-width apart, elbows out and down.
    for (arm, fore, hand, side) in [
        (Joint::LeftArm, Joint::LeftForeArm, Joint::LeftHand, 1.0),
        (Joint::RightArm, Joint::RightForeArm, Joint::RightHand, -1.0),
    ] {
        let target = vec3(0.2 * side, 0.78, 0.5);
        let g = s.forward(&p);
        let shoulder = g.position(arm);
        let (a, b) = (
            s.offsets[fore.index()].length(),
            s.offsets[hand.index()].length(),
        );
        let elbow = two_bone_elbow(shoulder, target, a, b, vec3(side, -1.0, 0.0));
        aim(s, &mut p, arm, fore, elbow);
        aim(s, &mut p, fore, hand, target);
    }
    p
}

/// Elbow position of a two-bone chain (lengths a, b) from `root` reaching for `target`, bent
/// toward `pole`.
fn two_bone_elbow(root: Vec3, target: Vec3, a: f32, b: f32, pole: Vec3) -> Vec3 {
    let d = target - root;
    let dist = d.length().clamp(1e-4, (a + b) * 0.999);
    let dir = d.normalize_or(Vec3::Z);
    let cos = ((a * a + dist * dist - b * b) / (2.0 * a * dist)).clamp(-1.0, 1.0);
    let bend = (pole - dir * pole.dot(dir)).normalize_or(Vec3::NEG_Y);
    root + dir * a * cos + bend * a * (1.0 - cos * cos).sqrt()
}

/// Turn `joint` so that its `child` lies toward `toward` (world), by the smallest rotation.
fn aim(s: &Skeleton, p: &mut Pose, joint: Joint, child: Joint, toward: Vec3) {
    let g = s.forward(p);
    let now = g.position(child) - g.position(joint);
    let want = toward - g.position(joint);
    let turn = Quat::from_rotation_arc(now.normalize(), want.normalize());
    let world = turn * g.rotations[joint.index()];
    let parent = joint
        .parent()
        .map_or(Quat::IDENTITY, |j| g.rotations[j.index()]);
    p.rotations[joint.index()] = (parent.inverse() * world).normalize();
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(out: PathBuf) -> Args {
        Args {
            scene: "builtin:chair_desk".into(),
            pose: Some("builtin:seated".into()),
            out,
            root: None,
            svg: None,
            size: 200,
            extent: None,
            title: None,
        }
    }

    #[test]
    fn builtin_seated_pose_touches_chair_desk_and_ground() {
        let scene = builtin_scene("chair_desk").unwrap();
        let s = Skeleton::default();
        let g = s.forward(&builtin_pose(&s, "seated").unwrap());
        let c = ContactLabels::sense(&scene, &g, s.height);
        assert_eq!(c.touches(Effector::Base), Some(Label::Chair), "{c:?}");
        assert_eq!(c.touches(Effector::Spine), None);
        for e in [Effector::LeftHand, Effector::RightHand] {
            assert_eq!(c.touches(e), Some(Label::Desk), "{e:?}");
        }
        for e in [Effector::LeftFoot, Effector::RightFoot] {
            assert_eq!(c.touches(e), Some(Label::Ground), "{e:?}");
        }
        // The palms really are where the IK put them.
        let lh = g.position(Joint::LeftHand);
        assert!((lh - vec3(0.2, 0.78, 0.5)).length() < 1e-3, "{lh}");
        assert!(builtin_scene("sofa").is_err() && builtin_pose(&s, "lying").is_err());
    }

    #[test]
    fn run_writes_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        let png = dir.path().join("f.png");
        let svg = dir.path().join("f.svg");
        run(Args {
            svg: Some(svg.clone()),
            ..args(png.clone())
        })
        .unwrap();
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.starts_with("<svg") && text.contains("ray-hands"));
    }

    #[test]
    fn errors_name_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let e = run(args(dir.path().join("f.jpg"))).unwrap_err();
        assert!(format!("{e:#}").contains("f.jpg"), "{e:#}");
        let bad = dir.path().join("pose.json");
        std::fs::write(
            &bad,
            r#"{"hips": [0, 1, 0], "rotations": {"Elbow": [0,0,0,1]}}"#,
        )
        .unwrap();
        let e = run(Args {
            pose: Some(bad.display().to_string()),
            ..args(dir.path().join("f.png"))
        })
        .unwrap_err();
        let msg = format!("{e:#}");
        assert!(msg.contains("pose.json") && msg.contains("Elbow"), "{msg}");
        let e = run(Args {
            scene: "room.glb".into(),
            ..args(dir.path().join("f.png"))
        })
        .unwrap_err();
        assert!(format!("{e:#}").contains("room.glb"));
    }

    #[test]
    fn docs_example_pose_is_the_builtin_seated_pose() {
        let text = include_str!("../../docs/pose-seated.json");
        let f = pose_file::parse(text).unwrap();
        let s = Skeleton::default();
        let g = s.forward(&builtin_pose(&s, "seated").unwrap());
        for j in Joint::ALL {
            let d = f.global.position(j).distance(g.position(j));
            assert!(d < 1e-3, "{j:?} is {d} m off");
        }
    }

    #[test]
    fn root_argument_is_metres_and_degrees() {
        let r = parse_root("-1, 2.5, 90").unwrap();
        assert_eq!(r.position, vec3(-1.0, 0.0, 2.5));
        assert!((r.yaw - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!(parse_root("1,2").is_err() && parse_root("1,2,x").is_err());
        assert!(parse_root("1,2,inf").is_err());
    }
}
