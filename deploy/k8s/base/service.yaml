---
# ClusterIP Service: HTTP (REST, probes, metrics) and gRPC. appProtocol lets meshes and gateways
# (Envoy, Linkerd, Gateway API) treat 50051 as gRPC (HTTP/2) and balance per stream.
apiVersion: v1
kind: Service
metadata:
  name: interfacerays
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: interfacerays
    app.kubernetes.io/component: retargeter
  ports:
    - name: http
      port: 8080
      targetPort: http
      protocol: TCP
      appProtocol: http
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
---
# Headless Service for client-side balancing: DNS returns every ready pod, so a gRPC client with
# `dns:///interfacerays-headless:50051` and the round_robin policy spreads its streams itself.
apiVersion: v1
kind: Service
metadata:
  name: interfacerays-headless
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: interfacerays
    app.kubernetes.io/component: retargeter
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
