// prtkit viewer: loads a bundle from the prtkit view server and relights it in real time.
//
// Data protocol (docs/view.md): GET /api/scene.json gives the bundle meta and an array table
// {name: {dtype, shape, url}}; each /api/array/<name> is the raw little-endian array.  The
// environments the server knows are listed in scene.json's "envs" ({name, url}); each is a
// Radiance .hdr or a PFM file, decoded and projected to SH here, exactly like a dropped file.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { SHRotation, shBasis, clampedCosineA } from './sh.js';
import { decodeEnvironmentImage, decodeHDR, ImageDecodeError } from './hdr.js';
import { projectEquirect, builtinSky } from './envproject.js';
import { projectClusters } from './cpca.js';
import { axisAngle, matMul } from './mat3.js';
import { backgroundVertex, backgroundFragment } from './shaders.js';
import { fetchOK } from './scenes/data.js';
import { loadBundle } from './scenes/loader.js';
import { TimeOfDay, timeOfDayUnavailable } from './timeofday/controller.js';
import { bindPanel, explainPanel, showPanel } from './timeofday/panel.js';
import { sunDirection } from './timeofday/solar.js';
import { shadowPlan } from './timeofday/sunlight.js';
import { preethamRadiance, skyImage, clearSkyIrradiance, sunSH } from './timeofday/sky.js';
import { loadProbes } from './probes/controller.js';

let MAX_DROP_BYTES = 256 * 1024 * 1024; // dropped files larger than this are refused
const TONE_MAPS = { linear: 0, reinhard: 1, aces: 2 };
const MODE_IDS = { cpca: 0, compressed: 1, raw: 1, direct: 1, unshadowed: 1, error: 2 };

const $ = (id) => document.getElementById(id);
const ui = {
  canvas: $('view'), info: $('info'), mode: $('mode'), exposure: $('exposure'), exposureValue: $('exposure-value'),
  tonemap: $('tonemap'), env: $('env'), file: $('file'), background: $('background'), reset: $('reset-light'),
  frame: $('frame-time'), perPixel: $('per-pixel'), directional: $('directional'), message: $('message'), drop: $('drop'), legend: $('legend'),
  terms: $('terms'), termsRow: $('terms-row'), termsMax: $('terms-max'), fileRow: $('file-row'),
};

const S = {
  scene: null, order: 0, n2: 0, light: null, envName: '', R: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  mode: 'cpca', exposureEV: 0, toneMap: 'aces', showBackground: true, errMax: 0.1,
  rot: null, cpca: null, raw: {}, lastProjectionMs: 0, frameMs: 0, frameEma: 0, lastFrameT: 0,
  tod: null, bounce: null, exposureBeforeTod: 0, probes: null,
};
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];
let renderer, camera, controls, mesh, meshMat, bgScene, bgMat, envTexture, arrow;
const lightScene = new THREE.Scene();

function showMessage(text, kind = 'error') {
  ui.message.textContent = text;
  ui.message.className = text ? kind : '';
}

// ---------------------------------------------------------------- lighting
function setBackgroundImage(img) {
  // Downsample by 2x2 boxes until it fits a texture (background only; SH uses the full image).
  let { width: W, height: H, data } = img;
  const max = Math.min(4096, renderer.capabilities.maxTextureSize);
  while (W > max || H > max) {
    const w2 = W >> 1, h2 = H >> 1, d2 = new Float32Array(w2 * h2 * 3);
    for (let r = 0; r < h2; r++) for (let c = 0; c < w2; c++) for (let k = 0; k < 3; k++) {
      d2[3 * (r * w2 + c) + k] = 0.25 * (data[3 * ((2 * r) * W + 2 * c) + k] + data[3 * ((2 * r) * W + 2 * c + 1) + k]
        + data[3 * ((2 * r + 1) * W + 2 * c) + k] + data[3 * ((2 * r + 1) * W + 2 * c + 1) + k]);
    }
    W = w2; H = h2; data = d2;
  }
  const rgba = new Float32Array(W * H * 4);
  for (let i = 0; i < W * H; i++) { rgba[4 * i] = data[3 * i]; rgba[4 * i + 1] = data[3 * i + 1]; rgba[4 * i + 2] = data[3 * i + 2]; rgba[4 * i + 3] = 1; }
  const tex = new THREE.DataTexture(rgba, W, H, THREE.RGBAFormat, THREE.FloatType);
  const linear = renderer.extensions.has('OES_texture_float_linear');
  tex.minFilter = tex.magFilter = linear ? THREE.LinearFilter : THREE.NearestFilter;
  tex.wrapS = THREE.RepeatWrapping;
  tex.wrapT = THREE.ClampToEdgeWrapping;
  tex.generateMipmaps = false;
  tex.flipY = false;
  tex.needsUpdate = true;
  if (envTexture) envTexture.dispose();
  envTexture = tex;
  bgMat.uniforms.uEnv.value = tex;
}

