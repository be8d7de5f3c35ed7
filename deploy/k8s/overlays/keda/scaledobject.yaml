---
# The same policy as base/hpa.yaml (sessions per pod first, CPU second, gentle scale-down), with
# the production overlay's bounds.
apiVersion: keda.sh/v1alpha1
kind: ScaledObject
metadata:
  name: interfacerays
spec:
  scaleTargetRef:
    name: interfacerays
  minReplicaCount: 3
  maxReplicaCount: 30
  # How often KEDA runs the query (the HPA then reads it through KEDA's metrics server).
  pollingInterval: 15
  # No `fallback`: while Prometheus is unreachable the HPA keeps scaling up on CPU and skips
  # every scale-down, which keeps the streams where they are. A fallback would pin the
  # replica count to a fixed number instead, overriding the CPU trigger.
  advanced:
    horizontalPodAutoscalerConfig:
      behavior:
        scaleUp:
          stabilizationWindowSeconds: 30
          policies:
            - type: Pods
              value: 2
              periodSeconds: 60
        # Why so slow: base/hpa.yaml and docs/KUBERNETES.md, "Scaling down".
        scaleDown:
          stabilizationWindowSeconds: 600
          policies:
            - type: Pods
              value: 1
              periodSeconds: 180
  triggers:
    # The total of open streams over the Deployment's pods; AverageValue divides it by the
    # replica count, so the threshold is per pod: 60, 3/4 of the 80 streams that 2 cores
    # answered at p99 <= 33 ms in every run (BENCHMARKS.md, "Service"). Conservative for the
    # production overlay's 4-CPU limit until measured on that pod size.
    - type: prometheus
      name: sessions
      metricType: AverageValue
      metadata:
        # Prometheus Operator's governing Service; edit for yours.
        serverAddress: http://prometheus-operated.monitoring.svc:9090
        # The namespace is the production overlay's; the pod pattern is the Deployment's.
        query: >-
          sum(interfacerays_sessions_active{namespace="interfacerays",pod=~"interfacerays-[a-z0-9]+-[a-z0-9]+"})
        threshold: "60"
        # No open stream anywhere is a valid answer (0), not a failed query.
        ignoreNullValues: "true"
    # Unary RetargetClip / REST work opens no session: CPU, against the pods' requests.
    - type: cpu
      name: cpu
      metricType: Utilization
      metadata:
        value: "70"
