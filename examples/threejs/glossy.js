// prtkit runtime recipe for glossy texel exports (extras.prtkit version 3, docs/engine.md section 9).
//
// Each lightmap texel's row holds per channel a transfer matrix M (n2 x n2) in the diffuse export's
// cluster layout: M = mean_k + sum_j w_j basis_kj.  Per frame (CPU): the glossy table
//   t[k][j][c][i] = sum_i' B_kj[c][i][i'] l'[i'][c]          (x s_kj for snorm weights)
// as an RGBA32F texture ((P+1) n2 texels wide, K high; rgb = channels).  Per pixel (fragment
// shader): the 4 texels of the lightmap stencil, each with its OWN cluster k and weights,
//   L[c][i] = t[k][0][c][i] + sum_j w_j t[k][1+j][c][i]      (transferred incident radiance SH)
// then the file's BRDF toward the eye with the pixel's interpolated normal and point (default) or
// the texel's own sample point and normal (lobe=texel: prtkit render's recipe), the texel's albedo
// inside it, and the renormalised stencil weights.  Phong: L_o = albedo (d . L) + k_s (s(r) . L);
// GGX: L_o = albedo w_d (d . L) + F0 (c_F0 . L) + (c_1 . L) with the file's local tables rotated
// to the world frame [t, n x t, n] by ZYZ angles and the quarter turn; no specular when n.v <= 0.
// A port of the viewer's shaders/texel-glossy.js to the file's data; prtkit.export.glossy is the
// numpy reference.
//
// Directional mode (shade=directional, exports with extras.prtkit.directional: prtkit export
// --directional): the pixel's normal-mapped normal n (the material's normalTexture at TEXCOORD_2,
// glTF tangent space with TANGENT and its w handedness, normalScale) and the cosine lobe only:
//   L_o = base colour (pixel) * sum_i A_l y_i(n) L_i,  L the stencil's mix of its texels' L
// prtkit render --directional's picture (prtkit.export.glossy_runtime.directional_irradiance_from_export).
import * as THREE from 'three';
import { SHRotator, lightFromJson } from './prt.js';

/** The glossy payload of a texel export: the cluster tables, the atlas maps and the BRDF. */
export async function loadGlossyData(gltf, mesh) {
  const info = mesh.geometry.userData.prtkit;
  if (!info || info.version !== 3 || info.kind !== 'glossy') throw new Error('not a prtkit glossy export (extras version 3)');
  const get = async (i) => (i === null || i === undefined) ? null : (await gltf.parser.getDependency('accessor', i)).array;
  const base = { info, mean: await get(info.accessors.mean), basis: await get(info.accessors.basis),
    scales: await get(info.accessors.weight_scales), ggxTable: await get(info.brdf.table) };
  if (info.sample_layout !== 'texel') return base;              // vertex rows: all in vertex attributes
  const A = info.atlas, Q = { float: 0, snorm16: 32767, snorm8: 127 }[info.weights_encoding];
  const maps = await Promise.all((A.weight_maps || []).map(get));
  const names = ['albedo_map', 'position_map', 'normal_map', 'lobe_map', 'f0_map'];
  const surface = await Promise.all(names.map((n) => get(A[n])));
  return { ...base,
    atlas: { W: A.width, H: A.height, clusterMap: await get(A.cluster_map),
      weightMaps: maps.map((m) => (Q ? Float32Array.from(m, (q) => Math.max(q / Q, -1)) : m)), surface } };
}

function floatTexture(data, w, h, channels) {
  let rgba = data;
  if (channels !== 4) {
    rgba = new Float32Array(4 * w * h);
    for (let i = 0; i < w * h; i++) for (let c = 0; c < channels; c++) rgba[4 * i + c] = data[channels * i + c];
  }
  const t = new THREE.DataTexture(rgba, w, h, THREE.RGBAFormat, THREE.FloatType);
  t.internalFormat = 'RGBA32F';
  return t;
}

