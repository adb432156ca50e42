// Cube-map ("pixel basis", cubemap:N) exports in three.js: all-frequency PRT relit in the page.
//
// A `prtkit export` of a cube-map bundle (extras.prtkit version 2, docs/engine.md "Cube-map
// bundles") carries its transfer as wavelet rows, CPCA clusters or a raw matrix.  Per frame:
//   1. l(R): the environment image (a .hdr or .pfm the page fetched and decoded) turned by R,
//      averaged over every cube texel (the file's `lighting.vector` rule);
//   2. E = T . l per row in that storage (allfreq/kernels.js, in Web Workers: allfreq/worker.js,
//      one by default, or workers=W sharing each frame: each projects part of the texels and forms
//      part of the product);
//   3. vertex rows: E becomes a dynamic vertex attribute; texel rows: E fills a float lightmap
//      through the file's row map, filtered per pixel with the empty texels dropped (section 3b);
//   4. the fragment shader multiplies by the glTF albedo (baseColorFactor x map x COLOR_0).
// Scenes with emitters (extras.prtkit.emission, prtkit.export.emission), as the SH page does:
// every row adds the bake's constant light of the emissive surfaces to its E before step 3
// (vertex rows: the _PRT_EMISSION attribute; texel rows: the atlas emission_map at the row's own
// texel, which the dilated row map then spreads like E), and each pixel adds its material's own
// emission (emissive x emissiveIntensity x emissiveMap):
//   radiance = albedo x (T.l + emission) + emissive.
// glTF alphaMode MASK (GLTFLoader's alphaTest = alphaCutoff), as the SH page (prt.js) does: a pixel
// whose coverage, baseColorFactor.a x baseColorTexture.a at its UV, is below the cutoff is
// discarded and the surface behind it shows; BLEND is drawn opaque, as prtkit.render does.
// Frames are coalesced: one in flight, and the latest rotation asked next.  H-matrix exports are
// not relit here (their block tree is not ported to JavaScript): prtkit's Python decoder
// (prtkit.export.pixel_runtime) reads them.
import * as THREE from 'three';
import { ParallelRelighter, workerCount } from './allfreq/client.js';
import { decodeEnvironmentImage } from './allfreq/hdr.js';

export const isCubeMapExport = (info) => !!info && info.version === 2 && info.basis === 'cubemap';

const NORM = { Int8Array: 127, Int16Array: 32767, Uint8Array: 255, Uint16Array: 65535 };
// A normalised integer attribute decodes as max(q / Q, -1), as WebGL does.
function floats(attr) {
  const Q = attr.normalized ? NORM[attr.array.constructor.name] : 0;
  return Q ? Float32Array.from(attr.array, (q) => Math.max(q / Q, -1)) : attr.array;
}

/** The rows' cluster ids and P weights of a CPCA export (vertex attributes or atlas maps). */
async function cpcaRows(info, geometry, get) {
  const P = info.components, R = info.rows, weights = new Float32Array(R * P), cluster = new Uint32Array(R);
  let ids, maps, pick;
  if (info.sample_layout === 'texel') {
    const A = info.atlas, texels = await get(A.row_texels);
    ids = (await get(A.cluster_map)).array;
    maps = await Promise.all((A.weight_maps || []).map(async (i) => floats(await get(i))));
    pick = (p) => texels.array[p];
    for (let p = 0; p < R; p++) cluster[p] = ids[pick(p)] - 1;
  } else {
    ids = geometry.getAttribute(info.attributes.cluster.toLowerCase()).array;
    maps = (info.attributes.weights || []).map((n) => floats(geometry.getAttribute(n.toLowerCase())));
    pick = (p) => p;
    for (let p = 0; p < R; p++) cluster[p] = ids[p];
  }
  for (let p = 0; p < R; p++) for (let j = 0; j < P; j++) weights[p * P + j] = maps[j >> 2][4 * pick(p) + (j & 3)];
  return { cluster, weights };
}

/** The kernels.js spec of a cube-map export: its storage's arrays, read through GLTFLoader. */
export async function cubeMapSpec(gltf, mesh) {
  const info = mesh.geometry.userData.prtkit;
  const get = async (i) => (i === null || i === undefined ? null : gltf.parser.getDependency('accessor', i));
  const arr = async (i) => { const a = await get(i); return a ? a.array : new Float32Array(0); };
  const base = { N: info.face_size, rows: info.rows, channels: info.channels, storage: info.storage };
  if (info.storage === 'wavelet') {
    const a = info.wavelet.accessors;
    return { ...base, area: info.wavelet.area, indptr: await arr(a.indptr), indices: await arr(a.indices),
      values: await arr(a.values), scales: await arr(a.scales) };
  }
  if (info.storage === 'cpca') {
    const a = info.accessors, { cluster, weights } = await cpcaRows(info, mesh.geometry, get);
    return { ...base, clusters: info.clusters, components: info.components, mean: await arr(a.mean),
      basis: await arr(a.basis), cluster, weights, weightScales: a.weight_scales === undefined ? null : await arr(a.weight_scales) };
  }
  if (info.storage === 'raw') return { ...base, transfer: await arr(info.raw.accessors.transfer) };
  throw new Error(`cube-map storage '${info.storage}' is not relit in the page (wavelet, cpca and raw are)`);
}

