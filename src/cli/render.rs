//! `render`: draw one frame (scene, skeleton, rays coloured by IIW) to SVG or PNG.

#[derive(Debug, clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("render: not built yet")
}
