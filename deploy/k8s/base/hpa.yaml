---
# Scales on open Retarget streams per pod, with CPU as a second signal (the HPA takes the larger
# of the two replica counts). The sessions metric comes from the custom metrics API: install
# prometheus-adapter with the rule in deploy/k8s/prometheus-adapter (docs/KUBERNETES.md), or use
# overlays/keda instead of this object. Without a custom metrics API the HPA still scales up on
# CPU but never down (it skips a scale-down while a metric is missing).
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: interfacerays
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: interfacerays
  minReplicas: 2
  maxReplicas: 10
  metrics:
    # 60 streams per pod: 3/4 of the measured capacity of a 2-CPU replica (this Deployment's
    # request and limit). BENCHMARKS.md, "Service": on 2 cores shared with the load generator,
    # 80 streams x 30 FPS answered every frame at p99 <= 33 ms in every run (ONNX Runtime, the
    # image's backend; 1.40 cores); from 96 streams p99 passes one frame in some runs. The
    # quarter left covers the minute a new pod takes to be scheduled, start and receive streams
    # (only new streams go to it). Re-measure for other pod sizes.
    - type: Pods
      pods:
        metric:
          name: interfacerays_sessions_active
        target:
          type: AverageValue
          averageValue: "60"
    # Unary RetargetClip / REST work opens no session: CPU catches that load.
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 30
      policies:
        - type: Pods
          value: 2
          periodSeconds: 60
    # A removed pod drains: its streams go on for IR_DRAIN_GRACE, end UNAVAILABLE, and resume on
    # another pod from their last resume token (docs/KUBERNETES.md, "Scaling down"). That is a
    # reconnect per character, so go slowly: act on the highest recommendation of the last
    # 10 minutes (a wave of sessions ending and new ones starting does not remove pods), and
    # remove at most one pod every 3 minutes.
    scaleDown:
      stabilizationWindowSeconds: 600
      policies:
        - type: Pods
          value: 1
          periodSeconds: 180
