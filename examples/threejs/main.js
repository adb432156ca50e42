// Minimal page: load a `prtkit export` .glb with three.js's GLTFLoader and relight it with PRT.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { SHRotator, createPrtMaterial, createPrtTable, lightFromJson, loadPrtData, updateTable } from './prt.js';

const q = new URLSearchParams(location.search);
const W = +(q.get('w') || innerWidth), H = +(q.get('h') || innerHeight);
const state = (window.prtExample = { ready: false, error: null });

// The camera: cam=... from the query, else prtkit.render.default_camera's view of the mesh.
function setupCamera(renderer, mesh) {
  // Bounding sphere as prtkit.render.bounding_sphere: box centre, largest vertex distance.
  const pos = mesh.geometry.getAttribute('position');
  const center = new THREE.Box3().setFromBufferAttribute(pos).getCenter(new THREE.Vector3());
  let radius = 1e-9;
  for (let i = 0, v = new THREE.Vector3(); i < pos.count; i++) radius = Math.max(radius, v.fromBufferAttribute(pos, i).distanceTo(center));
  let camera;
  if (q.get('cam')) {
    // cam=px,py,pz,tx,ty,tz,fov,near,far: position, target, vertical fov (deg), clip planes
    // (the same look-at camera as prtkit.render.Camera).
    const c = q.get('cam').split(',').map(Number);
    camera = new THREE.PerspectiveCamera(c[6], W / H, c[7], c[8]);
    camera.position.set(c[0], c[1], c[2]);
    center.set(c[3], c[4], c[5]);
  } else {
    // prtkit.render.default_camera: three-quarter view (azimuth 35 deg from +Z toward +X,
    // elevation 20 deg), fov 40 deg, the sphere x 1.1 fitting the narrower field of view.
    const fov = 40, halfV = THREE.MathUtils.degToRad(fov) / 2, halfH = Math.atan(Math.tan(halfV) * W / H);
    const dist = 1.1 * radius / Math.sin(Math.min(halfV, halfH));
    const az = THREE.MathUtils.degToRad(35), el = THREE.MathUtils.degToRad(20);
    camera = new THREE.PerspectiveCamera(fov, W / H, Math.max((dist - radius) * 0.5, dist * 1e-3), dist + 2 * radius);
    camera.position.set(Math.sin(az) * Math.cos(el), Math.sin(el), Math.cos(az) * Math.cos(el)).multiplyScalar(dist).add(center);
  }
  // OrbitControls' constructor already orients the camera toward its (origin) target: set the
  // target first and let update() do the look-at, or the first frame looks at the origin.
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.update();
  camera.lookAt(center);
  camera.updateMatrixWorld();

  return { camera, controls };
}

