//! The service (DESIGN §3 `server/`) — scaffolding until `retarget::Session` lands.

pub mod cache;
pub mod config;
pub mod coords;
pub mod error;
pub mod layers;
pub mod metrics;
pub mod proto;