/** Fetch and decode an environment image (.hdr or .pfm): {width, height, data (row 0 = top)}. */
export async function loadEnvironment(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return decodeEnvironmentImage(new Uint8Array(await r.arrayBuffer()));
}

const srgbGLSL = /* glsl */`
  vec3 srgb(vec3 c) {                      // linear -> sRGB after exposure, clamped to [0, 1]
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
  }`;

const albedoGLSL = /* glsl */`
  uniform vec3 baseColor;
  #ifdef USE_ALBEDO_MAP
  uniform sampler2D albedoMap;
  #endif
  in vec3 vAlbedo;
  in vec2 vUv;
  vec3 albedo() {                          // baseColorFactor x COLOR_0 x baseColorTexture
    vec3 a = baseColor * vAlbedo;
    #ifdef USE_ALBEDO_MAP
    a *= texture(albedoMap, vUv).rgb;
    #endif
    return a;
  }`;

/**
 * The emitters' constant light per row (Float32Array rows x 3, before albedo), or null for a
 * scene without emitters: the _PRT_EMISSION vertex attribute (GLTFLoader lower-cases its name), or
 * for texel rows the atlas emission_map (W H x 3, row 0 = top) at each row's own texel.
 */
async function emissionRows(gltf, geometry, info) {
  if (!info.emission) return null;
  const R = info.rows, out = new Float32Array(3 * R);
  if (info.sample_layout === 'texel') {
    const A = info.atlas, get = (i) => gltf.parser.getDependency('accessor', i);
    if (A.emission_map === undefined) throw new Error('cube-map export: emission entry without atlas.emission_map');
    const map = (await get(A.emission_map)).array, texels = (await get(A.row_texels)).array;
    for (let p = 0; p < R; p++) for (let c = 0; c < 3; c++) out[3 * p + c] = map[3 * texels[p] + c];
  } else {
    const attr = geometry.getAttribute(info.emission.attribute.toLowerCase());
    if (!attr) throw new Error(`cube-map export: no ${info.emission.attribute} attribute`);
    out.set(floats(attr).subarray(0, 3 * R));
  }
  return out;
}

/** E + emission per row (float32, as the outputs upload it); E itself without emitters. */
export function withEmission(E, emission) {
  if (!emission) return E;
  const out = new Float32Array(E.length);
  for (let i = 0; i < E.length; i++) out[i] = E[i] + emission[i];
  return out;
}

/** Vertex rows: the per-frame E as one dynamic attribute shared by every mesh of the export. */
function vertexOutput(meshes, rows) {
  const attr = new THREE.BufferAttribute(new Float32Array(3 * rows), 3);
  attr.setUsage(THREE.DynamicDrawUsage);
  for (const m of meshes) m.geometry.setAttribute('prtIrradiance', attr);
  return {
    show(E) { attr.array.set(E); attr.needsUpdate = true; },
    vertex: 'in vec3 prtIrradiance;\nout vec3 vE;\n', vertexMain: 'vE = prtIrradiance;',
    fragment: 'in vec3 vE;\nvec3 irradiance() { return vE; }\n', uniforms: {},
  };
}

