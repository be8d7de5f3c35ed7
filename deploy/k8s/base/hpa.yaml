---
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
    # Scaling down ends streams (they drain and reconnect elsewhere): go slowly.
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 120
