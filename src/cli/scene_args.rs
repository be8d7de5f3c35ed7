//! Scene arguments shared by `render` and `rays`: a glTF/OBJ file read through
//! `scene::import::load_path`, or one of the built-in box scenes.

use crate::scene::import::{self, ImportOptions, Unit, UpAxis};
use crate::scene::{Label, Mesh, Scene, SceneLimits};
use anyhow::{Context, bail};
use glam::vec3;
use std::path::Path;

/// `--help` text on scene files, for the subcommands that take a `--scene`.
macro_rules! scene_help {
    () => {
        r#"SCENE FILES (.gltf, .glb, .obj)
  Every mesh needs one of the labels chair, desk, bed, board or ground: glTF extras.label on
  the node or mesh, else a node/mesh/object/group name containing a label or a synonym
  (stool, sofa, couch, bench, seat -> chair; table -> desk; mattress -> bed; floor -> ground),
  else the file-wide --label. The ground plane y = 0 (label ground) is always added.
  --unit and --up convert the file to metres, Y up; Z up maps (x, y, z) to (x, z, -y)."#
    };
}
pub(crate) use scene_help;

/// Where the scene comes from and how to read it.
#[derive(Debug, Clone, clap::Args)]
pub struct SceneArgs {
    /// Scene: a .gltf/.glb/.obj file, or builtin:chair_desk | builtin:chair | builtin:empty.
    #[arg(long, value_name = "PATH|builtin:NAME")]
    pub scene: String,
    /// Length unit of the file's coordinates: m, cm, mm or in.
    #[arg(long, default_value = "m")]
    pub unit: Unit,
    /// Which file axis points up: y (glTF, most OBJ exporters) or z (CAD, Blender-native).
    #[arg(long, default_value = "y")]
    pub up: UpAxis,
    /// Label for meshes whose names and extras carry none: chair, desk, bed, board or ground.
    #[arg(long, value_parser = parse_label)]
    pub label: Option<Label>,
    /// Largest scene file accepted, in bytes.
    #[arg(long, default_value_t = SceneLimits::default().max_bytes)]
    pub max_bytes: u64,
    /// Most triangles accepted over all meshes.
    #[arg(long, default_value_t = SceneLimits::default().max_triangles)]
    pub max_triangles: usize,
}

impl SceneArgs {
    /// Arguments naming `spec` with every option at its default.
    pub fn new(spec: impl Into<String>) -> SceneArgs {
        SceneArgs {
            scene: spec.into(),
            unit: Unit::Metre,
            up: UpAxis::Y,
            label: None,
            max_bytes: SceneLimits::default().max_bytes,
            max_triangles: SceneLimits::default().max_triangles,
        }
    }

    pub fn limits(&self) -> SceneLimits {
        SceneLimits {
            max_bytes: self.max_bytes,
            max_triangles: self.max_triangles,
        }
    }

    pub fn import_options(&self) -> ImportOptions {
        let opts = ImportOptions::default()
            .with_unit(self.unit)
            .with_up_axis(self.up)
            .with_limits(self.limits());
        match self.label {
            Some(l) => opts.with_label(l),
            None => opts,
        }
    }

    /// Load the scene. Skipped degenerate triangles and non-triangle primitives are reported
    /// on stderr; every error names the file (or the built-in).
    pub fn load(&self) -> anyhow::Result<Scene> {
        let scene = match self.scene.strip_prefix("builtin:") {
            Some(name) => builtin_scene(name, &self.limits())?,
            None => import::load_path(Path::new(&self.scene), &self.import_options())?,
        };
        if let Some(note) = skipped_note(&self.scene, &scene) {
            eprintln!("{note}");
        }
        Ok(scene)
    }
}

/// "room.obj: skipped 2 degenerate triangles, 1 non-triangle primitive", or `None`.
fn skipped_note(spec: &str, scene: &Scene) -> Option<String> {
    let s = scene.stats();
    let plural = |n: usize, one: &str| format!("{n} {one}{}", if n == 1 { "" } else { "s" });
    let mut parts = Vec::new();
    if s.degenerate_skipped > 0 {
        parts.push(plural(s.degenerate_skipped, "degenerate triangle"));
    }
    if s.primitives_skipped > 0 {
        parts.push(plural(s.primitives_skipped, "non-triangle primitive"));
    }
    (!parts.is_empty()).then(|| format!("{spec}: skipped {}", parts.join(", ")))
}

