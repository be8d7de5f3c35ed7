---
# yamllint settings for deploy/ (used by .ci/ops-checks: yamllint -c deploy/.yamllint.yaml deploy).
extends: default
rules:
  line-length:
    max: 110
  # Kubernetes and compose files are read by tools that accept either sequence indentation.
  indentation:
    spaces: 2
    indent-sequences: consistent
  truthy:
    check-keys: false
  comments:
    min-spaces-from-content: 1