// Per frame (when the lighting changes): rotate l by D(R), upload it for the raw modes and
// project it onto every cluster's mean and basis (cpca.js) for the CPCA mode.
function updateLighting() {
  if (!S.light) return;
  const t0 = performance.now();
  const lr = S.rot.rotateLight(S.R, S.light);
  const u = meshMat.uniforms.uLight.value;
  for (let i = 0; i < 3 * S.n2; i++) u[i] = lr[i];
  if (S.texel) S.texel.dirty = true;   // texel bundles: the atlas pass reruns before the next frame
  if (S.probes) S.probes.relight(lr, todLocked() ? S.tod.state.sunSH : null);   // probes/: same lighting, + the sun's SH
  if (S.pixel) { S.pixel.R = S.R.slice(); S.pixel.request(); }   // cube-map bundles: the server forms E
  if (S.cpca) {
    projectClusters(S.cpca, lr, S.n2, S.glossy);
    S.cpca.tableTex.needsUpdate = true;
  }
  const R = S.R;
  bgMat.uniforms.uEnvRotT.value.set(R[0], R[3], R[6], R[1], R[4], R[7], R[2], R[5], R[8]);
  // Gizmo: the dominant direction of the band-1 (linear) part of the rotated lighting.
  if (S.n2 >= 4) {
    const lum = (i) => 0.2126 * lr[3 * i] + 0.7152 * lr[3 * i + 1] + 0.0722 * lr[3 * i + 2];
    const d = new THREE.Vector3(lum(3), lum(1), lum(2));
    if (d.lengthSq() > 0) arrow.setDirection(d.normalize());
  }
  S.lastProjectionMs = performance.now() - t0;
}

// ---------------------------------------------------------------- modes and settings
function setMode(mode) {
  const opt = [...ui.mode.options].find((o) => o.value === mode);
  if (opt && opt.disabled && (mode === 'error' || mode === 'raw') && S.cpca && !S.raw.transfer) {
    throw new Error(`mode '${mode}' needs the raw transfer, which this compressed bundle does not carry: compress it with --keep-raw`);
  }
  if (!opt || opt.disabled) throw new Error(`mode '${mode}' is not available for this bundle`);
  S.mode = mode;
  ui.mode.value = mode;
  const u = meshMat.uniforms;
  u.uMode.value = MODE_IDS[mode];
  if (S.pixel) {
    S.pixel.route = mode === 'raw' ? 'raw' : 'compressed';
    ui.termsRow.hidden = !(S.pixel.spec.light_terms && S.pixel.route === 'compressed');
    S.pixel.request();
    return;
  }
  const rawKey = mode === 'error' ? 'transfer' : mode === 'raw' ? 'transfer' : mode;
  const raw = S.raw[rawKey];
  if (raw) { u.uRaw.value = raw.tex; u.uC.value = raw.C; }
  if (S.texel) S.texel.dirty = true;
  ui.legend.hidden = mode !== 'error';
}

function setExposure(ev) {
  S.exposureEV = ev;
  ui.exposure.value = ev;
  ui.exposureValue.textContent = `${ev >= 0 ? '+' : ''}${Number(ev).toFixed(1)} EV`;
  meshMat.uniforms.uExposure.value = Math.pow(2, ev);
  bgMat.uniforms.uExposure.value = Math.pow(2, ev);
}

// Automatic exposure, metered as prtkit render / turntable / compare meter it: the EV that brings
// the median luminance of the object's pixels to mid-grey (0.18), rounded to 1/100 stop.  A frame
// is drawn without background, tone map 'linear', at a trial EV and read back; the covered pixels'
// sRGB values decode to linear radiance times 2^EV.  The median is exact as long as it is neither
// clipped at 1 nor lost in the 8-bit quantisation, so the trial is re-centred on each estimate
// until it moves less than 1/100 stop (two or three frames).  Black pixels (the cleared
// background, fully shadowed surface) are not metered, as the CPU side ignores zero luminance.
function meterExposure() {
  const keep = { ev: S.exposureEV, tm: S.toneMap, bg: S.showBackground };
  const gl = renderer.getContext();
  const dec = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4); };
  const lut = Float64Array.from({ length: 256 }, (_, i) => dec(i));
  let ev = 0, metered = 0;
  try {
    S.showBackground = false;
    setToneMap('linear');
    for (let pass = 0; pass < 6; pass++) {
      setExposure(ev);
      renderFrame();
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, px = new Uint8Array(4 * w * h);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const y = [];
      for (let i = 0; i < w * h; i++) {
        const r = px[4 * i], g = px[4 * i + 1], b = px[4 * i + 2];
        if (r || g || b) y.push(0.2126 * lut[r] + 0.7152 * lut[g] + 0.0722 * lut[b]);
      }
      if (!y.length) break;
      y.sort((a, b) => a - b);
      const n = y.length, med = n % 2 ? y[(n - 1) / 2] : 0.5 * (y[n / 2 - 1] + y[n / 2]);
      const next = Math.max(-64, Math.min(64, ev + Math.log2(0.18 / med)));
      metered = Math.round(next * 100) / 100;
      if (Math.abs(next - ev) < 0.01) break;
      ev = next;
    }
  } finally {
    S.showBackground = keep.bg;
    setToneMap(keep.tm);
    setExposure(keep.ev);
  }
  return metered;
}