/** Texel rows: E scattered into an RGBA32F lightmap (a = 1 where covered), filtered per pixel. */
async function texelOutput(gltf, meshes, info) {
  const A = info.atlas, W = A.width, H = A.height, get = (i) => gltf.parser.getDependency('accessor', i);
  const data = new Float32Array(4 * W * H), tex = new THREE.DataTexture(data, W, H, THREE.RGBAFormat, THREE.FloatType);
  tex.minFilter = tex.magFilter = THREE.NearestFilter; tex.generateMipmaps = false; tex.flipY = false;
  // the dilated row map (row + 1, 0 = empty) where the file has one; else each row's own texel
  const rowMap = A.row_map !== undefined ? (await get(A.row_map)).array : null;
  const texels = rowMap ? null : (await get(A.row_texels)).array;
  for (const m of meshes) {
    const lm = m.geometry.getAttribute('uv1');
    if (!lm) throw new Error('texel export without TEXCOORD_1 (lightmap UVs)');
    m.geometry.setAttribute('prtLightmapUv', lm);
  }
  return {
    show(E) {
      if (rowMap) {
        for (let t = 0; t < W * H; t++) {
          const r = rowMap[t] - 1;
          if (r < 0) { data[4 * t + 3] = 0; continue; }
          data[4 * t] = E[3 * r]; data[4 * t + 1] = E[3 * r + 1]; data[4 * t + 2] = E[3 * r + 2]; data[4 * t + 3] = 1;
        }
      } else {
        for (let p = 0; p < texels.length; p++) {
          const t = texels[p];
          data[4 * t] = E[3 * p]; data[4 * t + 1] = E[3 * p + 1]; data[4 * t + 2] = E[3 * p + 2]; data[4 * t + 3] = 1;
        }
      }
      tex.needsUpdate = true;
    },
    vertex: 'in vec2 prtLightmapUv;\nout vec2 vLm;\n', vertexMain: 'vLm = prtLightmapUv;',
    fragment: /* glsl */`
  uniform sampler2D prtLightmap;           // rgb = E of the texel's row, a = 1 where covered
  uniform ivec2 prtAtlas;
  in vec2 vLm;
  vec3 irradiance() {                      // bilinear over the 4 texels, empty ones dropped
    vec2 size = vec2(prtAtlas);
    float fx = clamp(vLm.x * size.x - 0.5, 0.0, size.x - 1.0), fy = clamp(vLm.y * size.y - 0.5, 0.0, size.y - 1.0);
    float x0 = floor(fx), y0 = floor(fy), ax = fx - x0, ay = fy - y0;
    int j0 = int(x0), i0 = int(y0), j1 = min(j0 + 1, prtAtlas.x - 1), i1 = min(i0 + 1, prtAtlas.y - 1);
    vec4 a = texelFetch(prtLightmap, ivec2(j0, i0), 0), b = texelFetch(prtLightmap, ivec2(j1, i0), 0);
    vec4 c = texelFetch(prtLightmap, ivec2(j0, i1), 0), d = texelFetch(prtLightmap, ivec2(j1, i1), 0);
    float wa = (1.0 - ax) * (1.0 - ay) * a.a, wb = ax * (1.0 - ay) * b.a, wc = (1.0 - ax) * ay * c.a, wd = ax * ay * d.a;
    float ws = wa + wb + wc + wd;
    return ws > 0.0 ? (wa * a.rgb + wb * b.rgb + wc * c.rgb + wd * d.rgb) / ws : vec3(0.0);
  }`,
    uniforms: { prtLightmap: { value: tex }, prtAtlas: { value: [W, H] } },
  };
}

const emissionGLSL = /* glsl */`
  #ifdef USE_EMISSION
  uniform vec3 emissive;                   // emissiveFactor x emissiveStrength, linear
  #ifdef USE_EMISSIVE_MAP
  uniform sampler2D emissiveMap;           // sRGB, decoded by the sampler
  #endif
  #endif
  vec3 ownEmission() {                     // the material's own emitted radiance (0 off emitters)
    #ifdef USE_EMISSION
    vec3 e = emissive;
    #ifdef USE_EMISSIVE_MAP
    e *= texture(emissiveMap, vUv).rgb;
    #endif
    return e;
    #else
    return vec3(0.0);
    #endif
  }`;

/** A glTF material's own emission as uniforms and defines (none for a material that emits nothing). */
function emissiveTerms(m) {
  const e = (m.emissive ? m.emissive.clone() : new THREE.Color(0, 0, 0)).multiplyScalar(m.emissiveIntensity ?? 1);
  const map = m.emissiveMap || null;
  if (!map && e.r === 0 && e.g === 0 && e.b === 0) return { defines: {}, uniforms: {} };
  return { defines: { USE_EMISSION: 1, ...(map ? { USE_EMISSIVE_MAP: 1 } : {}) },
    uniforms: { emissive: { value: e }, emissiveMap: { value: map } } };
}

const maskGLSL = /* glsl */`
  #ifdef USE_ALPHA_MASK
  uniform float opacity;                   // baseColorFactor.a
  uniform float alphaCutoff;               // alphaMode MASK
  float coverage() {                       // baseColorFactor.a x baseColorTexture.a (COLOR_0.a ignored)
    float c = opacity;
    #ifdef USE_ALBEDO_MAP
    c *= texture(albedoMap, vUv).a;
    #endif
    return c;
  }
  #endif`;

/**
 * A glTF material's alpha mask as uniforms and defines: MASK (GLTFLoader sets alphaTest to the
 * alphaCutoff) discards the pixels whose coverage is below it; OPAQUE and BLEND get nothing (BLEND
 * is drawn opaque: the ShaderMaterial is not transparent, as the SH page's is not).
 */
function maskTerms(m) {
  if (!(m.alphaTest > 0)) return { defines: {}, uniforms: {} };
  return { defines: { USE_ALPHA_MASK: 1 },
    uniforms: { opacity: { value: m.opacity ?? 1 }, alphaCutoff: { value: m.alphaTest } } };
}

