// The viewer page (docs/VIEWER.md): uploads two scenes, retargets a clip through the REST API
// (the answer as motion JSON and as a skinned GLB), and plays the source and the result side
// by side with the furniture, the contact spheres, the target's InterFaceRays coloured by IIW
// and a per-frame strip.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { Api, MEDIA, clipKind, sceneType } from './api.js';
import { View, meshDocument, paint, sideBox, toServerFrame } from './view.js';
import { Figure, bvhSource, gltfSource, jsonSource, poseCanonical } from './figure.js';
import { ContactSpheres, EFFECTORS, EFFECTOR_NAMES } from './contacts.js';
import { Strip } from './strip.js';
import { RayPoints } from './rays.js';

// Bundled examples (assets/viewer/examples/; docs/VIEWER.md says how they were made).
const EXAMPLES = [
  { name: 'Sit down: chair → a stool (test split)', clip: 'chair-source.bvh', source: 'chair-source.glb', target: 'chair-target.glb' },
  { name: 'Sit down: chair → chair at a desk', clip: 'chair-source.bvh', source: 'chair-source.glb', target: 'desk-target.glb' },
];
const SOURCE_COLOUR = 0x3a78c2;
const RESULT_COLOUR = 0xd9822b;
// The character height the server assumes for a BVH `bvh_unit=fit` (skeleton::DEFAULT_HEIGHT).
const DEFAULT_HEIGHT = 1.8;

const $ = (id) => document.getElementById(id);
const api = new Api();
const view = new View($('view'));
const strip = new Strip($('strip'), (i) => { stop(); setFrame(i); });
let run = null;
let frame = 0;
let playing = null;

function status(text) { $('status').textContent = text; }

function showError(e) {
  const box = $('error');
  box.hidden = !e;
  box.textContent = e ? (e.message ?? String(e)) : '';
  if (e) console.warn(e);
}

function busy(on) {
  for (const id of ['run-example', 'run-files']) $(id).disabled = on;
  $('cancel').hidden = !on;
}

function fillExamples() {
  for (const [i, ex] of EXAMPLES.entries()) $('example').add(new Option(ex.name, String(i)));
}

async function exampleFile(name) {
  let res;
  try {
    res = await fetch(`examples/${name}`);
  } catch (e) {
    throw new Error(`examples/${name}: ${e.message}`);
  }
  if (!res.ok) throw new Error(`examples/${name}: ${res.status} ${res.statusText}`);
  return { name, bytes: await res.arrayBuffer() };
}

async function exampleInput() {
  const ex = EXAMPLES[Number($('example').value)];
  const [clip, source, target] = await Promise.all([ex.clip, ex.source, ex.target].map(exampleFile));
  return { clip, source, target, scene: {}, bvh: { bvh_unit: 'cm', bvh_up: 'y' } };
}

async function fileInput() {
  const pick = async (id, what) => {
    const f = $(id).files[0];
    if (!f) throw new Error(`choose a ${what} file first`);
    return { name: f.name, bytes: await f.arrayBuffer() };
  };
  const [clip, source, target] = [await pick('clip-file', 'source clip'), await pick('source-file', 'source scene'), await pick('target-file', 'target scene')];
  const scale = Number($('scene-scale').value);
  if (!(scale > 0)) throw new Error('metres per unit: a positive number');
  return {
    clip, source, target,
    scene: { up_axis: $('scene-up').value, unit_scale: String(scale) },
    bvh: { bvh_unit: $('bvh-unit').value, bvh_up: $('bvh-up').value },
  };
}

async function start(makeInput) {
  busy(true);
  showError(null);
  stop();
  try {
    const input = await makeInput();
    await retarget(input);
  } catch (e) {
    status('');
    showError(e);
  } finally {
    busy(false);
  }
}