function nearest(t) {
  t.minFilter = t.magFilter = THREE.NearestFilter;
  t.generateMipmaps = false; t.flipY = false; t.unpackAlignment = 1; t.needsUpdate = true;
  return t;
}

// SH normalisation per (l, m >= 0) at l(l+1)+m: K_lm, times sqrt(2) for m > 0.
function shNorm(order) {
  const out = new Float32Array(order * order);
  for (let l = 0; l < order; l++) {
    for (let m = 0; m <= l; m++) {
      let ratio = 1;
      for (let i = l - m + 1; i <= l + m; i++) ratio /= i;
      out[l * (l + 1) + m] = (m ? Math.SQRT2 : 1) * Math.sqrt((2 * l + 1) / (4 * Math.PI) * ratio);
    }
  }
  return out;
}

const GLSL = /* glsl */`
uniform sampler2D uTable;           // (P+1) N2 x K: rgb = t[k][j][.][i] at (j N2 + i, k)
uniform isampler2D uCluster;        // atlas: cluster id, -1 empty
uniform sampler2D uAlbedo, uPoint, uNormal, uLobe, uF0;
uniform float uShK[N2];
uniform float uCosBand[ORDER];
uniform bool uPerPixel;
#ifdef DIRECTIONAL
uniform sampler2D uNormalMap, uMap;  // the material's normal map (linear RGB) and base-colour texture
uniform bool uHasNormalMap, uHasMap;
uniform float uNormalScale;
uniform vec3 uColor;                // baseColorFactor (linear)
// glTF's tangent-space normal map (prtkit.mesh.normal_maps): N the interpolated normal, T the
// interpolated tangent made perpendicular to it, B = sign(w) N x T.
vec3 mappedNormal(vec3 N, vec4 tg, vec2 nuv) {
  N = normalize(N);
  if (!uHasNormalMap) return N;
  vec3 T = tg.xyz - dot(N, tg.xyz) * N;
  if (length(T) <= 0.0) return N;
  T = normalize(T);
  vec3 B = (tg.w < 0.0 ? -1.0 : 1.0) * cross(N, T);
  vec3 c = 2.0 * texture(uNormalMap, nuv).rgb - 1.0;
  vec3 nt = normalize(vec3(c.xy * uNormalScale, c.z));
  vec3 n = nt.x * T + nt.y * B + nt.z * N;
  return length(n) > 0.0 ? normalize(n) : N;
}
#endif
#ifdef GGX
uniform sampler2D uGgx;             // R32F: N2 x (nodes views 2)
uniform int uViews;
uniform float uQuarter[NQ];
#else
uniform float uLobeBand[ORDER];
uniform vec3 uKs;
uniform bool uDiffuse;
#endif
// prtkit's real SH (no Condon-Shortley phase) at unit d: K_lm Ptilde_l^m(z) Re/Im (x + iy)^m.
void shBasis(vec3 d, out float y[N2]) {
  float cr = 1.0, ci = 0.0, pmm = 1.0;
  for (int m = 0; m < ORDER; m++) {
    if (m > 0) { float r = cr * d.x - ci * d.y; ci = cr * d.y + ci * d.x; cr = r; pmm *= float(2 * m - 1); }
    float pPrev = 0.0, p = pmm;
    for (int l = m; l < ORDER; l++) {
      if (l == m + 1) { pPrev = p; p = d.z * float(2 * m + 1) * pmm; }
      else if (l > m + 1) { float pn = (float(2 * l - 1) * d.z * p - float(l + m - 1) * pPrev) / float(l - m); pPrev = p; p = pn; }
      float k = uShK[l * (l + 1) + m] * p;
      if (m == 0) y[l * (l + 1)] = k;
      else { y[l * (l + 1) + m] = k * cr; y[l * (l + 1) - m] = k * ci; }
    }
  }
}
void texelL(ivec2 t, int k, out vec3 L[N2]) {
  float w[P + 1];
  for (int j = 0; j < P; j++) w[j] = weight(t, j);
  for (int i = 0; i < N2; i++) {
    vec3 s = texelFetch(uTable, ivec2(i, k), 0).rgb;
    for (int j = 0; j < P; j++) s += w[j] * texelFetch(uTable, ivec2((j + 1) * N2 + i, k), 0).rgb;
    L[i] = s;
  }
}
vec3 irradiance(vec3 n, vec3 L[N2]) {
  float y[N2];
  shBasis(n, y);
  vec3 e = vec3(0.0);
  for (int l = 0; l < ORDER; l++) for (int i = l * l; i < (l + 1) * (l + 1); i++) e += uCosBand[l] * y[i] * L[i];
  return e;
}
#ifdef GGX
void zRotate(inout float c[N2], float a) {
  for (int m = 1; m < ORDER; m++) {
    float cm = cos(float(m) * a), sm = sin(float(m) * a);
    for (int l = m; l < ORDER; l++) {
      int ip = l * (l + 1) + m, im = l * (l + 1) - m;
      float x = c[ip], y = c[im];
      c[ip] = x * cm - y * sm; c[im] = x * sm + y * cm;
    }
  }
}
void quarterTurn(inout float c[N2], bool transpose) {
  float o[N2];
  int off = 0;
  for (int l = 0; l < ORDER; l++) {
    int s = l * l, d = 2 * l + 1;
    for (int i = 0; i < d; i++) {
      float acc = 0.0;
      for (int j = 0; j < d; j++) acc += (transpose ? uQuarter[off + j * d + i] : uQuarter[off + i * d + j]) * c[s + j];
      o[s + i] = acc;
    }
    off += d * d;
  }
  c = o;
}
float ggxAt(int k, int v, int q, int i) { return texelFetch(uGgx, ivec2(i, (k * uViews + v) * 2 + q), 0).r; }
vec3 exitRadiance(vec3 n, vec3 vd, vec3 albedo, vec4 lobe, vec4 f0, vec3 L[N2]) {
  float cv = dot(n, vd);
  vec3 out3 = albedo * lobe.z * irradiance(n, L);
  if (cv <= 0.0) return out3;
  float Nv = float(uViews);
  float tv = clamp(acos(clamp(cv, 0.0, 1.0)) / (1.5707963267948966 / Nv) - 0.5, 0.0, Nv - 1.0);
  int jv = min(int(tv), uViews - 2), jv1 = min(jv + 1, uViews - 1);
  float fv = tv - float(jv), f = lobe.y;
  int k0 = int(lobe.x + 0.5), k1 = f > 0.0 ? k0 + 1 : k0;
  vec3 tg = vd - cv * n;
  tg = length(tg) > 1e-7 ? normalize(tg) : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
  float be = acos(clamp(n.z, -1.0, 1.0));
  float al = length(n.xy) < 1e-7 ? 0.0 : atan(n.y, n.x);
  float ca = cos(al), sa = sin(al);
  float x1 = ca * tg.x + sa * tg.y, y1 = -sa * tg.x + ca * tg.y;
  float ga = atan(y1, cos(be) * x1 - sin(be) * tg.z);
  for (int q = 0; q < 2; q++) {
    float c[N2];
    for (int i = 0; i < N2; i++) {
      float a = mix(ggxAt(k0, jv, q, i), ggxAt(k0, jv1, q, i), fv), b = mix(ggxAt(k1, jv, q, i), ggxAt(k1, jv1, q, i), fv);
      c[i] = mix(a, b, f);
    }
    zRotate(c, ga); quarterTurn(c, true); zRotate(c, be); quarterTurn(c, false); zRotate(c, al);
    vec3 s = vec3(0.0);
    for (int i = 0; i < N2; i++) s += c[i] * L[i];
    out3 += q == 0 ? f0.rgb * s : s;
  }
  return out3;
}
#else
vec3 exitRadiance(vec3 n, vec3 vd, vec3 albedo, vec4 lobe, vec4 f0, vec3 L[N2]) {
  float cv = dot(n, vd), y[N2];
  shBasis(normalize(2.0 * cv * n - vd), y);
  vec3 s = vec3(0.0);
  for (int l = 0; l < ORDER; l++) for (int i = l * l; i < (l + 1) * (l + 1); i++) s += uLobeBand[l] * y[i] * L[i];
  return (uDiffuse ? albedo * irradiance(n, L) : vec3(0.0)) + (cv > 0.0 ? uKs * s : vec3(0.0));
}
#endif`;