function setToneMap(name) {
  if (!(name in TONE_MAPS)) throw new Error(`unknown tone map '${name}'`);
  S.toneMap = name;
  ui.tonemap.value = name;
  meshMat.uniforms.uToneMap.value = TONE_MAPS[name];
  bgMat.uniforms.uToneMap.value = TONE_MAPS[name];
}

// ---------------------------------------------------------------- HDR files
// Decoding and projection run in a module worker (worker.js); the main thread falls back to doing
// it itself where module workers are unavailable.
let worker = null, workerSeq = 0;
const workerJobs = new Map();
function decodeAndProject(bytes) {
  if (worker === null) {
    try {
      worker = new Worker('/static/worker.js', { type: 'module' });
      worker.onmessage = (e) => { const job = workerJobs.get(e.data.id); workerJobs.delete(e.data.id); job(e.data); };
      worker.onerror = () => { worker = false; for (const job of workerJobs.values()) job(null); workerJobs.clear(); };
    } catch (e) { worker = false; }
  }
  const local = () => {
    try {
      const img = decodeEnvironmentImage(new Uint8Array(bytes));
      return { ok: true, img, coeffs: projectEquirect(img, S.order) };
    } catch (e) { return { ok: false, message: e.message, decodeError: e instanceof ImageDecodeError }; }
  };
  if (!worker) return Promise.resolve(local());
  const copy = bytes.slice(0);  // keep ours in case the worker fails and we must redo it here
  return new Promise((resolve) => {
    const id = ++workerSeq;
    workerJobs.set(id, (r) => {
      if (r === null) { resolve(local()); return; }
      resolve(r.ok ? { ok: true, img: { width: r.width, height: r.height, data: r.data }, coeffs: r.coeffs } : r);
    });
    worker.postMessage({ id, bytes: copy, order: S.order }, [copy]);
  });
}

function applyEnvironment(img, coeffs, name) {
  S.light = coeffs;
  S.envName = name;
  setBackgroundImage(img);
  updateLighting();
}

async function loadDroppedFile(file) {
  if (S.pixel) {
    showMessage(`'${file.name}' cannot light this ${S.scene.meta.basis} bundle from the page: the server projects its environments onto the cube texels each frame. Restart with prtkit view BUNDLE --env ${file.name}. The previous lighting is kept.`);
    return false;
  }
  if (file.size > MAX_DROP_BYTES) {
    showMessage(`'${file.name}' is ${(file.size / 1048576).toFixed(0)} MiB, larger than the ${MAX_DROP_BYTES / 1048576} MiB limit; the previous lighting is kept.`);
    return false;
  }
  showMessage(`Reading '${file.name}'…`, 'info');
  const r = await decodeAndProject(await file.arrayBuffer());
  if (!r.ok) {
    const why = r.decodeError ? r.message : `unexpected error (${r.message})`;
    showMessage(`Could not read '${file.name}': ${why}. The previous lighting is kept.`);
    console.warn('prtkit: dropped file rejected:', why);
    return false;
  }
  if (S.tod && S.tod.active) { S.tod.setActive(false); showPanel(S.tod); }   // the file is the lighting now
  applyEnvironment(r.img, r.coeffs, file.name);
  showMessage(`Lighting: ${file.name} (${r.img.width}x${r.img.height}), projected to ${S.n2} SH coefficients.`, 'info');
  return true;
}

async function loadServerEnv(index) {
  const env = S.scene.envs[index];
  if (!env) {
    const img = builtinSky();
    applyEnvironment(img, projectEquirect(img, S.order), 'built-in sky');
    return;
  }
  const r = await decodeAndProject(await (await fetchOK(env.url)).arrayBuffer());
  if (r.ok) {
    if (S.pixel) S.pixel.setEnvironment(index, r.img);   // the same image (the server's copy, or the page's worker's)
    applyEnvironment(r.img, r.coeffs, env.name);
    if (S.pixel) await S.pixel.settled();
  } else showMessage(`Could not read environment '${env.name}': ${r.message}. The previous lighting is kept.`);
}

