//! Command handlers behind the binary's subcommands. Each file owns one subcommand: its clap
//! arguments and its `run`.

pub mod rays;
pub mod render;