/** The per-frame glossy table texture ((P+1) n2 x K, RGBA32F), shared by the materials. */
export function createGlossyTable(prt) {
  const { clusters: K, components: P, n_coeffs: n2 } = prt.info;
  return nearest(floatTexture(new Float32Array(4 * (P + 1) * n2 * K), (P + 1) * n2, K, 4));
}

/** t[k][j][c][i] for the rotated lighting l (Float64Array n2*3, prtkit convention). */
export function updateGlossyTable(table, prt, l) {
  const { info, mean, basis, scales } = prt;
  const K = info.clusters, P = info.components, C = info.channels, n2 = info.n_coeffs, D = info.signal_dim;
  const data = table.image.data, Wt = (P + 1) * n2;
  for (let k = 0; k < K; k++) {
    for (let j = 0; j <= P; j++) {
      const src = j === 0 ? mean : basis, off = j === 0 ? k * D : (k * P + j - 1) * D;
      const s = (j > 0 && scales) ? scales[k * P + j - 1] : 1;
      for (let i = 0; i < n2; i++) {
        for (let c = 0; c < 3; c++) {
          const ch = C === 1 ? 0 : c, row = off + (ch * n2 + i) * n2;       // M[c][i][.]
          let acc = 0;
          for (let jj = 0; jj < n2; jj++) acc += src[row + jj] * l[3 * jj + c];
          data[4 * (k * Wt + j * n2 + i) + c] = acc * s;
        }
        data[4 * (k * Wt + j * n2 + i) + 3] = 1;
      }
    }
  }
  table.needsUpdate = true;
}