// ---------------------------------------------------------------- scene setup
// Same framing as prtkit.render.default_camera: a three-quarter view (35 degrees of azimuth from
// +Z toward +X, 20 degrees of elevation) at the distance where the bounding sphere enlarged by 10 %
// fits the narrower field of view; +Y up, vertical fov 40 degrees.
function frameCamera(center, radius) {
  const fov = 40, aspect = Math.max(1e-3, ui.canvas.clientWidth / Math.max(1, ui.canvas.clientHeight));
  const halfV = THREE.MathUtils.degToRad(fov / 2), halfH = Math.atan(Math.tan(halfV) * aspect);
  const dist = 1.1 * radius / Math.sin(Math.min(halfV, halfH));
  const az = THREE.MathUtils.degToRad(35), el = THREE.MathUtils.degToRad(20);
  camera.fov = fov;
  camera.up.set(0, 1, 0);
  camera.position.set(center.x + dist * Math.sin(az) * Math.cos(el), center.y + dist * Math.sin(el),
    center.z + dist * Math.cos(az) * Math.cos(el));
  camera.near = Math.max((dist - radius) * 0.5, dist * 1e-3); camera.far = dist + 2 * radius;
  controls.target.copy(center);
  camera.lookAt(center);
  camera.updateProjectionMatrix();
  controls.update();
}

// The bundle kinds (scenes/registry.js) load the scene; the page places it and shows its modes.
async function loadScene() {
  const scene = await (await fetchOK('/api/scene.json')).json();
  S.scene = scene;
  const host = {
    message: showMessage,
    redraw: () => { if (mesh) renderFrame(); },
    frameFailed: (msg) => showMessage(`This frame could not be relit (${S.pixel && S.pixel.engine() === 'page' ? 'in the page' : 'by the server'}): ${msg}. The previous frame is kept.`),
  };
  const loaded = await loadBundle(scene, renderer, host, { errMax: S.errMax });
  Object.assign(S, loaded.state);
  meshMat = loaded.material;
  S.materials = loaded.materials;
  showModes(loaded);
  addMesh(loaded.geom);
  setupTimeOfDay(scene, loaded.geom);
  loaded.geom.computeBoundingBox();
  S.probes = await loadProbes(scene, { renderer, lightScene, box: loaded.geom.boundingBox,
    shared: { uExposure: meshMat.uniforms.uExposure, uToneMap: meshMat.uniforms.uToneMap } });
  ui.perPixel.parentElement.hidden = !S.glossy;
  ui.perPixel.disabled = !S.perPixelPossible;
  ui.perPixel.checked = S.perPixelPossible;
  ui.directional.parentElement.hidden = !S.directionalPossible;
  ui.directional.checked = false;
  ui.info.textContent = loaded.info;
  ui.env.innerHTML = '';
  scene.envs.forEach((e, i) => ui.env.add(new Option(e.name, String(i))));
  if (!S.pixel) ui.env.add(new Option('built-in sky', 'builtin'));   // the page-made sky has no server image
  if (!scene.envs.length) ui.env.value = 'builtin';
  const avail = loaded.avail;
  setMode(avail.cpca ? 'cpca' : avail.compressed ? 'compressed' : avail.raw ? 'raw' : 'unshadowed');
  setExposure(0);
  setToneMap(scene.tone_map || 'aces');
  await loadServerEnv(scene.envs.length ? 0 : -1);
  // The initial exposure meters the object under the first lighting (the slider overrides it).
  S.autoExposureEV = meterExposure();
  setExposure(S.autoExposureEV);
  console.info(`prtkit viewer: automatic exposure ${S.autoExposureEV >= 0 ? '+' : ''}${S.autoExposureEV.toFixed(2)} EV (object's median luminance to mid-grey)`);
}

// The mode menu: what the bundle offers, labelled by what its transfer contains.
function showModes({ avail, labels, hiddenModes }) {
  for (const o of ui.mode.options) {
    o.disabled = !avail[o.value]; o.textContent = labels[o.value] || o.textContent;
    o.hidden = hiddenModes.includes(o.value);
  }
  const pb = S.pixel && S.pixel.spec;
  ui.termsRow.hidden = true;
  ui.fileRow.hidden = !!pb;
  if (pb && pb.light_terms) {
    ui.terms.max = String(pb.lights);
    ui.terms.placeholder = 'all';
    ui.termsMax.textContent = `of ${pb.lights.toLocaleString()} (empty: all)`;
  }
}

// ---------------------------------------------------------------- time of day
// Sun-split bundles (timeofday/controller.js): the page's Preetham sky and sun replace the
// environment while the panel's switch is on; the lighting then stays in the world frame.
function setupTimeOfDay(scene, geom) {
  const why = timeOfDayUnavailable(scene);
  S.tod = null;
  if (why || !S.bounce) { explainPanel(why || 'this bundle kind takes no runtime sun'); return; }
  geom.computeBoundingBox();
  S.tod = new TimeOfDay({ renderer, scene: lightScene, mesh, box: geom.boundingBox, uniforms: meshMat.uniforms,
    order: S.order, bounce: S.bounce, applyEnvironment });
  bindPanel(S.tod, {
    onToggle: (on) => { setTimeOfDay(on).catch((e) => showMessage(e.message)); },
    onError: (text) => showMessage(`${text}; the previous time of day is kept.`),
    redraw: () => renderFrame(),
  });
}

