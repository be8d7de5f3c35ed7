// The REST calls the page makes (openapi.yaml): scenes up, a clip retargeted, nothing else.
// Every call sends the typed API key, has a deadline and can be cancelled, so a failed or
// stalled upload ends in a message, never in a page that waits forever.

// Longest a call may take before the page gives up; the server's own request deadline
// (`serve --request-timeout`) usually answers first, with a problem document.
const CALL_TIMEOUT_MS = 300_000;

export const MEDIA = {
  bvh: 'application/x-bvh',
  json: 'application/json',
  glb: 'model/gltf-binary',
  gltf: 'model/gltf+json',
  obj: 'model/obj',
  // FBX has no registered type; the server takes this one, clip or scene (openapi.yaml).
  fbx: 'model/vnd.fbx',
};

/// A failed call: what was asked, the status and the server's problem document (RFC 9457).
export class ApiError extends Error {
  constructor(what, status, problem, text) {
    const field = problem?.field ? ` (field: ${problem.field})` : '';
    const detail = problem?.detail ?? text ?? '';
    super(`${what}: ${status ? `${status} ${problem?.title ?? ''}` : 'no answer'}${field}\n${detail}`.trim());
    this.status = status;
    this.problem = problem;
  }
}

export class Api {
  constructor() {
    this.key = '';
    this.controllers = new Set();
  }

  /// Aborts every call in flight (the Cancel button).
  cancelAll() {
    for (const c of this.controllers) c.abort(new DOMException('cancelled', 'AbortError'));
  }

  async call(method, path, { params, body, contentType, accept } = {}) {
    const url = `../${path}${params ? `?${new URLSearchParams(params)}` : ''}`;
    const what = `${method} /${path}`;
    const headers = {};
    if (this.key) headers['X-Api-Key'] = this.key;
    if (contentType) headers['Content-Type'] = contentType;
    if (accept) headers.Accept = accept;
    const ctl = new AbortController();
    const timer = setTimeout(() => ctl.abort(new DOMException('timed out', 'TimeoutError')), CALL_TIMEOUT_MS);
    this.controllers.add(ctl);
    try {
      let res;
      try {
        res = await fetch(url, { method, headers, body, signal: ctl.signal });
      } catch (e) {
        const why = ctl.signal.aborted ? String(ctl.signal.reason?.message ?? 'aborted') : e.message;
        throw new ApiError(what, 0, null, `the request did not complete: ${why}`);
      }
      const bytes = await res.arrayBuffer();
      if (!res.ok) {
        const text = new TextDecoder().decode(bytes);
        let problem = null;
        try { problem = JSON.parse(text); } catch { /* not a problem document */ }
        throw new ApiError(what, res.status, problem, text.slice(0, 500));
      }
      return { bytes, type: res.headers.get('Content-Type') ?? '', warning: res.headers.get('Warning') };
    } finally {
      clearTimeout(timer);
      this.controllers.delete(ctl);
    }
  }

  /// POST /v1/scenes: the scene's content id.
  async putScene(name, file, params) {
    const type = sceneType(name);
    const r = await this.call('POST', 'v1/scenes', { params, body: file, contentType: type });
    return JSON.parse(new TextDecoder().decode(r.bytes));
  }

  /// POST /v1/retarget with the clip as body, the answer in `format` (Accept header).
  retarget(clip, params, format) {
    return this.call('POST', 'v1/retarget', {
      params, body: clip.bytes, contentType: clip.type, accept: MEDIA[format],
    });
  }
}

function extension(name) {
  const m = /\.([a-z0-9]+)$/i.exec(name);
  return m ? m[1].toLowerCase() : '';
}

/// The scene media type by file name (the REST API takes GLB, glTF, OBJ, FBX and mesh JSON).
export function sceneType(name) {
  const ext = extension(name);
  const type = { glb: MEDIA.glb, gltf: MEDIA.gltf, obj: MEDIA.obj, fbx: MEDIA.fbx, json: MEDIA.json }[ext];
  if (!type) {
    throw new Error(`${name}: a scene is .glb, .gltf, .obj, .fbx or mesh .json (the REST API takes no ${ext ? `.${ext}` : 'other'} files)`);
  }
  return type;
}

/// The clip kind and media type by file name (BVH, motion JSON, skinned glTF/GLB, FBX).
export function clipKind(name) {
  const ext = extension(name);
  const kind = { bvh: 'bvh', json: 'json', glb: 'glb', gltf: 'gltf', fbx: 'fbx' }[ext];
  if (!kind) {
    throw new Error(`${name}: a clip is .bvh, motion .json, a skinned .glb/.gltf or an animated .fbx (the REST API takes no ${ext ? `.${ext}` : 'other'} clips)`);
  }
  return { kind, type: MEDIA[kind] };
}