async function retarget(input) {
  const clip = { ...input.clip, ...clipKind(input.clip.name) };
  sceneType(input.source.name);
  sceneType(input.target.name);
  status(`Uploading the source scene ${input.source.name}…`);
  const src = await api.putScene(input.source.name, input.source.bytes, input.scene);
  status(`Uploading the target scene ${input.target.name}…`);
  const dst = await api.putScene(input.target.name, input.target.bytes, input.scene);
  const params = {
    source: src.id, target: dst.id, method: $('method').value, foot_lock: String($('foot-lock').checked),
    ...(clip.kind === 'bvh' ? input.bvh : {}),
  };
  status(`Retargeting ${input.clip.name}…`);
  // `annotate`: per frame the model's contact labels, the metrics and the target's rays with
  // their IIW (JSON answers only).
  const [json, glb] = await Promise.all([
    api.retarget(clip, { ...params, annotate: 'true' }, 'json'), api.retarget(clip, params, 'glb'),
  ]);
  const motion = JSON.parse(new TextDecoder().decode(json.bytes));
  const gltf = await new GLTFLoader().parseAsync(glb.bytes.slice(0), '');
  run = { input, clip, params, json, glb, motion, fps: motion.fps, n: motion.frames.length };
  const notes = await show(run, gltf);
  const warning = json.warning ? `\nServer warning: ${json.warning}` : '';
  status(`${input.clip.name} → ${input.target.name}: ${run.n} frames at ${run.fps.toFixed(2)} fps, ` +
    `character height ${motion.height.toFixed(2)} m.${warning}${notes}`);
  $('status').dataset.glb = `loaded: ${gltf.animations.map((a) => a.name).join(', ')}`;
  for (const b of document.querySelectorAll('.download')) b.disabled = false;
  $('play').disabled = false;
  $('scrub').disabled = false;
  $('scrub').max = String(run.n - 1);
  play();
}

/// Builds both sides from the answers; the per-frame values; returns notes for the status.
async function show(r, gltf) {
  view.clear();
  r.result = resultSide(r.motion, gltf);
  const notes = [];
  try {
    r.source = await sourceSide(r, r.result.hips, notes);
  } catch (e) {
    r.source = null;
    notes.push(`The source clip is not drawn: ${e.message}`);
  }
  const perFrame = measure(r);
  strip.set(perFrame.pelvis, perFrame.sourcePelvis, perFrame.contacts, perFrame.metrics);
  r.extents = perFrame.extents;
  view.layout($('overlay').checked, r.extents);
  setFrame(0);
  return notes.map((n) => `\n${n}`).join('');
}

/// The retargeted side: the GLB answer's character and target furniture, posed from the
/// JSON answer.
function resultSide(motion, gltf) {
  const furniture = paint(gltf.scene, RESULT_COLOUR);
  view.result.add(gltf.scene);
  const joints = new Map();
  gltf.scene.traverse((o) => { if (o.isBone) joints.set(o.name, o); });
  const nodes = motion.joints.map((name) => joints.get(name));
  const lost = motion.joints.filter((_, k) => !nodes[k]);
  if (lost.length) throw new Error(`the GLB answer lacks the joints ${lost.join(', ')}`);
  const hips = joints.get('Hips');
  const spheres = new ContactSpheres(joints, motion.height, furniture, view.result);
  view.result.add(spheres.group);
  const rays = new RayPoints();
  rays.mesh.visible = $('rays').checked;
  view.result.add(rays.mesh);
  return { nodes, hips, joints, spheres, furniture, rays };
}

/// The source side as the page reads the files: the scene (not an FBX one: `notes` says so)
/// and the character.
async function sourceSide(r, canonicalHips, notes) {
  const { input, clip } = r;
  let furniture = [];
  try {
    const scene = await parseScene(input.source, input.scene);
    furniture = paint(scene, SOURCE_COLOUR);
    view.source.add(scene);
  } catch (e) {
    notes.push(`The source scene is not drawn: ${e.message}`);
  }
  const text = () => new TextDecoder().decode(input.clip.bytes);
  let character;
  if (clip.kind === 'bvh') {
    character = bvhSource(text(), input.bvh.bvh_unit, input.bvh.bvh_up, DEFAULT_HEIGHT);
  } else if (clip.kind === 'json') {
    character = jsonSource(JSON.parse(text()), canonicalHips);
  } else if (clip.kind === 'fbx') {
    throw new Error('the page draws no FBX (the server reads it)');
  } else {
    character = gltfSource(await new GLTFLoader().parseAsync(input.clip.bytes.slice(0), ''));
    paint(character.root, SOURCE_COLOUR);
  }
  if (character.player.missing.length) console.warn('source tracks without a node', character.player.missing);
  view.source.add(character.root);
  const figure = new Figure(character.bones, SOURCE_COLOUR);
  view.source.add(figure.group);
  return { ...character, figure, furniture };
}

