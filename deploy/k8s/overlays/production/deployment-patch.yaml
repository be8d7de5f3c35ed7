---
# Bigger replicas: more CPU per pod means larger inference batches across sessions.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: interfacerays
spec:
  template:
    spec:
      containers:
        - name: interfacerays
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "4"
              memory: 4Gi
