//! Compiles the wire contract (`proto/interfacerays/v1/*.proto`) with protox, a pure-Rust
//! protobuf compiler (no system `protoc`), into tonic/prost code plus the encoded descriptor
//! set that gRPC server reflection serves.

use prost::Message;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed=proto");
    let files = ["interfacerays/v1/retargeter.proto"];
    let fds = protox::compile(files, ["proto"])?;
    let out = PathBuf::from(std::env::var("OUT_DIR")?);
    std::fs::write(
        out.join("interfacerays_descriptor.bin"),
        fds.encode_to_vec(),
    )?;
    tonic_prost_build::configure()
        .build_server(true)
        .build_client(true)
        // INVALID_ARGUMENT, not INTERNAL, for a message that is not protobuf.
        .codec_path("crate::server::grpc::codec::Codec")
        // Scene uploads are handed to the cache without a copy.
        .bytes(".")
        .compile_fds(fds)?;
    Ok(())
}