/// A scene file drawn as the server reads it (GLB, glTF, OBJ, mesh JSON; `up_axis`,
/// `unit_scale` for files).
async function parseScene(file, options) {
  const type = sceneType(file.name);
  if (type === MEDIA.fbx) throw new Error('the page draws no FBX (the server reads it)');
  if (type === MEDIA.json) {
    const doc = JSON.parse(new TextDecoder().decode(file.bytes));
    if (!doc.asset) return meshDocument(doc);
  }
  const object = type === MEDIA.obj
    ? new OBJLoader().parse(new TextDecoder().decode(file.bytes))
    : (await new GLTFLoader().parseAsync(file.bytes.slice(0), '')).scene;
  return toServerFrame(object, options.up_axis ?? 'y', Number(options.unit_scale ?? 1));
}

/// Per effector the label the model was asked to touch in frame `f` of the answer
/// (`remapped_contacts`), or null when the answer carries none.
function answerContacts(f) {
  if (!Array.isArray(f.remapped_contacts)) return null;
  const touching = EFFECTORS.map(() => null);
  for (const c of f.remapped_contacts) {
    const e = EFFECTOR_NAMES.indexOf(c.effector);
    if (e >= 0 && c.label !== 'null') touching[e] = c.label;
  }
  return touching;
}

/// Every frame once: pelvis heights, contacts (the answer's, else the page's own check), the
/// answer's metrics, and each side's extent for the layout.
function measure(r) {
  const paths = { source: new THREE.Box3(), result: new THREE.Box3() };
  const out = { pelvis: [], sourcePelvis: [], contacts: [], metrics: [] };
  const v = new THREE.Vector3();
  for (let i = 0; i < r.n; i++) {
    poseResult(r, i);
    const f = r.motion.frames[i];
    out.pelvis.push(f.hips[1]);
    out.contacts.push(answerContacts(f) ?? r.result.spheres.sense());
    if (f.metrics) out.metrics.push(f.metrics);
    for (const j of r.result.joints.values()) paths.result.expandByPoint(view.result.worldToLocal(j.getWorldPosition(v)));
    if (r.source) {
      r.source.player.pose(i, r.fps);
      view.source.updateMatrixWorld(true);
      out.sourcePelvis.push(view.source.worldToLocal(r.source.bones[0].getWorldPosition(v)).y);
      for (const b of r.source.bones) paths.source.expandByPoint(view.source.worldToLocal(b.getWorldPosition(v)));
    }
  }
  out.extents = {
    result: sideBox(r.result.furniture, view.result, paths.result, r.motion.height),
    source: sideBox(r.source?.furniture ?? [], view.source, paths.source, r.motion.height),
  };
  return out;
}

function poseResult(r, i) {
  poseCanonical(r.motion.frames[i], r.result.nodes, r.result.hips);
}