async function main() {
  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(W, H);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;   // the shader writes sRGB itself
  document.body.appendChild(renderer.domElement);

  const gltf = await new GLTFLoader().loadAsync(q.get('model') || 'scene.glb');
  // One three.js mesh per glTF primitive (one per material), all carrying the PRT block.
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh && o.geometry.userData.prtkit) meshes.push(o); });
  if (!meshes.length) throw new Error('the file has no mesh with an extras.prtkit block');
  const mesh = meshes[0];
  // Cube-map and time-of-day exports load their modules only when needed (dynamic import), so an
  // SH page needs nothing beyond main.js and prt.js.
  const block = mesh.geometry.userData.prtkit;
  if (block && block.version === 2 && block.basis === 'cubemap') { await cubeMapPage(renderer, gltf, meshes); return; }
  if (block && block.kind === 'glossy') { await (await import('./glossy.js')).glossyPage(renderer, gltf, meshes, { q, state, setupCamera }); return; }
  if (mesh.geometry.userData.prtkit && mesh.geometry.userData.prtkit.time_of_day && q.get('tod') !== 'off') {
    await daylightPage(renderer, gltf, meshes);
    return;
  }
  const light = await (await fetch(q.get('light') || 'light.json')).json();
  const prt = await loadPrtData(gltf, mesh);
  const table = createPrtTable(prt);
  const gltfMaterials = meshes.map((m) => m.material);
  const materials = meshes.map((m) => createPrtMaterial(m, prt, { exposure: +(q.get('exposure') || 1), table }));
  const material = materials[0];
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  // material=probe: three.js's own unshadowed LightProbe on a Lambertian material instead of PRT,
  // fed with the same (rotated, order-3-truncated) coefficients: what PRT adds is the shadowing.
  const probeMode = q.get('material') === 'probe';
  let probe = null;
  if (probeMode) {
    const exposure = +(q.get('exposure') || 1);
    meshes.forEach((m, i) => {
      const g = gltfMaterials[i];
      m.material = new THREE.MeshLambertMaterial({ color: g.color, map: g.map, vertexColors: !!g.vertexColors, side: g.side });
    });
    probe = new THREE.LightProbe(new THREE.SphericalHarmonics3(), exposure);
    scene.add(probe);
    renderer.outputColorSpace = THREE.SRGBColorSpace;        // built-in materials encode sRGB
    renderer.toneMapping = THREE.NoToneMapping;
  } else {
    meshes.forEach((m, i) => { m.material = materials[i]; });
  }
  const { camera, controls } = setupCamera(renderer, mesh);
  const order = prt.info.order, l = lightFromJson(light, order), rot = new SHRotator(order);
  let yaw = +(q.get('yaw') || 0);
  const spin = +(q.get('spin') || 0), R = new THREE.Matrix3(), M = new THREE.Matrix4();
  const info = document.getElementById('info');
  info.textContent = `V=${mesh.geometry.getAttribute('position').count} K=${prt.info.clusters} ` +
    `P=${prt.info.components} order=${order} (${prt.info.weights_encoding} weights), ${meshes.length} material${meshes.length > 1 ? 's' : ''}`;

  function frame(dt) {
    yaw += spin * dt;
    R.setFromMatrix4(M.makeRotationY(yaw));      // world rotation of the environment about +Y
    const lr = rot.rotate(l, R);
    if (probe) probe.sh.fromArray(Array.from(lr.slice(0, 27)).concat(new Array(Math.max(0, 27 - lr.length)).fill(0)));
    else updateTable(material, prt, lr);          // per frame: rotate, project onto the clusters
    renderer.render(scene, camera);
  }
  frame(0);
  Object.assign(state, {
    ready: true, camera, renderer, yaw,
    // What GLTFLoader read, per mesh (the tests compare it with the exported bundle).
    materials: meshes.map((m, i) => {
      const g = gltfMaterials[i], map = g.map;
      return { name: g.name, color: g.color.toArray(), doubleSided: g.side === THREE.DoubleSide,
        metalness: g.metalness, roughness: g.roughness, vertexColors: !!g.vertexColors,
        triangles: m.geometry.index.count / 3, shaderColor: materials[i].uniforms.baseColor.value.toArray(),
        shaderMap: !!materials[i].uniforms.albedoMap.value,
        map: map ? { width: map.image.width, height: map.image.height, wrapS: map.wrapS, wrapT: map.wrapT,
          colorSpace: map.colorSpace, flipY: map.flipY } : null };
    }),
    // RGBA bytes of mesh i's base-colour image as decoded by the browser (row 0 = top).
    texturePixels(i) {
      const img = gltfMaterials[i].map && gltfMaterials[i].map.image;
      if (!img) return null;
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      return Array.from(ctx.getImageData(0, 0, img.width, img.height).data);
    },
    cameraWorld: camera.matrixWorld.toArray(), projectionInverse: camera.projectionMatrixInverse.toArray(),
  });
  let last = performance.now();
  if (spin) renderer.setAnimationLoop((t) => { frame((t - last) / 1000); last = t; });
  else controls.addEventListener('change', () => renderer.render(scene, camera));   // orbit: redraw only
  if (!q.get('w') && !q.get('h')) {
    addEventListener('resize', () => {
      camera.aspect = innerWidth / innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(innerWidth, innerHeight);
      renderer.render(scene, camera);
    });
  }
}

