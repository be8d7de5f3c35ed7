# syntax=docker/dockerfile:1.7
#
# InterFaceRays retargeting service image.
#
#   DOCKER_BUILDKIT=1 docker build -t interfacerays .
#   docker run --rm -p 8080:8080 -p 50051:50051 interfacerays
#
# Stages:
#   build    Rust toolchain; `cargo build --release --locked` (the proto is compiled in build.rs by
#            a pure-Rust compiler, so no protoc is needed).
#   ort      ONNX Runtime's native library, taken from the official PyPI wheel (hash-pinned).
#   runtime  debian-slim, non-root: the binary, libonnxruntime and the shipped models.
#
# The builder and the runtime use the same Debian release, so the binary's glibc matches.
# Build on the platform you run (amd64 or arm64): every stage then picks its native toolchain and
# wheel (deploy/docker/onnxruntime-requirements.txt holds the hashes of both wheels).

ARG RUST_VERSION=1.95
ARG DEBIAN_RELEASE=bookworm
ARG PYTHON_VERSION=3.12
# Must match the version pinned in deploy/docker/onnxruntime-requirements.txt.
ARG ORT_VERSION=1.31.1

# ---------------------------------------------------------------------------------------------
FROM rust:${RUST_VERSION}-slim-${DEBIAN_RELEASE} AS build
WORKDIR /src
# .dockerignore is an allow-list: only the crate's sources, the proto and the models come in.
COPY . .
# Cache mounts keep the registry and the target dir between builds; the binary is copied out of
# the cached target dir because cache mounts are not part of the image.
RUN --mount=type=cache,target=/usr/local/cargo/registry,sharing=locked \
    --mount=type=cache,target=/src/target,sharing=locked \
    cargo build --release --locked --bin interfacerays \
 && install -D -m 0755 target/release/interfacerays /out/interfacerays

# ---------------------------------------------------------------------------------------------
FROM python:${PYTHON_VERSION}-slim-${DEBIAN_RELEASE} AS ort
ARG ORT_VERSION
WORKDIR /ort
COPY deploy/docker/onnxruntime-requirements.txt deploy/docker/extract-ort.py /ort/
RUN pip download --no-cache-dir --no-deps --only-binary=:all: --require-hashes \
        -r /ort/onnxruntime-requirements.txt -d /ort/wheel \
 && python /ort/extract-ort.py "${ORT_VERSION}" /ort/wheel /out

# ---------------------------------------------------------------------------------------------
FROM debian:${DEBIAN_RELEASE}-slim AS runtime
ARG ORT_VERSION

LABEL org.opencontainers.image.title="interfacerays" \
      org.opencontainers.image.description="Human-furniture interaction motion retargeting service (gRPC + HTTP)"

# Beyond glibc, libonnxruntime needs libstdc++ and libgcc_s, which debian-slim already has (apt
# itself links them): nothing to install. The check below fails the build if that ever changes.
RUN groupadd --system --gid 10001 interfacerays \
 && useradd --system --uid 10001 --gid 10001 --no-create-home --home-dir /nonexistent \
        --shell /usr/sbin/nologin interfacerays

COPY --from=ort /out/lib/ /opt/onnxruntime/lib/
COPY --from=ort /out/LICENSE /out/ThirdPartyNotices.txt /opt/onnxruntime/
COPY --from=build /out/interfacerays /usr/local/bin/interfacerays
COPY assets/models/ /opt/interfacerays/models/
COPY --chmod=0755 deploy/docker/healthcheck.sh /usr/local/bin/interfacerays-healthcheck

# Every shared library of the binary and of libonnxruntime resolves, and the binary runs.
RUN for f in /usr/local/bin/interfacerays /opt/onnxruntime/lib/libonnxruntime.so.${ORT_VERSION}; do \
        ldd "$f" > /tmp/ldd.txt && if grep "not found" /tmp/ldd.txt; then echo "$f: missing libraries" >&2; exit 1; fi; \
    done \
 && rm /tmp/ldd.txt \
 && /usr/local/bin/interfacerays --version

# Fallbacks for the `serve` flags (see `interfacerays serve --help`); flags or `docker run -e`
# override them. IR_API_KEY, IR_TLS_CERT and IR_TLS_KEY stay unset: pass them at run time (secrets,
# mounted files), never bake them into the image.
ENV IR_MODELS=/opt/interfacerays/models \
    IR_BACKEND=onnxruntime \
    ORT_DYLIB_PATH=/opt/onnxruntime/lib/libonnxruntime.so.${ORT_VERSION} \
    IR_HTTP_ADDR=0.0.0.0:8080 \
    IR_GRPC_ADDR=0.0.0.0:50051 \
    IR_LOG=json

USER 10001:10001
WORKDIR /opt/interfacerays
EXPOSE 8080 50051

# GET /healthz on the HTTP port, through bash's /dev/tcp (the image has no curl).
HEALTHCHECK --interval=10s --timeout=3s --start-period=30s --retries=3 \
    CMD ["/usr/local/bin/interfacerays-healthcheck"]

# SIGTERM (docker stop, Kubernetes) makes the server drain: stop accepting, answer every frame
# already received, then exit. Give it time to: `docker stop -t 30`, terminationGracePeriodSeconds.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/interfacerays"]
CMD ["serve"]
