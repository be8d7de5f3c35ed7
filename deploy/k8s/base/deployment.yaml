---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: interfacerays
spec:
  # No `replicas`: the HorizontalPodAutoscaler owns the count (an applied value would reset it).
  revisionHistoryLimit: 5
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  selector:
    matchLabels:
      app.kubernetes.io/name: interfacerays
      app.kubernetes.io/component: retargeter
  template:
    metadata:
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false
      # SIGTERM drain: the pod leaves the Service endpoints and preStop waits for the load
      # balancers to notice (5 s); then the server gets SIGTERM: /readyz answers 503 for
      # IR_DRAIN_DELAY (2 s) before the listeners close, live streams go on for IR_DRAIN_GRACE
      # (20 s), then each answers the frame it holds and ends, and the server waits at most
      # 10 s + IR_FRAME_TIMEOUT (10 s) for the connections to close. Worst case
      # 5 + 2 + 20 + 20 = 47 s, so 50 s; the usual drain ends after about 27 s. Change this
      # with any of those values (the ConfigMap in kustomization.yaml, the preStop below).
      terminationGracePeriodSeconds: 50
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: interfacerays
              app.kubernetes.io/component: retargeter
      containers:
        - name: interfacerays
          image: interfacerays
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
            - name: grpc
              containerPort: 50051
              protocol: TCP
          envFrom:
            - configMapRef:
                name: interfacerays
          env:
            # Optional API key for both transports: create the Secret to turn auth on, e.g.
            #   kubectl create secret generic interfacerays-api-key --from-literal=api-key=...
            - name: IR_API_KEY
              valueFrom:
                secretKeyRef:
                  name: interfacerays-api-key
                  key: api-key
                  optional: true
            # Shared resume-token secret: a stream cut by a drain or a lost pod resumes on any
            # replica only when all sign with the same secret (docs/CLIENTS.md, "Resuming").
            # Without it each pod signs with its own random secret and a moved session starts
            # over. Create it once per installation, e.g.
            #   kubectl create secret generic interfacerays-resume \
            #     --from-literal=secret="$(openssl rand -hex 32)"
            - name: IR_RESUME_SECRET
              valueFrom:
                secretKeyRef:
                  name: interfacerays-resume
                  key: secret
                  optional: true
          # Model loading happens before /healthz answers: allow up to 60 s for it.
          startupProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 2
            failureThreshold: 30
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          # /readyz is ready once the models are loaded, and not ready while draining or shedding.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          lifecycle:
            preStop:
              exec:
                command: ["sleep", "5"]
          # Requests drive the HPA (CPU utilisation is measured against them). Inference and the
          # LM solve are CPU-bound; the limit keeps a replica's latency predictable. The request
          # is the limit: the HPA's 60 streams per pod were measured on 2 whole cores, and with a
          # smaller request its CPU target (70 % of it) would fire long before 60 streams.
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
