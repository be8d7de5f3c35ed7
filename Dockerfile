# syntax=docker/dockerfile:1.7
#
# InterFaceRays retargeting service image.
#
#   DOCKER_BUILDKIT=1 docker build -t interfacerays .
#   docker run --rm -p 8080:8080 -p 50051:50051 interfacerays
#
# Stages:
#   ort           ONNX Runtime's native library, taken from the official PyPI wheel (hash-pinned).
#   runtime-base  debian-slim, non-root: libonnxruntime, the shipped models, the settings; no binary.
#   prebuilt      runtime-base + a binary already built outside (`--target prebuilt`, see below).
#   build         Rust toolchain; `cargo build --release --locked` (the proto is compiled in build.rs
#                 by a pure-Rust compiler, so no protoc is needed).
#   runtime       runtime-base + the binary from `build`. The last stage, so the default target.
#
# Base images are build arguments, so the same file builds from the registry's images with docker
# and from locally made ones where no registry is reachable (.ci/container-checks makes them with
# debootstrap and builds with buildah):
#   --build-arg BUILDER_IMAGE=...  a Rust toolchain image (cargo on PATH)
#   --build-arg ORT_IMAGE=...      any image with python3 and pip (only downloads and unzips)
#   --build-arg RUNTIME_IMAGE=...  Debian slim or minbase (bash, useradd, ldd)
# The builder and the runtime must be the same Debian release, so the binary's glibc matches.
#
# An already-built binary instead of compiling here (CI has one; a release build costs minutes):
#   docker build --target prebuilt --build-arg PREBUILT_BIN=target/container/prebuilt/interfacerays .
# The path is inside the build context; .dockerignore lets target/container/prebuilt/ in, nothing
# else under target/. It must be built for the runtime image's glibc (same Debian release).
#
# Build on the platform you run (amd64 or arm64): every stage then picks its native toolchain and
# wheel (deploy/docker/onnxruntime-requirements.txt holds the hashes of both wheels).

ARG BUILDER_IMAGE=rust:1.95-slim-bookworm
ARG ORT_IMAGE=python:3.12-slim-bookworm
ARG RUNTIME_IMAGE=debian:bookworm-slim
# The wheel's Python tag (cp312), asked of pip explicitly: the library inside does not depend on
# Python, so any ORT_IMAGE's pip can fetch it (Debian's python3 is 3.11).
ARG WHEEL_PYTHON=3.12
# Must match the version pinned in deploy/docker/onnxruntime-requirements.txt.
ARG ORT_VERSION=1.31.1

# ---------------------------------------------------------------------------------------------
FROM ${ORT_IMAGE} AS ort
ARG ORT_VERSION
ARG WHEEL_PYTHON
WORKDIR /ort
COPY deploy/docker/onnxruntime-requirements.txt deploy/docker/extract-ort.py /ort/
RUN python3 -m pip download --no-cache-dir --disable-pip-version-check --no-deps \
        --only-binary=:all: --require-hashes \
        --python-version "${WHEEL_PYTHON}" --platform "manylinux_2_28_$(uname -m)" \
        -r /ort/onnxruntime-requirements.txt -d /ort/wheel \
 && python3 /ort/extract-ort.py "${ORT_VERSION}" /ort/wheel /out

# ---------------------------------------------------------------------------------------------
FROM ${RUNTIME_IMAGE} AS runtime-base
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
COPY assets/models/ /opt/interfacerays/models/
COPY --chmod=0755 deploy/docker/healthcheck.sh /usr/local/bin/interfacerays-healthcheck
COPY --chmod=0755 deploy/docker/check-binary.sh /usr/local/bin/interfacerays-check-binary

# Fallbacks for the `serve` flags (see `interfacerays serve --help`); flags or `docker run -e`
# override them. IR_API_KEY, IR_TLS_CERT and IR_TLS_KEY stay unset: pass them at run time (secrets,
# mounted files), never bake them into the image. A missing or incomplete IR_MODELS folder (an
# empty volume mounted over it, a typo) makes `serve` exit 1 naming the folder and the missing file.
ENV IR_MODELS=/opt/interfacerays/models \
    IR_BACKEND=onnxruntime \
    ORT_DYLIB_PATH=/opt/onnxruntime/lib/libonnxruntime.so.${ORT_VERSION} \
    IR_HTTP_ADDR=0.0.0.0:8080 \
    IR_GRPC_ADDR=0.0.0.0:50051 \
    IR_LOG=json
# Two glibc malloc arenas: with one per thread, the server's RSS kept rising 9 % over a 22-minute
# soak with a flat heap; with two it grew 1.9 %, 9 MB lower, no slower (BENCHMARKS.md, History
# 2026-12-18). `docker run -e MALLOC_ARENA_MAX=...` overrides it.
ENV MALLOC_ARENA_MAX=2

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

# ---------------------------------------------------------------------------------------------
# Before `build`, so that `--target prebuilt` never needs the Rust image.
FROM runtime-base AS prebuilt
ARG PREBUILT_BIN=target/container/prebuilt/interfacerays
COPY --chmod=0755 ${PREBUILT_BIN} /usr/local/bin/interfacerays
RUN ["/usr/local/bin/interfacerays-check-binary"]

# ---------------------------------------------------------------------------------------------
FROM ${BUILDER_IMAGE} AS build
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
FROM runtime-base AS runtime
COPY --from=build /out/interfacerays /usr/local/bin/interfacerays
RUN ["/usr/local/bin/interfacerays-check-binary"]
