---
# `kubectl kustomize deploy/k8s` renders the base; `kubectl apply -k deploy/k8s` applies it to the
# current namespace. For a real install, start from overlays/production (an example overlay).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization

resources:
  - base
