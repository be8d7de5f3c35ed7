// The viewer in a real browser (Debian's chromium, driven by playwright-core) against a real
// server that requires an API key: .ci/viewer-checks starts both. Checks, in order:
//   - /viewer loads without the key, and a run without the key shows the server's 401 in the
//     page and gives the buttons back (no hang);
//   - a bad scene upload shows the server's 400 naming the field, and gives the buttons back;
//   - with the key, a bundled example runs: the GLB answer loads through GLTFLoader, the
//     timeline plays (the frame counter advances), a known frame's pelvis height is shown and
//     equals the REST JSON answer's `frames[k].hips[1]` fetched here independently, and the
//     contact labels and penetration shown there are that answer's (`annotate=true`:
//     `remapped_contacts`, `metrics.penetration`), and that frame's InterFaceRays are drawn:
//     as many spheres as the answer's `frames[k].rays` has hits, as many weighted, and the
//     canvas changes where they are when the rays toggle is turned off;
//   - the BVH / JSON / GLB downloads are what their formats begin with;
//   - no page error or console error; screenshots in OUT.
// Usage: node browser.mjs BASE_URL API_KEY OUT_DIR
import { chromium } from 'playwright-core';
import { readFileSync, writeFileSync } from 'node:fs';

const [base, key, out] = process.argv.slice(2);
const WAIT_MS = 150_000;
const problems = [];
const fail = (what) => { throw new Error(what); };
const log = (what) => console.log(`viewer test: ${what}`);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  // WebGL on the CPU (no GPU on CI machines).
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 680 }, acceptDownloads: true });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  // 401 answers are expected below; the browser logs each failed fetch as a console error.
  const expectedStatus = new Set();
  page.on('response', (r) => { if (r.status() >= 400 && !expectedStatus.has(r.status())) problems.push(`${r.status()} ${r.url()}`); });

  const res = await page.goto(`${base}/viewer`);
  if (res.status() !== 200 || !page.url().endsWith('/viewer/')) fail(`/viewer: ${res.status()} at ${page.url()}`);
  await page.waitForSelector('#example option', { state: 'attached' });
  log('page loaded without the key');

  expectedStatus.add(401);
  await page.click('#run-example');
  const noKey = await waitError(page);
  if (!/401/.test(noKey)) fail(`no key: expected a 401 in the page, got: ${noKey}`);
  log(`without the key the page shows: ${noKey.split('\n')[0]}`);

  await page.fill('#key', key);
  expectedStatus.add(400);
  await page.setInputFiles('#clip-file', { name: 'clip.bvh', mimeType: 'application/x-bvh', buffer: Buffer.from('HIERARCHY\n') });
  await page.setInputFiles('#source-file', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('glTF not really') });
  await page.setInputFiles('#target-file', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('glTF not really') });
  await page.click('#run-files');
  const bad = await waitError(page);
  if (!/400/.test(bad) || !/field: body/.test(bad)) fail(`bad upload: expected a 400 naming the body, got: ${bad}`);
  await page.screenshot({ path: `${out}/viewer-error.png` });
  log(`a broken scene upload shows: ${bad.split('\n')[0]}`);
  for (const id of ['#clip-file', '#source-file', '#target-file']) await page.setInputFiles(id, []);

  const t0 = Date.now();
  await page.selectOption('#example', '0');
  await page.click('#run-example');
  await page.waitForSelector('#status[data-glb]', { timeout: WAIT_MS });
  const glb = await page.getAttribute('#status', 'data-glb');
  if (!/retargeted/.test(glb)) fail(`GLB answer: ${glb}`);
  log(`example ran in ${((Date.now() - t0) / 1000).toFixed(1)} s; GLTFLoader: ${glb}`);
  if (await page.isVisible('#error')) fail(`error after the example: ${await page.textContent('#error')}`);

  // Software WebGL on a busy machine may draw a frame a second: wait for the counter to move.
  const f1 = Number(await page.getAttribute('#frame', 'data-frame'));
  const t1 = Date.now();
  await page.waitForFunction((f) => Number(document.getElementById('frame').dataset.frame) > f, f1, { timeout: 20_000 })
    .catch(() => fail(`the timeline does not play: still frame ${f1} after 20 s`));
  const f2 = Number(await page.getAttribute('#frame', 'data-frame'));
  log(`playing: frame ${f1} → ${f2} in ${((Date.now() - t1) / 1000).toFixed(1)} s`);

  const n = Number(await page.getAttribute('#scrub', 'max')) + 1;
  const k = Math.floor(n * 0.6);
  await page.click('#play');
  await page.$eval('#scrub', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input')); }, k);
  const shown = await page.getAttribute('#pelvis', 'data-value');
  const text = await page.textContent('#pelvis');
  const rest = await restAnswer(base, key);
  if (rest.frames.length !== n) fail(`frames: the page has ${n}, the REST answer ${rest.frames.length}`);
  const want = rest.frames[k].hips[1];
  if (shown !== String(want) || text !== `${want.toFixed(3)} m`) {
    fail(`frame ${k}: the page shows pelvis height ${text} (${shown}), the REST answer has ${want}`);
  }
  log(`frame ${k} of ${n}: pelvis height ${text} shown = REST frames[${k}].hips[1] = ${want}`);
  const labels = JSON.parse(await page.getAttribute('#contacts', 'data-labels'));
  const names = ['base', 'spine', 'right_hand', 'left_hand', 'right_foot', 'left_foot'];
  const asked = names.map((e) => {
    const c = rest.frames[k].remapped_contacts?.find((x) => x.effector === e);
    if (!c) fail(`the REST answer's frame ${k} has no remapped_contacts for ${e}`);
    return c.label === 'null' ? null : c.label;
  });
  if (JSON.stringify(labels) !== JSON.stringify(asked)) {
    fail(`frame ${k}: the page shows contacts ${JSON.stringify(labels)}, the REST answer has ${JSON.stringify(asked)}`);
  }
  if (!asked.some((l) => l)) fail(`frame ${k}: the REST answer has no contact at all (expected the seated base)`);
  const depth = await page.getAttribute('#metrics', 'data-penetration');
  if (depth !== String(rest.frames[k].metrics.penetration)) {
    fail(`frame ${k}: the page shows penetration ${depth}, the REST answer has ${rest.frames[k].metrics.penetration}`);
  }
  log(`contacts at frame ${k}: ${await page.textContent('#contacts')} = REST remapped_contacts; ${await page.textContent('#metrics')}`);
  await checkRays(page, rest.frames[k], k);
  await page.screenshot({ path: `${out}/viewer.png` });

  for (const [format, head] of [['bvh', 'HIERARCHY'], ['json', '{'], ['glb', 'glTF']]) {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: WAIT_MS }), page.click(`.download[data-format="${format}"]`)]);
    const path = `${out}/${dl.suggestedFilename()}`;
    await dl.saveAs(path);
    const bytes = readFileSync(path);
    if (!bytes.subarray(0, head.length).toString('latin1').startsWith(head)) fail(`${format} download does not start with ${head}`);
    if (format === 'json' && JSON.parse(bytes).frames.length !== n) fail('JSON download: frame count');
    log(`download ${format}: ${dl.suggestedFilename()}, ${bytes.length} bytes`);
  }
  const real = problems.filter((p) => !/Failed to load resource: the server responded with a status of (400|401)/.test(p));
  if (real.length) fail(`in the page:\n${real.join('\n')}`);
  writeFileSync(`${out}/result.txt`, `frames ${n}\nframe ${k} pelvis ${want}\n`);
  log('ok');
} finally {
  await browser.close();
}

