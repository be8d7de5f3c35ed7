---
# Example overlay: TLS on both listeners (gRPC and HTTP) from a kubernetes.io/tls Secret named
# `interfacerays-tls` (e.g. issued by cert-manager), probes over HTTPS.
#   kubectl kustomize deploy/k8s/overlays/tls
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization

resources:
  - ../../base

configMapGenerator:
  - name: interfacerays
    behavior: merge
    literals:
      - IR_TLS_CERT=/etc/interfacerays/tls/tls.crt
      - IR_TLS_KEY=/etc/interfacerays/tls/tls.key

patches:
  - path: deployment-patch.yaml
  - target:
      version: v1
      kind: Service
      name: interfacerays
    patch: |-
      - op: replace
        path: /spec/ports/0/appProtocol
        value: https
