//! `rays`: print InterFaceRays (and contacts, IIW) for a scene and root.

#[derive(Debug, clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("rays: not built yet")
}
