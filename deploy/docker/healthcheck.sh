#!/usr/bin/env bash
# Container HEALTHCHECK: GET /healthz on the server's HTTP port; healthy on "HTTP/1.x 200".
# No curl in the image, so this speaks HTTP/1.0 over bash's /dev/tcp.
# The address comes from IR_HTTP_ADDR (default 0.0.0.0:8080); a wildcard host means loopback.
# Plain HTTP only: with IR_TLS_CERT set the HTTP port speaks TLS and this probe cannot be used.
set -euo pipefail

addr="${IR_HTTP_ADDR:-0.0.0.0:8080}"
port="${addr##*:}"
host="${addr%:*}"
host="${host#[}"
host="${host%]}"
case "$host" in
    "" | 0.0.0.0 | "::") host=127.0.0.1 ;;
esac
path="${1:-/healthz}"

exec 3<>"/dev/tcp/${host}/${port}"
printf 'GET %s HTTP/1.0\r\nHost: %s\r\nConnection: close\r\n\r\n' "$path" "$host" >&3
IFS= read -r -t 2 status <&3 || { echo "no answer from ${host}:${port}${path}" >&2; exit 1; }
exec 3<&-
case "$status" in
    "HTTP/1."?" 200 "*) exit 0 ;;
    *) echo "${host}:${port}${path}: ${status%$'\r'}" >&2; exit 1 ;;
esac
