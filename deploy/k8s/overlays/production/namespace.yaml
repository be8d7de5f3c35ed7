---
apiVersion: v1
kind: Namespace
metadata:
  name: interfacerays
  labels:
    # The pods run non-root, without privileges or extra capabilities: the restricted profile.
    pod-security.kubernetes.io/enforce: restricted
