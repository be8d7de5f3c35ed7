---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: interfacerays
spec:
  template:
    spec:
      containers:
        - name: interfacerays
          startupProbe:
            httpGet:
              scheme: HTTPS
          livenessProbe:
            httpGet:
              scheme: HTTPS
          readinessProbe:
            httpGet:
              scheme: HTTPS
          volumeMounts:
            - name: tls
              mountPath: /etc/interfacerays/tls
              readOnly: true
      volumes:
        - name: tls
          secret:
            secretName: interfacerays-tls
            defaultMode: 0440