/// A furniture label for `--label`; `null` marks ray misses and is no surface label.
fn parse_label(s: &str) -> Result<Label, String> {
    match s.parse::<Label>() {
        Ok(Label::Null) => {
            Err("'null' marks ray misses; expected chair, desk, bed, board or ground".into())
        }
        Ok(l) => Ok(l),
        Err(_) => Err(format!(
            "unknown label '{s}': expected chair, desk, bed, board or ground"
        )),
    }
}

/// Built-in scenes: a chair facing +Z at the origin (seat top 0.45 m), optionally a desk in
/// front of it (top 0.75 m), made of boxes.
pub fn builtin_scene(name: &str, limits: &SceneLimits) -> anyhow::Result<Scene> {
    let meshes = match name {
        "empty" => Vec::new(),
        "chair" => vec![chair()],
        "chair_desk" => vec![chair(), desk()],
        _ => bail!(
            "builtin:{name}: unknown scene; expected builtin:chair_desk, builtin:chair or builtin:empty"
        ),
    };
    Scene::build(&format!("builtin:{name}"), meshes, limits)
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

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        scene: SceneArgs,
    }

    fn parse(args: &[&str]) -> Result<SceneArgs, clap::Error> {
        Cli::try_parse_from(std::iter::once("t").chain(args.iter().copied())).map(|c| c.scene)
    }

    #[test]
    fn defaults_and_flags() {
        let a = parse(&["--scene", "x.obj"]).unwrap();
        assert_eq!(a.unit, Unit::Metre);
        assert_eq!(a.up, UpAxis::Y);
        assert_eq!(a.label, None);
        assert_eq!(a.limits(), SceneLimits::default());
        assert_eq!(a.import_options(), ImportOptions::default());
        let a = parse(&[
            "--scene",
            "x.obj",
            "--unit",
            "cm",
            "--up",
            "z",
            "--label",
            "desk",
            "--max-bytes",
            "10",
            "--max-triangles",
            "5",
        ])
        .unwrap();
        let o = a.import_options();
        assert_eq!(o.scale, 0.01);
        assert_eq!(o.up_axis, UpAxis::Z);
        assert_eq!(o.label, Some(Label::Desk));
        assert_eq!(o.limits.max_bytes, 10);
        assert_eq!(o.limits.max_triangles, 5);
        for bad in [
            ["--unit", "ft"],
            ["--up", "x"],
            ["--label", "sofa"],
            ["--label", "null"],
        ] {
            let e = parse(&["--scene", "x.obj", bad[0], bad[1]]).unwrap_err();
            assert!(e.to_string().contains(bad[0]), "{e}");
        }
    }

    #[test]
    fn builtins_and_files_load() {
        let limits = SceneLimits::default();
        assert_eq!(
            builtin_scene("empty", &limits).unwrap().stats().triangles,
            0
        );
        assert!(builtin_scene("chair_desk", &limits).unwrap().stats().meshes == 2);
        let e = builtin_scene("sofa", &limits).unwrap_err();
        assert!(format!("{e:#}").contains("builtin:sofa"));
        let tiny = SceneLimits {
            max_triangles: 10,
            ..limits
        };
        assert!(builtin_scene("chair", &tiny).is_err());

        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("thing.obj");
        // One real triangle, one collapsed one, one line element.
        let text = "o thing\nv 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\nf 1 1 2\nl 1 2\n";
        std::fs::write(&path, text).unwrap();
        let mut a = SceneArgs::new(path.display().to_string());
        let e = a.load().unwrap_err();
        assert!(format!("{e:#}").contains("thing.obj"), "{e:#}");
        a.label = Some(Label::Bed);
        let scene = a.load().unwrap();
        assert_eq!(scene.stats().triangles, 1);
        let note = skipped_note("thing.obj", &scene).unwrap();
        assert_eq!(
            note,
            "thing.obj: skipped 1 degenerate triangle, 1 non-triangle primitive"
        );
        assert_eq!(
            skipped_note("e", &builtin_scene("empty", &limits).unwrap()),
            None
        );
    }
}
