//! Shared by the integration tests that run the real binary: where it is, the shipped models,
//! and a `serve` process on loopback ports.
#![allow(dead_code)] // each test binary uses its own subset

pub mod counting;
pub mod rig;

use interfacerays::server::proto::retargeter_client::RetargeterClient;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use tonic::transport::Channel;

/// The binary under test (`IR_TEST_BIN` overrides, e.g. a copy outside a shared target dir).
pub fn bin() -> PathBuf {
    std::env::var_os("IR_TEST_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_interfacerays")))
}

/// The native ONNX Runtime library (IR_ORT_DYLIB, which `.ci/run` sets to the wheel's
/// libonnxruntime.so.1.31.1). Without it a test says it was skipped, `what` saying what for; it
/// fails instead when IR_REQUIRE_ORT is set.
pub fn ort_dylib(what: &str) -> Option<String> {
    let dylib = std::env::var("IR_ORT_DYLIB").ok();
    if dylib.is_none() {
        assert!(
            std::env::var_os("IR_REQUIRE_ORT").is_none(),
            "IR_REQUIRE_ORT is set but IR_ORT_DYLIB is not"
        );
        eprintln!("skipped: set IR_ORT_DYLIB to libonnxruntime.so.1.31.1 to {what}");
    }
    dylib
}

pub fn models_dir() -> PathBuf {
    std::env::var_os("IR_TEST_MODELS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models"))
}

/// A running server; killed on drop.
pub struct Server {
    pub child: Child,
    pub grpc: String,
    pub http: String,
}

impl Server {
    pub fn start(extra: &[&str]) -> Server {
        let mut child = Command::new(bin())
            .args(["serve", "--models"])
            .arg(models_dir())
            .args([
                "--grpc-addr",
                "127.0.0.1:0",
                "--http-addr",
                "127.0.0.1:0",
                "--log",
                "text",
                "--log-level",
                "warn",
            ])
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("serve starts");
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let (mut grpc, mut http) = (None, None);
        while grpc.is_none() || http.is_none() {
            let line = lines
                .next()
                .unwrap_or_else(|| panic!("server exited before listening: {:?}", child.try_wait()))
                .unwrap();
            if let Some(a) = line.strip_prefix("grpc listening on ") {
                grpc = Some(format!("http://{a}"));
            } else if let Some(a) = line.strip_prefix("http listening on ") {
                http = Some(format!("http://{a}"));
            }
        }
        Server {
            child,
            grpc: grpc.unwrap(),
            http: http.unwrap(),
        }
    }

    pub async fn client(&self) -> RetargeterClient<Channel> {
        let ch = Channel::from_shared(self.grpc.clone())
            .unwrap()
            .connect()
            .await
            .expect("connect");
        RetargeterClient::new(ch)
            .max_decoding_message_size(64 << 20)
            .max_encoding_message_size(64 << 20)
    }

    pub fn sigterm(&self) {
        let ok = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status()
            .unwrap()
            .success();
        assert!(ok);
    }

    /// Wait for the process to exit; its status.
    pub fn wait_exit(&mut self, within: Duration) -> std::process::ExitStatus {
        let t = Instant::now();
        loop {
            if let Some(s) = self.child.try_wait().unwrap() {
                return s;
            }
            assert!(
                t.elapsed() < within,
                "server did not exit within {within:?}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    pub async fn metric(&self, name: &str) -> f64 {
        let text = reqwest::get(format!("{}/metrics", self.http))
            .await
            .unwrap()
            .text()
            .await
            .unwrap();
        text.lines()
            .find_map(|l| l.strip_prefix(name)?.strip_prefix(' ')?.parse().ok())
            .unwrap_or(0.0)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Run the binary; panics with its stderr unless it succeeds. Its stdout.
pub fn run_ok(args: &[&str]) -> String {
    let o = Command::new(bin()).args(args).output().unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}