/** The BRDF's uniforms and defines (docs/engine.md section 9), shared by both row layouts. */
function brdfUniforms(prt) {
  const { info } = prt, order = info.order, n2 = info.n_coeffs, brdf = info.brdf, ggx = brdf.model === 'ggx';
  const uniforms = { uShK: { value: shNorm(order) }, uCosBand: { value: Float32Array.from(brdf.cosine_band_weights) } };
  if (ggx) {
    const t = nearest(new THREE.DataTexture(prt.ggxTable, n2, brdf.nodes.length * brdf.views * 2, THREE.RedFormat, THREE.FloatType));
    t.internalFormat = 'R32F';
    Object.assign(uniforms, { uGgx: { value: t }, uViews: { value: brdf.views }, uQuarter: { value: Float32Array.from(brdf.quarter_turn) } });
  } else {
    Object.assign(uniforms, { uLobeBand: { value: Float32Array.from(brdf.lobe_band_weights) },
      uKs: { value: new THREE.Vector3(...brdf.specular) }, uDiffuse: { value: !!brdf.diffuse } });
  }
  const defines = { ORDER: order, N2: n2, P: info.components, NQ: (order * (4 * order * order - 1)) / 3, ...(ggx ? { GGX: 1 } : {}) };
  return { uniforms, defines };
}

const SRGB = /* glsl */`
      vec3 srgb(vec3 c) {
        c = clamp(c, 0.0, 1.0);
        return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
      }`;

/**
 * Vertex rows: each vertex's L from its _PRT_CLUSTER / _PRT_WEIGHTS* and the glossy table, and its
 * exit radiance toward the eye with its own normal, albedo and lobe (_PRT_ALBEDO, _PRT_LOBE,
 * _PRT_F0), interpolated over the triangle: prtkit render's recipe for glossy vertex rows.
 */