/** Time of day on (sky and sun from the panel, exposure metered) or off (the picked environment back). */
async function setTimeOfDay(on) {
  if (!S.tod) throw new Error(`time of day is not available: ${timeOfDayUnavailable(S.scene) || 'no bounce table'}`);
  if (!!on === S.tod.active) return;
  if (on) {
    S.exposureBeforeTod = S.exposureEV;
    S.R = IDENTITY.slice();
    S.tod.setActive(true);
    setExposure(meterExposure());
  } else {
    S.tod.setActive(false);
    await loadServerEnv(ui.env.value === 'builtin' || ui.env.value === '' ? -1 : parseInt(ui.env.value, 10));
    setExposure(S.exposureBeforeTod);
  }
  showPanel(S.tod);
  renderFrame();
}

function todLocked() {
  return !!(S.tod && S.tod.active);
}

function addMesh(geom) {
  mesh = new THREE.Mesh(geom, S.materials);
  mesh.frustumCulled = false;
  lightScene.add(mesh);
  const bs = geom.boundingSphere;
  arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), bs.center, bs.radius * 1.4, 0xffcc33, bs.radius * 0.2, bs.radius * 0.08);
  arrow.visible = false;
  lightScene.add(arrow);
  frameCamera(bs.center, bs.radius);
}

function renderFrame() {
  const t0 = performance.now();
  camera.updateMatrixWorld();
  const inv = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).invert();
  bgMat.uniforms.uInvViewProj.value.copy(inv);
  bgMat.uniforms.uCamPos.value.copy(camera.position);
  meshMat.uniforms.uCamPos.value.copy(camera.position);
  renderer.autoClear = false;
  if (S.texel && !S.pixel && S.mode !== 'cpca' && !S.texel.exitUnavailable) S.texel.update(renderer);
  renderer.setClearColor(0x000000, 1);
  renderer.clear();
  if (S.tod) S.tod.prepare(camera);   // cascaded shadows follow the camera
  if (S.showBackground && S.mode !== 'error') renderer.render(bgScene, camera);
  renderer.render(lightScene, camera);
  S.frameMs = performance.now() - t0;
}

