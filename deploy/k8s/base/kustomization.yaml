---
# InterFaceRays kustomize base (rendered by `kubectl kustomize deploy/k8s`, which points here).
# `kubectl apply -k deploy/k8s` applies it to the current namespace;
# deploy/k8s/overlays/production is an example overlay on top of it.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization

# Added to every object and to the pod template. The selectors are written out in each file
# (app.kubernetes.io/name + component) and are not touched here: selectors are immutable.
labels:
  - pairs:
      app.kubernetes.io/name: interfacerays
      app.kubernetes.io/component: retargeter
      app.kubernetes.io/part-of: interfacerays
    includeSelectors: false
    includeTemplates: true

resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml

# Server settings: the env fallbacks of `interfacerays serve` (see its --help). The model
# folder (IR_MODELS) and libonnxruntime (ORT_DYLIB_PATH) come with the image and stay its own.
# The generated name carries a content hash, so editing a value rolls the Deployment.
configMapGenerator:
  - name: interfacerays
    literals:
      - IR_BACKEND=onnxruntime
      - IR_HTTP_ADDR=0.0.0.0:8080
      - IR_GRPC_ADDR=0.0.0.0:50051
      - IR_LOG=json
      # SIGTERM drain: /readyz 503 for the delay, then live streams get the grace; keep
      # terminationGracePeriodSeconds (50 s in deployment.yaml) above the 5 s preStop wait +
      # delay + grace + 10 s + IR_FRAME_TIMEOUT (10 s by default): 47 s.
      - IR_DRAIN_DELAY=2s
      - IR_DRAIN_GRACE=20s
      # GOAWAY after 10 min: a client balancing on the headless Service re-resolves DNS and
      # finds pods added since; its open streams go on (grace 24 h, the server's default).
      - IR_MAX_CONNECTION_AGE=10m
      # Hard cap per pod: the load of BENCHMARKS.md's 30-minute soak on 2 cores (96 streams x
      # 30 FPS, every frame answered, p99 per minute median 15.8 ms, 8 of 30 minutes over 33 ms),
      # 1.6x the HPA's target of 60. Past it a new stream is RESOURCE_EXHAUSTED with Retry-After,
      # and a balancing client's retry lands on another pod.
      - IR_MAX_SESSIONS=96

images:
  - name: interfacerays
    newName: interfacerays
    newTag: "0.1.0"