export function createGlossyVertexMaterial(mesh, prt, { exposure = 1, table }) {
  const g = mesh.geometry, P = prt.info.components, nw = (P + 3) >> 2;
  const at = (n) => { const a = g.getAttribute(n); if (!a) throw new Error(`glossy vertex export without ${n}`); return a; };
  g.setAttribute('prtCluster', at('_prt_cluster'));
  g.setAttribute('prtAlbedo', at('_prt_albedo'));
  const { uniforms, defines } = brdfUniforms(prt);
  const ggx = !!defines.GGX;
  if (ggx) { g.setAttribute('prtLobe', at('_prt_lobe')); g.setAttribute('prtF0', at('_prt_f0')); }
  for (let q = 0; q < nw; q++) g.setAttribute(`prtW${q}`, at(`_prt_weights${q}`));
  Object.assign(uniforms, { uTable: { value: table }, exposure: { value: exposure } });
  let decl = '', list = [];
  for (let q = 0; q < nw; q++) { decl += `in vec4 prtW${q};\n`; list.push(`prtW${q}`); }
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3, uniforms, defines: { ...defines, VERTEX_ROWS: 1 }, side: mesh.material.side,
    vertexShader: /* glsl */`
      precision highp float; precision highp int; precision highp isampler2D;
      in float prtCluster; in vec3 prtAlbedo;
      ${ggx ? 'in vec4 prtLobe; in vec4 prtF0;' : ''}
      ${decl}
      float weight(ivec2 t, int j) { vec4 w[${nw}] = vec4[${nw}](${list.join(', ')}); return w[j >> 2][j & 3]; }
      ${GLSL}
      out vec3 vE;
      void main() {
        vec3 L[N2];
        int k = int(prtCluster + 0.5);
        texelL(ivec2(0), k, L);
        vec3 p = (modelMatrix * vec4(position, 1.0)).xyz, n = normalize(mat3(modelMatrix) * normal);
        vE = exitRadiance(n, normalize(cameraPosition - p), prtAlbedo, ${ggx ? 'prtLobe, prtF0' : 'vec4(0.0), vec4(0.0)'}, L);
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */`
      precision highp float;
      uniform float exposure;
      in vec3 vE;
      layout(location = 0) out vec4 fragColor;
      ${SRGB}
      void main() { fragColor = vec4(srgb(exposure * vE), 1.0); }`,
  });
  material.name = mesh.material.name;
  return material;
}

/** The ShaderMaterial of one glossy texel mesh (see the top of this file). */
export function createGlossyTexelMaterial(mesh, prt, { exposure = 1, table, perPixel = true, directional = false }) {
  const { atlas } = prt, g = mesh.geometry, lm = g.getAttribute('uv1');
  if (!lm) throw new Error('texel export without TEXCOORD_1 (lightmap UVs)');
  g.setAttribute('prtLightmapUv', lm);
  const { W, H } = atlas;
  const ids = nearest(new THREE.DataTexture(Int32Array.from(atlas.clusterMap, (c) => c - 1), W, H, THREE.RedIntegerFormat, THREE.IntType));
  ids.internalFormat = 'R32I';
  const weights = atlas.weightMaps.map((m) => nearest(floatTexture(m, W, H, 4)));
  const [alb, pt, nr, lobe, f0] = atlas.surface.map((m, i) => nearest(m ? floatTexture(m, W, H, i < 3 ? 3 : 4)
    : floatTexture(new Float32Array(4 * W * H), W, H, 4)));
  const { uniforms, defines } = brdfUniforms(prt);
  Object.assign(uniforms, { uTable: { value: table }, uCluster: { value: ids }, uAlbedo: { value: alb }, uPoint: { value: pt },
    uNormal: { value: nr }, uLobe: { value: lobe }, uF0: { value: f0 }, uPerPixel: { value: perPixel },
    uAtlas: { value: [W, H] }, exposure: { value: exposure } });
  weights.forEach((t, q) => { uniforms[`uW${q}`] = { value: t }; });
  if (directional) Object.assign(defines, directionalInputs(mesh, prt, uniforms));
  let wdecl = '', wsel = '';
  weights.forEach((_, q) => { wdecl += `uniform sampler2D uW${q};\n`; wsel += `  if ((j >> 2) == ${q}) return texelFetch(uW${q}, t, 0)[j & 3];\n`; });
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3, uniforms, defines, side: mesh.material.side,
    vertexShader: /* glsl */`
      in vec2 prtLightmapUv;
      out vec2 vLm; out vec3 vPos; out vec3 vN;
      #ifdef DIRECTIONAL
      in vec4 prtTangent; in vec2 prtNormalUv, prtUv;
      out vec4 vT; out vec2 vNuv, vUv;
      #endif
      void main() {
        vLm = prtLightmapUv;
        #ifdef DIRECTIONAL
        vT = vec4(mat3(modelMatrix) * prtTangent.xyz, prtTangent.w); vNuv = prtNormalUv; vUv = prtUv;
        #endif
        vPos = (modelMatrix * vec4(position, 1.0)).xyz;
        vN = mat3(modelMatrix) * normal;
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: /* glsl */`
      precision highp float; precision highp int; precision highp isampler2D;
      ${wdecl}
      float weight(ivec2 t, int j) {
${wsel}  return 0.0;
      }
      ${GLSL}
      uniform ivec2 uAtlas;
      uniform float exposure;
      in vec2 vLm; in vec3 vPos; in vec3 vN;
      #ifdef DIRECTIONAL
      in vec4 vT; in vec2 vNuv, vUv;
      #endif
      layout(location = 0) out vec4 fragColor;
      ${SRGB}
      void main() {
        #ifdef DIRECTIONAL
        vec3 nd = mappedNormal(vN, vT, vNuv);
        #endif
        vec2 size = vec2(uAtlas);
        float fx = clamp(vLm.x * size.x - 0.5, 0.0, size.x - 1.0), fy = clamp(vLm.y * size.y - 0.5, 0.0, size.y - 1.0);
        float x0 = floor(fx), y0 = floor(fy), ax = fx - x0, ay = fy - y0;
        int j0 = int(x0), i0 = int(y0), j1 = min(j0 + 1, uAtlas.x - 1), i1 = min(i0 + 1, uAtlas.y - 1);
        ivec2 taps[4] = ivec2[4](ivec2(j0, i0), ivec2(j1, i0), ivec2(j0, i1), ivec2(j1, i1));
        float w[4] = float[4]((1.0 - ax) * (1.0 - ay), ax * (1.0 - ay), (1.0 - ax) * ay, ax * ay);
        vec3 acc = vec3(0.0), L[N2];
        float ws = 0.0;
        for (int n = 0; n < 4; n++) {
          int k = texelFetch(uCluster, taps[n], 0).r;
          if (k < 0 || w[n] <= 0.0) continue;
          texelL(taps[n], k, L);
          #ifdef DIRECTIONAL
          acc += w[n] * irradiance(nd, L);
          ws += w[n];
          continue;
          #endif
          vec3 p = uPerPixel ? vPos : texelFetch(uPoint, taps[n], 0).xyz;
          vec3 nn = normalize(uPerPixel ? vN : texelFetch(uNormal, taps[n], 0).xyz);
          acc += w[n] * exitRadiance(nn, normalize(cameraPosition - p), texelFetch(uAlbedo, taps[n], 0).rgb,
                                     texelFetch(uLobe, taps[n], 0), texelFetch(uF0, taps[n], 0), L);
          ws += w[n];
        }
        vec3 e = ws > 0.0 ? acc / ws : vec3(0.0);
        #ifdef DIRECTIONAL
        e *= uColor * (uHasMap ? texture(uMap, vUv).rgb : vec3(1.0));
        #endif
        fragColor = vec4(srgb(exposure * e), 1.0);
      }`,
  });
  material.name = mesh.material.name;
  return material;
}