function resize() {
  const w = ui.canvas.clientWidth, h = ui.canvas.clientHeight;
  if (renderer.domElement.width !== w || renderer.domElement.height !== h) {
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
}

// GPU time of a frame where the browser exposes EXT_disjoint_timer_query_webgl2: one query in
// flight at a time, read back a few frames later (never stalls the pipeline).
const gpuTimer = { ext: null, query: null, ms: NaN };
function timedRender() {
  const gl = renderer.getContext();
  if (gpuTimer.ext === null) gpuTimer.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') || false;
  const ext = gpuTimer.ext;
  if (!ext) { renderFrame(); return; }
  if (gpuTimer.query) {
    const q = gpuTimer.query;
    if (gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) {
      if (!gl.getParameter(ext.GPU_DISJOINT_EXT)) gpuTimer.ms = gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6;
      gl.deleteQuery(q);
      gpuTimer.query = null;
    }
  }
  if (gpuTimer.query) { renderFrame(); return; }
  gpuTimer.query = gl.createQuery();
  gl.beginQuery(ext.TIME_ELAPSED_EXT, gpuTimer.query);
  renderFrame();
  gl.endQuery(ext.TIME_ELAPSED_EXT);
}

function animate(t) {
  resize();
  controls.update();
  timedRender();
  if (S.lastFrameT) {
    const dt = t - S.lastFrameT;
    S.frameEma = S.frameEma ? 0.9 * S.frameEma + 0.1 * dt : dt;
    if (S.tod && S.tod.tick(dt)) showPanel(S.tod);   // playback: the clock moves, the sun and sky follow
  }
  S.lastFrameT = t;
  if (Math.floor(t / 250) !== Math.floor((t - (S.frameEma || 0)) / 250)) {
    ui.frame.textContent = `frame ${S.frameEma.toFixed(1)} ms (${(1000 / S.frameEma).toFixed(0)} fps) · ` +
      `GPU ${Number.isNaN(gpuTimer.ms) ? 'n/a' : `${gpuTimer.ms.toFixed(2)} ms`} · ` +
      `CPU submit ${S.frameMs.toFixed(2)} ms · ` + (S.pixel
        ? `${S.pixel.engineUsed === 'page' ? 'in-page' : 'server'} frame ${S.pixel.roundTripMs.toFixed(1)} ms round trip (compute ${S.pixel.computeMs.toFixed(1)} ms)`
        : `light projection ${S.lastProjectionMs.toFixed(2)} ms`) + (S.probes ? ` · ${S.probes.costText()}` : '');
  }
}

// ---------------------------------------------------------------- interaction
function installInteraction() {
  // Shift-drag (or right-drag with Alt) rotates the lighting: horizontal motion about world +Y,
  // vertical motion about the camera's right axis.  The background turns with it.
  let drag = null;
  const host = ui.canvas.parentElement;
  host.addEventListener('pointerdown', (e) => {
    if (!e.shiftKey || e.target !== ui.canvas) return;
    e.stopPropagation(); e.preventDefault();
    if (todLocked()) { showMessage('The time of day places the sun and sky in the world: turn it off to rotate the lighting.', 'info'); return; }
    drag = { x: e.clientX, y: e.clientY, id: e.pointerId };
    if (S.pixel) S.pixel.draft = true;   // cube-map bundles: coarse frames while dragging
    controls.enabled = false;
    arrow.visible = true;
    ui.canvas.setPointerCapture(e.pointerId);
  }, { capture: true });
  host.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    e.stopPropagation();
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const k = 2 * Math.PI / Math.max(300, ui.canvas.clientWidth);
    let R = matMul(axisAngle([0, 1, 0], dx * k), S.R);
    R = matMul(axisAngle([right.x, right.y, right.z], dy * k), R);
    S.R = R;
    updateLighting();
  }, { capture: true });
  const end = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null; controls.enabled = true; arrow.visible = false;
    if (S.pixel) { S.pixel.draft = false; S.pixel.request(); }   // the exact frame at rest
  };
  host.addEventListener('pointerup', end, { capture: true });
  host.addEventListener('pointercancel', end, { capture: true });

  if (S.probes) S.probes.installDrag(ui.canvas, camera, controls, () => {});   // drag objects (no modifier)
  ui.mode.addEventListener('change', () => setMode(ui.mode.value));
  ui.exposure.addEventListener('input', () => setExposure(parseFloat(ui.exposure.value)));
  ui.tonemap.addEventListener('change', () => setToneMap(ui.tonemap.value));
  ui.background.addEventListener('change', () => { S.showBackground = ui.background.checked; });
  ui.perPixel.addEventListener('change', () => { meshMat.uniforms.uPerPixel.value = ui.perPixel.checked; });
  ui.directional.addEventListener('change', () => { meshMat.uniforms.uDirectional.value = ui.directional.checked; });
  ui.terms.addEventListener('change', () => {
    if (!S.pixel) return;
    const v = ui.terms.value.trim(), n = parseInt(v, 10);
    S.pixel.terms = v === '' || !(n >= 1) ? null : Math.min(n, S.pixel.spec.lights);
    if (S.pixel.terms !== null) ui.terms.value = String(S.pixel.terms);
    S.pixel.request();
  });
  ui.reset.addEventListener('click', () => { S.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]; updateLighting(); });
  ui.env.addEventListener('change', () => {
    if (todLocked()) { setTimeOfDay(false).catch((e) => showMessage(e.message)); return; }   // loads the picked one
    loadServerEnv(ui.env.value === 'builtin' ? -1 : parseInt(ui.env.value, 10));
  });
  ui.file.addEventListener('change', () => { if (ui.file.files[0]) loadDroppedFile(ui.file.files[0]); ui.file.value = ''; });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.key === 'l' || e.key === 'L') { S.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]; updateLighting(); }
    if (e.key === 'h' || e.key === 'H') { const p = $('panel'); p.hidden = !p.hidden; }
  });

  // Drag and drop anywhere on the page.
  let depth = 0;
  window.addEventListener('dragenter', (e) => { e.preventDefault(); depth++; ui.drop.hidden = false; });
  window.addEventListener('dragleave', () => { if (--depth <= 0) { depth = 0; ui.drop.hidden = true; } });
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => {
    e.preventDefault(); depth = 0; ui.drop.hidden = true;
    const f = e.dataTransfer && e.dataTransfer.files[0];
    if (f) window.prtkit.lastDrop = loadDroppedFile(f);
  });
}

