openapi: 3.1.0
info:
  title: InterFaceRays retargeting service
  description: 'Retargets human-furniture interaction motion onto new furniture. The streaming API is gRPC (interfacerays.v1.Retargeter, proto/interfacerays/v1/retargeter.proto); this HTTP API serves scenes, whole clips, info, probes and metrics. Errors are application/problem+json naming the field. With an API key configured, send `Authorization: Bearer <key>` or `X-Api-Key: <key>` (probes, metrics and this document are exempt).'
  license:
    name: see repository
  version: v1
paths:
  /healthz:
    get:
      tags: []
      summary: 'Liveness: the process answers.'
      operationId: healthz
      responses:
        '200':
          description: Alive
          content:
            text/plain:
              schema:
                type: string
  /metrics:
    get:
      tags: []
      summary: Prometheus metrics (OpenMetrics text).
      operationId: metrics
      responses:
        '200':
          description: OpenMetrics text
          content:
            application/openmetrics-text: {}
  /openapi.yaml:
    get:
      tags: []
      summary: This API's OpenAPI description.
      operationId: openapi_yaml
      responses:
        '200':
          description: OpenAPI 3 YAML
          content:
            application/yaml: {}
  /readyz:
    get:
      tags: []
      summary: 'Readiness: 200 while serving, 503 once draining.'
      operationId: readyz
      responses:
        '200':
          description: Ready
          content:
            text/plain:
              schema:
                type: string
        '503':
          description: Draining
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /v1/info:
    get:
      tags: []
      summary: Model versions, backend and limits.
      operationId: info
      responses:
        '200':
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Info'
  /v1/retarget:
    post:
      tags: []
      summary: |-
        Retarget a whole clip: JSON frames (the motion JSON format), BVH, a skinned GLB or an
        animated FBX skeleton in; JSON,
        BVH or a skinned GLB with the target furniture out by `Accept` (`application/json`,
        default, `application/x-bvh` or `model/gltf-binary`); BVH on a BVH body's own rig and GLB
        on a glTF body's own character unless `rig=canonical`.
      description: |-
        Session defaults, the same as gRPC `RetargetOptions` and the `retarget` CLI: method
        `faithful`; foot lock on; z = 0 unless `seed`; height measured from the BVH bind pose (or
        the JSON clip's) when in 0.5 to 3 m, else 1.8 m; fps from the clip, 10 to 240; solver weights
        trunk 2, limbs 1, orientation 0.2, hands 0.5, regularizer ω_r 0.01.
      operationId: retarget
      parameters:
      - name: source
        in: query
        description: Source scene id (from `POST /v1/scenes`).
        required: true
        schema:
          type: string
          pattern: ^[0-9a-f]{64}$
      - name: target
        in: query
        description: Target scene id.
        required: true
        schema:
          type: string
          pattern: ^[0-9a-f]{64}$
      - name: label_rules
        in: query
        description: Label remapping rules, e.g. `desk=board,chair=null`.
        required: false
        schema:
          type: string
      - name: seed
        in: query
        description: 'Seed for sampled latents; absent: deterministic (z = 0).'
        required: false
        schema:
          type: integer
          format: int64
          minimum: 0
      - name: height
        in: query
        description: |-
          Character height in metres, 0.5 to 3 (default: the JSON clip's, or measured from the BVH
          bind pose, joints and End Sites, when that lies in 0.5 to 3 m, else 1.8).
        required: false
        schema:
          type: number
          format: float
          maximum: 3
          minimum: 0.5
      - name: method
        in: query
        description: |-
          `faithful` (default): keep the performer's pose wherever the target allows it; `paper`:
          the generated key pose leads (the paper's pipeline).
        required: false
        schema:
          type: string
          pattern: ^(faithful|paper)$
      - name: foot_lock
        in: query
        description: Pin planted toes (no foot sliding); default true. `false` for deliberate slides.
        required: false
        schema:
          type: boolean
      - name: tuning
        in: query
        description: |-
          The method's own numbers for this clip: a JSON object naming only the fields it
          changes, e.g. `{"hand_follow":0.3}` (URL-encoded; `GET /v1/info` `tuning` lists every
          field at its default). Absent: defaults.
        required: false
        schema:
          type: string
      - name: bvh_unit
        in: query
        description: 'BVH length unit: `cm` (default), `m`, or `fit` (scale to `height`).'
        required: false
        schema:
          type: string
          pattern: ^(cm|m|fit)$
      - name: bvh_up
        in: query
        description: 'BVH up axis: `y` (default) or `z`.'
        required: false
        schema:
          type: string
          pattern: ^[yYzZ]$
      - name: rig
        in: query
        description: |-
          The rig of a BVH or GLB answer: `input` (the default: a BVH body's own joints,
          hierarchy, OFFSETs and channels in a BVH answer; a glTF body's own nodes, meshes, skins
          and materials in a GLB answer; as the `retarget` CLI writes) or `canonical` (the
          25-joint canonical skeleton; always so for a JSON or FBX body).
        required: false
        schema:
          type: string
      - name: annotate
        in: query
        description: |-
          JSON answers only: add per frame gRPC's `source_contacts` and `remapped_contacts`
          (`[{effector, label}]`, the six effectors, label `null` out of contact) and `metrics`:
          `foot_sliding` (toes sliding into this frame, 0 to 2: FS's count), `slide_speed` (fastest
          horizontal speed of a toe on the ground, m/s), `penetration` (deepest contact sphere
          inside target furniture, metres) and `broken_interaction` (BI of this frame), as
          docs/EVAL.md "Metrics" defines them; and `rays`, the target scene's InterFaceRays as the
          paper's Fig. 5 draws them: only the rays that hit (at most 540), `points` (world
          `[x, y, z]`, metres, rounded to the millimetre), `iiw` (per ray the largest of its six
          weights, 0 to 1, rounded to 0.01) and `effector` (the index of that weight's effector:
          0 base, 1 spine, 2 right hand, 3 left hand, 4 right foot, 5 left foot), at most about
          17 kB of JSON per frame (4 to 6 kB for the 140 to 220 hits of the viewer's examples).
          The clip's `rays_iiw` says whose weights: `generated` (the IIW generator's Ê^IIW) or
          `eq3` (Eq. 3 on the answer's pose, for a model without an IIW generator). The rays are
          those of the model tick the frame was answered from, cast from its root. Default false: the answer is then a motion JSON clip that `POST /v1/retarget`
          reads back (it refuses these extra fields).
        required: false
        schema:
          type: boolean
      requestBody:
        description: 'The source clip: motion JSON (canonical poses), a BVH file of any supported rig, a skinned and animated GLB, or an FBX file (ASCII or binary 7.x) with an animated skeleton, its units and axes from the file''s own settings (docs/FORMATS.md). `application/octet-stream` is read as a GLB or an FBX by the body''s magic (`glTF`, `Kaydara FBX Binary`, or an ASCII FBX''s `; FBX` header); `text/plain` is a BVH unless it begins with that ASCII FBX header'
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MotionJson'
          application/octet-stream: {}
          application/x-bvh: {}
          model/gltf-binary: {}
          model/vnd.fbx: {}
          text/plain: {}
        required: true
      responses:
        '200':
          description: 'The retargeted clip, one frame per input frame: BVH on the body''s own rig (`rig=input`, the default for a BVH body) or on the canonical skeleton; a skinned GLB with the target furniture on a glTF body''s own character (its nodes, meshes, skins and materials, `rig=input`, the default for a glTF body) or on the canonical skeleton; JSON on the canonical skeleton'
          headers:
            Warning:
              schema:
                type: string
              description: What to check in the result, as `199 interfacerays "text"` (e.g. seated frames with no seat under them in the source scene); the text of the CLI's warning and of RetargetClipResponse.warnings
          content:
            application/json: {}
            application/x-bvh: {}
            model/gltf-binary: {}
        '400':
          description: Malformed request, a bad query parameter or a pose outside the limits (the field names what)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: Missing or wrong API key (when the server has one)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: 'Unknown scene id: upload it again'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Over the body or clip-length limits
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: A Content-Encoding other than gzip
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '422':
          description: The target scene cannot serve the source's contacts
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Overloaded or shutting down (see Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '504':
          description: Past the request deadline
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /v1/scenes:
    post:
      tags: []
      summary: 'Upload a furniture scene (idempotent: the same furniture always gets the same id).'
      operationId: put_scene
      parameters:
      - name: unit_scale
        in: query
        description: Metres per file unit (default 1).
        required: false
        schema:
          type: number
          format: float
          maximum: 1000
          exclusiveMinimum: 0
      - name: up_axis
        in: query
        description: 'Up axis of the file: `y` (default) or `z`.'
        required: false
        schema:
          type: string
          pattern: ^[yYzZ]$
      - name: label
        in: query
        description: 'Label for nodes that name none (chair, desk, bed, board, ground; `null`: not furniture).'
        required: false
        schema:
          type: string
          pattern: ^(chair|desk|bed|board|ground|null)$
      - name: coordinate_system
        in: query
        description: |-
          Axes and unit of a mesh JSON document: `gltf` (default: metres, Y up, right-handed),
          `unity` or `unreal` (as the gRPC CoordinateSystem), converted to glTF on the way in.
          Files keep their own convention (use `unit_scale` and `up_axis`).
        required: false
        schema:
          type: string
          pattern: ^(gltf|unity|unreal|GLTF|UNITY|UNREAL)$
      requestBody:
        description: 'A GLB, a glTF with embedded buffers, an OBJ, an FBX (ASCII or binary 7.x; units and axes from the file''s own settings, so `unit_scale` and `up_axis` other than 1 and `y` are refused), or a mesh JSON document. `application/octet-stream` (or no type) is read as the bytes show: the GLB magic, `Kaydara FBX Binary` or an ASCII FBX''s `; FBX` header, a JSON object, an OBJ statement; `text/plain` is an OBJ unless it begins with that ASCII FBX header'
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MeshDocument'
          application/octet-stream: {}
          model/gltf+json: {}
          model/gltf-binary: {}
          model/obj: {}
          model/vnd.fbx: {}
        required: true
      responses:
        '200':
          description: Already cached
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PutSceneResponse'
        '201':
          description: Built and cached
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PutSceneResponse'
        '400':
          description: Malformed scene, a bad query parameter or a vertex outside the world bound (the field names the part)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: Missing or wrong API key (when the server has one)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '413':
          description: Over the size limits (body, decompressed body, triangles)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '415':
          description: A Content-Encoding other than gzip
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Overloaded or shutting down (see Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '504':
          description: Past the request deadline
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
  /v1/scenes/{id}:
    get:
      tags: []
      summary: A cached scene's summary.
      operationId: get_scene
      parameters:
      - name: id
        in: path
        description: Scene content id (64 hex digits)
        required: true
        schema:
          type: string
          pattern: ^[0-9a-f]{64}$
      responses:
        '200':
          description: Cached
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SceneSummary'
        '400':
          description: Not a scene id (64 lower-case hex digits)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '401':
          description: Missing or wrong API key (when the server has one)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '404':
          description: 'Not cached here: upload it again'
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '503':
          description: Overloaded or shutting down (see Retry-After)
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '504':
          description: Past the request deadline
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
components:
  schemas:
    CanonicalJoint:
      type: string
      description: A canonical joint name (`skeleton::Joint`).
      enum:
      - Hips
      - Spine
      - Spine1
      - Spine2
      - Neck
      - Head
      - HeadEnd
      - LeftShoulder
      - LeftArm
      - LeftForeArm
      - LeftHand
      - LeftHandEnd
      - RightShoulder
      - RightArm
      - RightForeArm
      - RightHand
      - RightHandEnd
      - LeftUpLeg
      - LeftLeg
      - LeftFoot
      - LeftToeBase
      - RightUpLeg
      - RightLeg
      - RightFoot
      - RightToeBase
    Info:
      type: object
      description: Model and server information.
      required:
      - version
      - model_variant
      - backend
      - models
      - limits
      - coordinate_systems
      - sessions_active
      - uptime_s
      - tuning
      properties:
        backend:
          type: string
          description: Inference backend (`tract`, `onnxruntime`).
        coordinate_systems:
          type: array
          items:
            type: string
          description: Coordinate systems a Retarget stream may use.
        limits:
          $ref: '#/components/schemas/Limits'
        model_variant:
          type: string
          description: Model variant (e.g. `ours`).
        models:
          description: Decoder details (names, versions, hashes) as the model loader reports them.
        sessions_active:
          type: integer
          minimum: 0
        tuning:
          type: object
          description: |-
            The method's own numbers every session runs with (`retarget::Tuning`: follow rates,
            faithful prior, seat and foot-lock thresholds), each documented with the measurement
            that chose it in docs/ARCHITECTURE.md "Method numbers".
        uptime_s:
          type: number
          format: double
        version:
          type: string
          description: Server version (crate version).
    Limits:
      type: object
      description: Server limits, as `GET /v1/info` reports them.
      required:
      - max_sessions
      - max_requests
      - max_message_bytes
      - max_clip_frames
      - max_scene_bytes
      - max_scene_triangles
      - scene_cache_bytes
      - max_batch
      - request_timeout_ms
      - frame_timeout_ms
      - idle_timeout_ms
      - world_bound_m
      - quaternion_norm_tolerance
      - max_skeleton_joints
      - min_bone_length_m
      - max_queue_delay_ms
      - max_frame_lag_ms
      - batch_queue
      properties:
        batch_queue:
          type: integer
          description: Inference rows that may queue across sessions before frames are refused.
          minimum: 0
        frame_timeout_ms:
          type: integer
          format: int64
          minimum: 0
        idle_timeout_ms:
          type: integer
          format: int64
          minimum: 0
        max_batch:
          type: integer
          minimum: 0
        max_clip_frames:
          type: integer
          minimum: 0
        max_frame_lag_ms:
          type: integer
          format: int64
          description: |-
            Longest a stream's next frame may wait behind its earlier ones before the stream is
            refused (`--max-frame-lag`: overload that queues in the stream itself).
          minimum: 0
        max_message_bytes:
          type: integer
          minimum: 0
        max_queue_delay_ms:
          type: integer
          format: int64
          description: Longest a frame waits for a compute thread before it is refused (overload).
          minimum: 0
        max_requests:
          type: integer
          minimum: 0
        max_scene_bytes:
          type: integer
          format: int64
          minimum: 0
        max_scene_triangles:
          type: integer
          minimum: 0
        max_sessions:
          type: integer
          minimum: 0
        max_skeleton_joints:
          type: integer
          description: Most joints in a gRPC `Skeleton`.
          minimum: 0
        min_bone_length_m:
          type: number
          format: float
          description: Shortest canonical bone (metres) in a client skeleton's bind pose.
        quaternion_norm_tolerance:
          type: number
          format: float
          description: A rotation quaternion's norm may differ from 1 by at most this (then normalised).
        request_timeout_ms:
          type: integer
          format: int64
          minimum: 0
        scene_cache_bytes:
          type: integer
          format: int64
          minimum: 0
        world_bound_m:
          type: number
          format: float
          description: |-
            Every client position (joints, hips, scene vertices) lies within ± this many metres
            of the origin on each axis (`--world-bound`).
    MeshDocument:
      type: object
      description: |-
        Inline meshes (`application/json` without a glTF `asset`): metres, Y up, unless the
        `coordinate_system` query parameter says otherwise.
      required:
      - meshes
      properties:
        meshes:
          type: array
          items:
            $ref: '#/components/schemas/MeshJson'
          description: 'At least one mesh: a scene with no furniture is refused.'
          minItems: 1
      additionalProperties: false
    MeshJson:
      type: object
      required:
      - label
      - positions
      - triangles
      properties:
        label:
          type: string
          description: chair, desk, bed, board or ground.
          pattern: ^(chair|desk|bed|board|ground)$
        name:
          type: string
        positions:
          type: array
          items:
            $ref: '#/components/schemas/Point3'
          description: Vertex positions (metres), within the world bound (`/v1/info` limits).
          minItems: 1
        triangles:
          type: array
          items:
            $ref: '#/components/schemas/Triangle'
          description: Vertex indices per triangle, each below the number of positions.
          minItems: 1
      additionalProperties: false
    MotionJson:
      type: object
      description: |-
        The motion JSON clip (`motion::json`), for the API description only: the reader checks
        it field by field.
      required:
      - fps
      - joints
      - frames
      properties:
        fps:
          type: number
          format: float
          description: Frames per second, 10 to 240.
          maximum: 240
          minimum: 10
        frames:
          type: array
          items:
            $ref: '#/components/schemas/MotionJsonFrame'
          minItems: 1
        height:
          type:
          - number
          - 'null'
          format: float
          description: Character height in metres (default 1.8).
          maximum: 3
          minimum: 0.5
        joints:
          type: array
          items:
            $ref: '#/components/schemas/CanonicalJoint'
          description: 'The 25 canonical joint names, each once: the order of every frame''s rotations.'
          maxItems: 25
          minItems: 25
          uniqueItems: true
    MotionJsonFrame:
      type: object
      description: One frame of a motion JSON clip.
      required:
      - hips
      - rotations
      properties:
        hips:
          type: array
          items:
            $ref: '#/components/schemas/WorldCoordinate'
          description: Pelvis world position (metres), within the world bound (`/v1/info` limits).
          maxItems: 3
          minItems: 3
        rotations:
          type: array
          items:
            $ref: '#/components/schemas/QuatJson'
          description: One quaternion `[x, y, z, w]` per joint of `joints`; non-unit ones are normalised.
          maxItems: 25
          minItems: 25
    Point3:
      type: array
      items:
        $ref: '#/components/schemas/WorldCoordinate'
      description: A vertex position `[x, y, z]` in metres.
      maxItems: 3
      minItems: 3
    Problem:
      type: object
      description: RFC 9457 problem details, with the extension member `field`.
      required:
      - type
      - title
      - status
      - detail
      - code
      properties:
        code:
          type: string
          description: The matching gRPC status code name (`INVALID_ARGUMENT`, ...).
        detail:
          type: string
          description: What went wrong, naming the field.
        field:
          type:
          - string
          - 'null'
          description: The request field at fault (JSON pointer-like path), when one is.
        status:
          type: integer
          format: int32
          description: The HTTP status code.
          minimum: 0
        title:
          type: string
          description: Short summary of the problem type.
        type:
          type: string
          description: A URI naming the problem type.
    PutSceneResponse:
      type: object
      description: Response of `POST /v1/scenes`.
      required:
      - id
      - cached
      - scene
      properties:
        cached:
          type: boolean
          description: True when the scene was already cached.
        id:
          type: string
          description: 'Content id: use it as `source` / `target`.'
        scene:
          $ref: '#/components/schemas/SceneSummary'
    QuatComponent:
      type: number
      format: float
      description: A quaternion component.
      maximum: 2
      minimum: -2
    QuatJson:
      type: array
      items:
        $ref: '#/components/schemas/QuatComponent'
      description: A quaternion `[x, y, z, w]`, not zero.
      maxItems: 4
      minItems: 4
    SceneSummary:
      type: object
      description: What a scene is, for clients (`GET /v1/scenes/{id}`, `PutSceneResponse.info`).
      required:
      - id
      - meshes
      - triangles
      - degenerate_skipped
      - primitives_skipped
      - labels
      - bytes
      properties:
        bounds_max:
          type:
          - array
          - 'null'
          items:
            type: number
            format: float
        bounds_min:
          type:
          - array
          - 'null'
          items:
            type: number
            format: float
          description: Furniture bounding box (metres, glTF frame); absent for an empty scene.
        bytes:
          type: integer
          format: int64
          description: Estimated bytes the scene holds in the cache.
          minimum: 0
        degenerate_skipped:
          type: integer
          minimum: 0
        id:
          type: string
          description: Content id (hex SHA-256 of the canonical triangles and labels).
        labels:
          type: array
          items:
            type: string
          description: Furniture labels present (ground is always implied).
        meshes:
          type: integer
          minimum: 0
        primitives_skipped:
          type: integer
          minimum: 0
        triangles:
          type: integer
          minimum: 0
    Triangle:
      type: array
      items:
        type: integer
        format: int32
        minimum: 0
      description: 'A triangle: three indices into `positions`.'
      maxItems: 3
      minItems: 3
    WorldCoordinate:
      type: number
      format: float
      description: A position coordinate in metres, within the default world bound.
      maximum: 1000
      minimum: -1000