/**
 * Directional mode's inputs from the glTF material three.js loaded (before it is replaced): the
 * normal map (bilinear, no mipmaps: prtkit's sampling), normalScale, the base colour and its
 * texture; the TANGENT and TEXCOORD_2 attributes.  Returns the DIRECTIONAL define.
 */
function directionalInputs(mesh, prt, uniforms) {
  if (!prt.info.directional) throw new Error('shade=directional needs an export with extras.prtkit.directional (prtkit export --directional)');
  const g = mesh.geometry, m = mesh.material, blank = nearest(floatTexture(new Float32Array(4), 1, 1, 4));
  const nm = m.normalMap || null;
  if (nm) {
    if (!g.getAttribute('tangent') || !g.getAttribute('uv2')) throw new Error('directional export without TANGENT / TEXCOORD_2');
    nm.minFilter = nm.magFilter = THREE.LinearFilter; nm.generateMipmaps = false; nm.needsUpdate = true;
  }
  // three's GLTFLoader gives normalScale (s, s) with the file's TANGENT (it negates y only without one)
  g.setAttribute('prtTangent', g.getAttribute('tangent') || new THREE.Float32BufferAttribute(new Float32Array(4 * g.getAttribute('position').count), 4));
  g.setAttribute('prtNormalUv', g.getAttribute('uv2') || g.getAttribute('uv1'));
  g.setAttribute('prtUv', g.getAttribute('uv') || g.getAttribute('uv1'));
  const color = m.color ? new THREE.Vector3(m.color.r, m.color.g, m.color.b) : new THREE.Vector3(1, 1, 1);
  Object.assign(uniforms, { uNormalMap: { value: nm || blank }, uHasNormalMap: { value: !!nm },
    uNormalScale: { value: nm ? m.normalScale.x : 1 }, uColor: { value: color },
    uMap: { value: m.map || blank }, uHasMap: { value: !!m.map } });
  return { DIRECTIONAL: 1 };
}