// ---------------------------------------------------------------- test and scripting hook
function installHook() {
  window.prtkit = {
    ready: false,
    error: null,
    lastDrop: null,
    setLightRotation(R) {
      if (R.length !== 9) throw new Error('R must be a row-major 3x3 (9 numbers)');
      if (todLocked()) throw new Error('the time of day places the sun and sky in the world: turn it off to rotate the lighting');
      S.R = Array.from(R, Number); updateLighting(); renderFrame();
    },
    lightRotation: () => S.R.slice(),
    setExposure(ev) { setExposure(ev); renderFrame(); },
    exposure: () => S.exposureEV,
    autoExposure: () => S.autoExposureEV,
    meterExposure: () => meterExposure(),
    setToneMap(name) { setToneMap(name); renderFrame(); },
    setMode(m) { setMode(m); renderFrame(); },
    modes: () => [...ui.mode.options].filter((o) => !o.disabled).map((o) => o.value),
    setGlossyPerPixel(on) {
      if (on && !S.perPixelPossible) throw new Error('per-pixel glossy needs more varyings than this GPU has (or a glossy bundle)');
      meshMat.uniforms.uPerPixel.value = !!on; ui.perPixel.checked = !!on; renderFrame();
    },
    setDirectional(on) {
      if (on && !S.directionalPossible) throw new Error('the directional option needs a glossy SH texel bundle of a normal-mapped scene (prtkit view BUNDLE --mesh SCENE)');
      if (S.directionalPossible) meshMat.uniforms.uDirectional.value = !!on;
      ui.directional.checked = !!on; renderFrame();
    },
    directionalPossible: () => !!S.directionalPossible,
    setBackground(on) { S.showBackground = !!on; ui.background.checked = !!on; renderFrame(); },
    setLightCoeffs(c) { if (c.length !== 3 * S.n2) throw new Error(`need ${3 * S.n2} numbers`); S.light = Float64Array.from(c); updateLighting(); renderFrame(); },
    lightCoeffs: () => Array.from(S.light),
    rotatedLightCoeffs: () => Array.from(S.rot.rotateLight(S.R, S.light)),
    setCamera({ position, target, up = [0, 1, 0], fov = 40, near, far }) {
      camera.up.set(...up); camera.position.set(...position); controls.target.set(...target);
      camera.fov = fov; if (near) camera.near = near; if (far) camera.far = far;
      camera.lookAt(...target); camera.updateProjectionMatrix(); camera.updateMatrixWorld(); renderFrame();
    },
    renderNow: () => renderFrame(),
    // Cube-map bundles (pixelbasis.js): wait for the frame of the current state (page or server); state.
    settled: () => (S.pixel ? S.pixel.settled() : Promise.resolve()),
    setLightTerms(t) {
      if (!S.pixel || !S.pixel.spec.light_terms) throw new Error('light terms apply to wavelet cube-map bundles only');
      S.pixel.terms = t === null ? null : Number(t); ui.terms.value = t === null ? '' : String(t); S.pixel.request();
    },
    // Cube-map bundles: force where frames are computed ('page' | 'server' | null: scene.json's choice).
    setPixelEngine(e) { if (S.pixel) { S.pixel.forced = e; S.pixel.request(); } },
    // The page worker's frame E (rows x 3) and lighting l (6 N^2 x 3) of the current environment
    // turned by R (tests compare them with Bundle.exit_radiance).
    async pagePixelFrame(R, terms = null, draft = false) {
      const r = await S.pixel.page.frame(S.pixel.env, R, terms, draft);
      return { E: Array.from(r.E), projectMs: r.projectMs, productMs: r.productMs };
    },
    pagePixelLighting: async (R) => Array.from((await S.pixel.page.lighting(S.pixel.env, R)).l),
    pixelBasis: () => (S.pixel ? { route: S.pixel.route, engine: S.pixel.engine(), engineUsed: S.pixel.engineUsed, terms: S.pixel.terms, env: S.pixel.env, frames: S.pixel.frames,
      requests: S.pixel.requests, log: S.pixel.log.slice(), draft: S.pixel.draft, roundTripMs: S.pixel.roundTripMs, computeMs: S.pixel.computeMs, error: S.pixel.lastError,
      url: S.pixel.url() } : null),
    // Texel bundles: the dilated texel -> row map (row-major, -1 none), for parity tests.
    texelIndexMap: () => (S.texel ? Array.from(S.texel.imap) : null),
    cameraPosition: () => camera.position.toArray(),
    decoder: () => (worker ? 'worker' : worker === false ? 'main thread' : 'not started'),
    frameStats: () => ({ frameMs: S.frameEma, gpuMs: gpuTimer.ms, submitMs: S.frameMs, projectionMs: S.lastProjectionMs,
      text: ui.frame.textContent }),
    projectHDR(bytes, order) { return Array.from(projectEquirect(decodeHDR(Uint8Array.from(bytes)), order)); },
    // Classify a decode attempt (fuzz tests): 'ok', 'rejected: <message>' or 'crash: <error>'.
    tryDecode(bytes) {
      try { decodeEnvironmentImage(bytes instanceof Uint8Array ? bytes : Uint8Array.from(bytes)); return 'ok'; } catch (e) {
        return e instanceof ImageDecodeError ? `rejected: ${e.message}` : `crash: ${e}`;
      }
    },
    decodeHDR(bytes) { const im = decodeHDR(Uint8Array.from(bytes)); return { width: im.width, height: im.height, data: Array.from(im.data) }; },
    shBasis: (order, dirs) => Array.from(shBasis(order, dirs)),
    shRotation: (order, R) => Array.from(new SHRotation(order).matrix(R)),
    clampedCosineA: (order) => Array.from(clampedCosineA(order)),
    message: () => ui.message.textContent,
    setMaxDropBytes(n) { MAX_DROP_BYTES = n; },
    maxDropBytes: () => MAX_DROP_BYTES,
    envName: () => S.envName,
    ...timeOfDayHooks(),
    benchmark(frames = 30) {
      // Synchronous frames: each ends with a 1-pixel readback so the GPU work is included.
      const gl = renderer.getContext(), px = new Uint8Array(4);
      renderFrame(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      let proj = 0;
      const t0 = performance.now();
      for (let i = 0; i < frames; i++) {
        S.R = matMul(axisAngle([0, 1, 0], 0.01), S.R);
        updateLighting(); proj += S.lastProjectionMs;
        renderFrame(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      }
      const ms = (performance.now() - t0) / frames;
      // Projection alone, many times (sub-millisecond per call).
      const t1 = performance.now(); let n = 0;
      while (performance.now() - t1 < 200) { updateLighting(); n++; }
      return { frameMs: ms, projectionMs: (performance.now() - t1) / n, projectionInFrameMs: proj / frames };
    },
  };
}

// Time of day: the page's state and its formulas (tests/test_view_timeofday_browser.py).
function timeOfDayHooks() {
  return {
    timeOfDay: () => (S.tod ? { available: true, ...S.tod.describe() } : { available: false, reason: timeOfDayUnavailable(S.scene) }),
    async setTimeOfDay({ on, ...settings } = {}) {
      if (!S.tod) throw new Error(`time of day is not available: ${timeOfDayUnavailable(S.scene)}`);
      S.tod.set(settings);
      if (on !== undefined) await setTimeOfDay(on);
      showPanel(S.tod);
      renderFrame();
      return S.tod.describe();
    },
    setSunCascades(mode) { if (!S.tod) throw new Error('time of day is not available'); S.tod.setCascades(mode); showPanel(S.tod); renderFrame(); return S.tod.describe().shadow; },
    sunShadowPlan: (min, max, mode = 'auto') => shadowPlan(new THREE.Box3(new THREE.Vector3(...min), new THREE.Vector3(...max)), mode),
    playTimeOfDay(on = true) { if (!S.tod || !S.tod.active) throw new Error('turn the time of day on first'); S.tod.playing = !!on; showPanel(S.tod); },
    sunDirectionAt: (lat, lon, utcMs, refraction = true) => sunDirection(lat, lon, utcMs, { refraction }),
    preethamRadiance: (dirs, sun, turbidity = 3) => Array.from(preethamRadiance(dirs, sun, turbidity)),
    skyImage(sun, E, turbidity = 3, groundAlbedo = 0.3, height = 64) {
      const im = skyImage(sun, E, { turbidity, groundAlbedo, height });
      return { width: im.width, height: im.height, data: Array.from(im.data) };
    },
    projectSky: (sun, E, order, turbidity = 3, groundAlbedo = 0.3, height = 64) =>
      Array.from(projectEquirect(skyImage(sun, E, { turbidity, groundAlbedo, height }), order)),
    clearSkyIrradiance: (dir) => clearSkyIrradiance(dir),
    sunSH: (order, dir, E, diameter = 0.53) => Array.from(sunSH(order, dir, E, diameter)),
  };
}

async function main() {
  installHook();
  if (!document.createElement('canvas').getContext('webgl2')) {
    throw new Error('this browser has no WebGL2 (enable hardware acceleration, or use a current Chrome, Firefox or Safari)');
  }
  renderer = new THREE.WebGLRenderer({ canvas: ui.canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.toneMapping = THREE.NoToneMapping;
  camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  controls = new OrbitControls(camera, ui.canvas);
  controls.enableDamping = false;
  bgMat = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3, vertexShader: backgroundVertex, fragmentShader: backgroundFragment,
    uniforms: { uEnv: { value: null }, uEnvRotT: { value: new THREE.Matrix3() }, uExposure: { value: 1 }, uToneMap: { value: 2 },
      uInvViewProj: { value: new THREE.Matrix4() }, uCamPos: { value: new THREE.Vector3() } },
    depthTest: false, depthWrite: false,
  });
  const tri = new THREE.BufferGeometry();
  tri.setAttribute('position', new THREE.BufferAttribute(new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), 3));
  const bg = new THREE.Mesh(tri, bgMat);
  bg.frustumCulled = false;
  bgScene = new THREE.Scene();
  bgScene.add(bg);
  resize();
  await loadScene();
  window.prtkit.probes = S.probes ? S.probes.hooks() : null;
  installInteraction();
  renderFrame();
  renderer.setAnimationLoop(animate);
  window.prtkit.ready = true;
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  showMessage(`The viewer could not start: ${e.message}`);
  if (window.prtkit) window.prtkit.error = String(e.message || e);
  console.error(e);
});