/** The ShaderMaterial of one mesh: irradiance (vertex or lightmap) x the glTF albedo + its emission,
 * its alpha-masked pixels discarded. */
function cubeMapMaterial(mesh, out, exposure) {
  const g = mesh.geometry;
  if (g.getAttribute('color')) g.setAttribute('prtAlbedo', g.getAttribute('color'));
  else g.setAttribute('prtAlbedo', new THREE.Float32BufferAttribute(new Float32Array(g.getAttribute('position').count * 3).fill(1), 3));
  const map = mesh.material.map || null, own = emissiveTerms(mesh.material), cut = maskTerms(mesh.material);
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3, side: mesh.material.side,
    defines: { ...(map ? { USE_ALBEDO_MAP: 1 } : {}), ...own.defines, ...cut.defines },
    uniforms: { ...out.uniforms, albedoMap: { value: map }, exposure: { value: exposure }, ...own.uniforms, ...cut.uniforms,
      baseColor: { value: mesh.material.color ? mesh.material.color.clone() : new THREE.Color(1, 1, 1) } },
    vertexShader: /* glsl */`
      in vec3 prtAlbedo;
      ${out.vertex}
      out vec3 vAlbedo;
      out vec2 vUv;
      void main() {
        ${out.vertexMain}
        vAlbedo = prtAlbedo; vUv = uv;
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */`
      precision highp float;
      precision highp int;
      uniform float exposure;
      ${out.fragment}
      ${albedoGLSL}
      ${emissionGLSL}
      ${maskGLSL}
      ${srgbGLSL}
      layout(location = 0) out vec4 fragColor;
      void main() {
        #ifdef USE_ALPHA_MASK
        if (coverage() < alphaCutoff) discard;   // a hole: what is behind shows (depth not written)
        #endif
        #ifdef USE_EMISSION
        fragColor = vec4(srgb(exposure * (irradiance() * albedo() + ownEmission())), 1.0);
        #else
        fragColor = vec4(srgb(exposure * irradiance() * albedo()), 1.0);
        #endif
      }`,
  });
  material.name = mesh.material.name;
  return material;
}

/** Row-major 3x3 of a THREE.Matrix3 (whose elements are column-major). */
export const rowMajor = (m) => { const e = m.elements; return [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]]; };

/**
 * Relight a cube-map export in the page.  meshes: GLTFLoader's meshes of the export (all carrying
 * the block); img: the decoded environment; terms: wavelet lighting terms (null: all); workers:
 * how many Web Workers share each frame (default one: two were not measured faster here).
 * Returns {materials, request(R), settled(), frames, timing, info, relighter, emission}
 * (emission: the rows' constant emitter light added to every frame's E, or null).
 */
export async function createCubeMapPrt(gltf, meshes, img, { exposure = 1, terms = null, workerUrl, workers = workerCount(), onFrame = () => {} } = {}) {
  const info = meshes[0].geometry.userData.prtkit;
  const url = workerUrl || new URL('./allfreq/worker.js', import.meta.url);
  const relighter = new ParallelRelighter(Array.from({ length: workers }, () => new Worker(url, { type: 'module' })));
  const spec = await cubeMapSpec(gltf, meshes[0]);
  await relighter.init(spec);
  await relighter.setImage(0, img);
  const out = info.sample_layout === 'texel' ? await texelOutput(gltf, meshes, info) : vertexOutput(meshes, info.rows);
  const emission = await emissionRows(gltf, meshes[0].geometry, info);   // null without emitters
  const materials = meshes.map((m) => cubeMapMaterial(m, out, exposure));
  const state = { materials, info, relighter, emission, frames: 0, timing: null, error: null, R: null, busy: false, waiters: [],
    terms: info.storage === 'wavelet' ? terms : null };
  async function pump() {
    state.busy = true;
    while (state.R) {
      const R = state.R, t0 = performance.now();
      state.R = null;
      try {
        const r = await relighter.frame(0, R, state.terms);
        out.show(withEmission(r.E, emission));      // + the emitters' constant light
        state.frames++;
        state.timing = { projectMs: r.projectMs, productMs: r.productMs, roundTripMs: performance.now() - t0 };
        state.error = null;
        onFrame(state);
      } catch (e) { state.error = String(e.message || e); console.error('prtkit cube-map frame:', e); }
    }
    state.busy = false;
    for (const f of state.waiters.splice(0)) f();
  }
  state.request = (R) => { state.R = Array.from(R); if (!state.busy) pump(); };
  state.settled = () => (state.busy || state.R ? new Promise((resolve) => state.waiters.push(resolve)) : Promise.resolve());
  return state;
}