function setFrame(i) {
  if (!run) return;
  frame = i;
  poseResult(run, i);
  const f = run.motion.frames[i];
  const labels = answerContacts(f);
  const sensed = run.result.spheres.sense();
  const touching = labels ?? sensed;
  run.result.spheres.show(labels);
  if (run.source) {
    run.source.player.pose(i, run.fps);
    run.source.figure.update(view.source);
  }
  const h = run.motion.frames[i].hips[1];
  $('frame').textContent = `frame ${i} of ${run.n} · ${(i / run.fps).toFixed(2)} s`;
  $('frame').dataset.frame = String(i);
  $('pelvis').textContent = `${h.toFixed(3)} m`;
  $('pelvis').dataset.value = String(h);
  const names = EFFECTORS.flatMap((name, e) => (touching[e] ? [`${name} ${touching[e]}`] : []));
  $('contacts').textContent = names.length ? names.join(', ') : 'none';
  $('contacts').dataset.labels = JSON.stringify(touching);
  $('contacts').title = labels ? 'what the model was asked to touch (the answer\'s remapped_contacts)' : 'the page\'s own check';
  showRays(f);
  const m = f.metrics;
  $('metrics').textContent = m
    ? `FS ${m.foot_sliding} · ${m.slide_speed.toFixed(2)} m/s · pen. ${(m.penetration * 100).toFixed(1)} cm · BI ${m.broken_interaction ? 'broken' : 'ok'}`
    : '–';
  $('metrics').dataset.penetration = m ? String(m.penetration) : '';
  $('metrics').title = 'sliding toes, fastest grounded toe, deepest contact sphere in furniture, broken interaction (eval::metrics)';
  $('scrub').value = String(i);
  strip.draw(i);
}

/// The frame's InterFaceRays in the view and their count in the timeline.
function showRays(f) {
  const r = run.result.rays.show(f);
  const info = $('ray-info');
  const top = r.strongest ? `; the strongest ${r.strongest.w.toFixed(2)}, ${EFFECTOR_NAMES[r.strongest.effector]}` : '';
  info.textContent = f.rays ? `${r.drawn} hits · ${r.weighted} weighted` : '–';
  info.dataset.drawn = String(r.drawn);
  info.dataset.weighted = String(r.weighted);
  info.title = `the target's InterFaceRays that hit (frames[i].rays), coloured by their largest IIW (${run.motion.rays_iiw ?? 'none'})${top}`;
}

function play() {
  if (!run) return;
  playing = { t0: performance.now(), from: frame };
  $('play').textContent = 'Pause';
}

function stop() {
  playing = null;
  $('play').textContent = 'Play';
}

view.beforeRender = () => {
  if (!playing || !run) return;
  const i = (playing.from + Math.floor(((performance.now() - playing.t0) / 1000) * run.fps)) % run.n;
  if (i !== frame) setFrame(i);
};

async function download(format) {
  if (!run) return;
  const ext = { bvh: 'bvh', json: 'json', glb: 'glb' }[format];
  try {
    showError(null);
    const answer = format === 'json' ? { bytes: motionJson(run.motion) } : format === 'glb' ? run.glb
      : await api.retarget(run.clip, run.params, 'bvh');
    const url = URL.createObjectURL(new Blob([answer.bytes], { type: MEDIA[format] }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `${run.input.clip.name.replace(/\.[^.]*$/, '')}-retargeted.${ext}`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  } catch (e) {
    showError(e);
  }
}

/// The answer as a plain motion JSON clip (the annotations dropped), which the REST API reads
/// back as a source clip.
function motionJson(motion) {
  const { fps, height, joints } = motion;
  const frames = motion.frames.map((f) => ({ hips: f.hips, rotations: f.rotations }));
  return new TextEncoder().encode(JSON.stringify({ fps, height, joints, frames }));
}

fillExamples();
$('key').addEventListener('input', (e) => { api.key = e.target.value.trim(); });
$('run-example').addEventListener('click', () => start(exampleInput));
$('run-files').addEventListener('click', () => start(fileInput));
$('cancel').addEventListener('click', () => api.cancelAll());
$('play').addEventListener('click', () => (playing ? stop() : play()));
$('scrub').addEventListener('input', (e) => { stop(); setFrame(Number(e.target.value)); });
$('rays').addEventListener('change', () => {
  if (run) run.result.rays.mesh.visible = $('rays').checked;
});
$('overlay').addEventListener('change', () => {
  if (run) { view.layout($('overlay').checked, run.extents); setFrame(frame); }
});
for (const b of document.querySelectorAll('.download')) b.addEventListener('click', () => download(b.dataset.format));
status('Pick a bundled example, or your own files, and run it.');