/// Frame `k`'s rays (`f`, the REST answer's frame) are drawn: the page's counts are the answer's,
/// and turning the toggle off changes the canvas (the spheres are unlit, so they stand out).
async function checkRays(page, f, k) {
  const rays = f.rays;
  if (!rays?.points?.length) fail(`the REST answer's frame ${k} has no rays`);
  const weighted = rays.iiw.filter((w) => w >= 0.02).length;
  const drawn = Number(await page.getAttribute('#ray-info', 'data-drawn'));
  const shownWeighted = Number(await page.getAttribute('#ray-info', 'data-weighted'));
  if (drawn !== rays.points.length || shownWeighted !== weighted) {
    fail(`frame ${k}: the page draws ${drawn} rays (${shownWeighted} weighted), the REST answer has ${rays.points.length} (${weighted})`);
  }
  if (!weighted) fail(`frame ${k}: no ray of the REST answer has an IIW of 0.02 or more (expected the seat's)`);
  const pixels = await page.evaluate(async () => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const grab = () => {
      const c = document.querySelector('#view canvas');
      const g = new OffscreenCanvas(c.width, c.height).getContext('2d');
      g.drawImage(c, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const box = document.getElementById('rays');
    await frame();
    const on = grab();
    box.click();
    await frame();
    const off = grab();
    box.click();
    await frame();
    let changed = 0;
    for (let i = 0; i < on.length; i += 4) {
      if (Math.abs(on[i] - off[i]) + Math.abs(on[i + 1] - off[i + 1]) + Math.abs(on[i + 2] - off[i + 2]) > 30) changed += 1;
    }
    return { changed, checked: box.checked };
  });
  if (!pixels.checked) fail('the rays toggle did not come back on');
  if (pixels.changed < 200) fail(`frame ${k}: turning the rays off changes only ${pixels.changed} pixels: the spheres are not drawn`);
  log(`rays at frame ${k}: ${await page.textContent('#ray-info')} = REST frames[${k}].rays; ${pixels.changed} pixels are the spheres`);
}

/// Waits for the page's error box and for the buttons to come back; its text.
async function waitError(page) {
  await page.waitForSelector('#error:not([hidden])', { timeout: WAIT_MS });
  await page.waitForSelector('#run-example:not([disabled])', { timeout: WAIT_MS });
  return page.textContent('#error');
}

/// The example's JSON answer, asked of the REST API here, as the page asks it (example 0).
async function restAnswer(url, apiKey) {
  const headers = { 'X-Api-Key': apiKey };
  const file = async (name) => Buffer.from(await (await fetch(`${url}/viewer/examples/${name}`)).arrayBuffer());
  const scene = async (name) => {
    const r = await fetch(`${url}/v1/scenes`, { method: 'POST', headers: { ...headers, 'Content-Type': 'model/gltf-binary' }, body: await file(name) });
    if (!r.ok) fail(`POST /v1/scenes ${name}: ${r.status} ${await r.text()}`);
    return (await r.json()).id;
  };
  const q = new URLSearchParams({
    source: await scene('chair-source.glb'), target: await scene('chair-target.glb'),
    method: 'faithful', foot_lock: 'true', bvh_unit: 'cm', bvh_up: 'y', annotate: 'true',
  });
  const r = await fetch(`${url}/v1/retarget?${q}`, {
    method: 'POST', headers: { ...headers, 'Content-Type': 'application/x-bvh', Accept: 'application/json' }, body: await file('chair-source.bvh'),
  });
  if (!r.ok) fail(`POST /v1/retarget: ${r.status} ${await r.text()}`);
  return r.json();
}
