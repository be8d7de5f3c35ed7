---
# Example overlay: its own namespace, an image from your registry, bigger replicas and bounds.
#   kubectl kustomize deploy/k8s/overlays/production
#   kubectl apply -k deploy/k8s/overlays/production
# Copy it and edit: the registry below is a placeholder.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization

namespace: interfacerays

resources:
  - namespace.yaml
  - ../../base

images:
  - name: interfacerays
    newName: registry.example.com/interfacerays
    newTag: "0.1.0"

# Server settings merge into the base's ConfigMap, e.g.
# configMapGenerator:
#   - name: interfacerays
#     behavior: merge
#     literals:
#       - IR_LOG=text

patches:
  - path: deployment-patch.yaml
  - target:
      group: autoscaling
      version: v2
      kind: HorizontalPodAutoscaler
      name: interfacerays
    patch: |-
      - op: replace
        path: /spec/minReplicas
        value: 3
      - op: replace
        path: /spec/maxReplicas
        value: 30
