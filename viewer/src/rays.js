// The target scene's InterFaceRays, coloured by IIW as in the paper's Fig. 5: a small sphere
// where each ray hits the furniture, in the colour of the body part it serves most (red base,
// blue spine, green hands, cyan feet; grey below IIW_VISIBLE), larger and stronger in colour
// with the weight. The points and weights are the REST answer's `frames[i].rays`
// (annotate=true; openapi.yaml): world positions, per ray the largest weight and its effector.
// Colours and the threshold are the renderer's (src/render/palette.rs).
import * as THREE from 'three';

// Per effector in `Effector` order (base, spine, right hand, left hand, right foot, left foot).
export const RAY_COLOURS = [0xe21e1e, 0x1e50eb, 0x16a828, 0x16a828, 0x00c4dc, 0x00c4dc];
export const IDLE_COLOUR = 0x969696;
// A weight below this is drawn idle (render::palette::IIW_VISIBLE).
export const IIW_VISIBLE = 0.02;
const MAX_RAYS = 540;
const IDLE_RADIUS = 0.012;
const RADIUS = 0.018;
const RADIUS_PER_WEIGHT = 0.02;

export class RayPoints {
  constructor() {
    // Unlit, so a sphere reads as its colour from every side (and the browser test can find it).
    const material = new THREE.MeshBasicMaterial({ color: 0xffffff });
    this.mesh = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 10, 8), material, MAX_RAYS);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
    this.mesh.name = 'InterFaceRays';
    this.matrix = new THREE.Matrix4();
    this.colour = new THREE.Color();
    this.idle = new THREE.Color(IDLE_COLOUR);
  }

  /// Shows frame `f`'s rays (`f.rays`; none: nothing); returns what is drawn, for the page.
  show(f) {
    const rays = f.rays;
    const n = rays ? Math.min(rays.points.length, MAX_RAYS) : 0;
    let weighted = 0;
    let strongest = null;
    for (let i = 0; i < n; i++) {
      const [x, y, z] = rays.points[i];
      const w = rays.iiw[i];
      const on = w >= IIW_VISIBLE;
      const r = on ? RADIUS + RADIUS_PER_WEIGHT * w : IDLE_RADIUS;
      this.matrix.makeScale(r, r, r).setPosition(x, y, z);
      this.mesh.setMatrixAt(i, this.matrix);
      if (on) {
        weighted += 1;
        if (!strongest || w > strongest.w) strongest = { w, effector: rays.effector[i] };
        // Faint at the threshold, the full colour at 1 (palette.rs ray_opacity, over white).
        this.colour.set(RAY_COLOURS[rays.effector[i]] ?? IDLE_COLOUR).lerp(this.idle, 0.6 * (1 - w));
      } else {
        this.colour.copy(this.idle);
      }
      this.mesh.setColorAt(i, this.colour);
    }
    this.mesh.count = n;
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
    return { drawn: n, weighted, strongest };
  }
}
