//! Generated code for the wire contract `proto/interfacerays/v1/retargeter.proto`.

#![allow(clippy::all, clippy::pedantic, missing_docs)]

tonic::include_proto!("interfacerays.v1");

/// The encoded file descriptor set, served by gRPC reflection.
pub const FILE_DESCRIPTOR_SET: &[u8] =
    tonic::include_file_descriptor_set!("interfacerays_descriptor");