/** The page for glossy exports (main.js hands over): lighting JSON, yaw about +Y, lobe=texel,
 *  shade=directional (the per-pixel normal map and the cosine lobe). */
export async function glossyPage(renderer, gltf, meshes, { q, state, setupCamera }) {
  const prt = await loadGlossyData(gltf, meshes[0]);
  const table = createGlossyTable(prt), perPixel = q.get('lobe') !== 'texel', directional = q.get('shade') === 'directional';
  const light = await (await fetch(q.get('light') || 'light.json')).json();
  const texel = prt.info.sample_layout === 'texel', exposure = +(q.get('exposure') || 1);
  meshes.forEach((m) => { m.material = texel ? createGlossyTexelMaterial(m, prt, { exposure, table, perPixel, directional })
    : createGlossyVertexMaterial(m, prt, { exposure, table }); });
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  const { camera, controls } = setupCamera(renderer, meshes[0]);
  const order = prt.info.order, l = lightFromJson(light, order), rot = new SHRotator(order);
  const R = new THREE.Matrix3(), M = new THREE.Matrix4();
  R.setFromMatrix4(M.makeRotationY(+(q.get('yaw') || 0)));
  updateGlossyTable(table, prt, rot.rotate(l, R));
  const render = () => renderer.render(scene, camera);
  render();
  controls.addEventListener('change', render);
  document.getElementById('info').textContent = `glossy ${prt.info.brdf.model}${prt.info.brdf.per_row ? ' (per-row glTF lobes)' : ''}, ` +
    `K=${prt.info.clusters} P=${prt.info.components} order=${order}, ` +
    (directional ? 'directional (normal map per pixel, cosine lobe)' : `lobe per ${texel ? (perPixel ? 'pixel' : 'texel') : 'vertex'}`);
  Object.assign(state, { ready: true, camera, renderer, glossy: prt.info.brdf.model, directional,
    cameraWorld: camera.matrixWorld.toArray(), projectionInverse: camera.projectionMatrixInverse.toArray() });
}