// Exports with a sun (prtkit export --sun / --time): the time-of-day slider, the Preetham sky in
// SH and the sun's bounce from PRT, its direct light from a shadow-mapped DirectionalLight
// (daylight.js).  minutes=M starts at that local time (default: the export's own).
async function daylightPage(renderer, gltf, meshes) {
  const { createDaylight, timeOfDayPanel } = await import('./daylight.js');
  const prt = await loadPrtData(gltf, meshes[0]);
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  const { camera, controls } = setupCamera(renderer, meshes[0]);
  const ctl = await createDaylight(renderer, scene, gltf, meshes, prt, { exposure: +(q.get('exposure') || 1) });
  if (q.get('minutes') !== null) ctl.set({ minutes: +q.get('minutes') });
  const render = () => renderer.render(scene, camera);
  const panel = timeOfDayPanel(ctl, render);
  document.getElementById('info').textContent = `V=${meshes[0].geometry.getAttribute('position').count} K=${prt.info.clusters} ` +
    `P=${prt.info.components} order=${prt.info.order}, time of day: PRT sky + sun bounce, shadow-mapped sun`;
  render();
  controls.addEventListener('change', render);
  Object.assign(state, {
    ready: true, camera, renderer, timeOfDay: ctl,
    // Set the local time (minutes after midnight) and draw; returns where the sun is.
    setMinutes(m) { const c = ctl.set({ minutes: m }); panel.slider.value = String(Math.round(m)); panel.show(); render(); return c; },
    cameraWorld: camera.matrixWorld.toArray(), projectionInverse: camera.projectionMatrixInverse.toArray(),
  });
}

// Cube-map (all-frequency) exports: relit in a Web Worker from an environment image (env=URL,
// .hdr or .pfm; default env.hdr), turned by yaw / spin about +Y; terms=T keeps T wavelet lighting
// terms (default: the file's suggestion, 200; terms=all keeps every term); workers=W Web Workers
// share each frame (default 1).
async function cubeMapPage(renderer, gltf, meshes) {
  const { createCubeMapPrt, loadEnvironment, rowMajor, withEmission } = await import('./cubemap.js');
  const info = meshes[0].geometry.userData.prtkit;
  const img = await loadEnvironment(q.get('env') || 'env.hdr');
  const t = q.get('terms'), suggested = info.wavelet ? info.wavelet.light_terms_suggested || null : null;
  const terms = t === 'all' ? null : t ? +t : suggested;
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  const { camera, controls } = setupCamera(renderer, meshes[0]);
  const render = () => renderer.render(scene, camera);
  const opts = { exposure: +(q.get('exposure') || 1), terms, onFrame: render };
  if (q.get('workers')) opts.workers = Math.max(1, Math.round(+q.get('workers')));   // default: one
  const prt = await createCubeMapPrt(gltf, meshes, img, opts);
  meshes.forEach((m, i) => { m.material = prt.materials[i]; });
  let yaw = +(q.get('yaw') || 0);
  const spin = +(q.get('spin') || 0), R = new THREE.Matrix3(), M = new THREE.Matrix4();
  const turn = (a) => rowMajor(R.setFromMatrix4(M.makeRotationY(a)));   // world rotation of the environment
  const info0 = document.getElementById('info');
  const describe = () => {
    const tm = prt.timing;
    info0.textContent = `cubemap:${info.face_size} ${info.storage} (${info.sample_layout} rows: ${info.rows}), ` +
      `${prt.terms === null ? 'all' : prt.terms} lighting terms; relit in the page (${prt.relighter.parts.length} Web Worker${prt.relighter.parts.length > 1 ? 's' : ''})` +
      (tm ? `: ${(tm.projectMs + tm.productMs).toFixed(1)} ms (projection ${tm.projectMs.toFixed(1)}, product ${tm.productMs.toFixed(1)})` : '');
  };
  prt.request(turn(yaw));
  await prt.settled();
  describe();
  Object.assign(state, {
    ready: true, camera, renderer, yaw, cubemap: prt, error: prt.error,
    // The page's frame E (rows x 3, before albedo) under the environment turned by `yaw` about +Y,
    // and `rows`, what the page draws from it: E + the emitters' constant light (E without emitters).
    async pixelFrame(a, termsOverride) {
      const r = await prt.relighter.frame(0, turn(a), termsOverride === undefined ? prt.terms : termsOverride);
      return { E: Array.from(r.E), rows: Array.from(withEmission(r.E, prt.emission)), projectMs: r.projectMs,
        productMs: r.productMs };
    },
    async setYaw(a) { prt.request(turn(a)); await prt.settled(); render(); },
  });
  let last = performance.now();
  if (spin) {
    renderer.setAnimationLoop((now) => { yaw += spin * (now - last) / 1000; last = now; prt.request(turn(yaw)); describe(); });
  }
  controls.addEventListener('change', render);
}

main().catch((e) => { state.error = String(e && e.stack || e); console.error(e); });
