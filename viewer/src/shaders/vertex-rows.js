// Chunks of the mesh shaders of vertex-row bundles.  Per vertex, the transferred irradiance
// E = T_p . l (one value per colour channel, before albedo) is formed in the vertex shader,
// either from the CPCA table (Sloan et al. 2003: E_p = t_k,0 + sum_j w_p,j t_k,j with
// t_k,j = basis_k,j . l computed per frame on the CPU), from a raw transfer texture (T_p . l),
// or taken from the server's frame (cube-map bundles: the 'irradiance' attribute).  Glossy
// bundles form the transferred radiance L_p = M_p l and evaluate a Phong lobe, per vertex (as
// prtkit.render) or per pixel.  The fragment shader multiplies E by the pixel's material albedo.
import { chunk } from './compose.js';
import { dataFetch, modeUniform, lighting, rawData, rawTransfer, cpcaTable, shBasis, errorColour, fragmentOutput,
  toneMap, exposure, materialEmission } from './common.js';
import { vertexRowEmission } from './emission.js';
import { phongLobe, ggxLobe } from './lobes.js';

export { phongLobe } from './lobes.js';

// ---------------------------------------------------------------- vertex stage
export const vertexIO = chunk('vertex-row vertex IO', {
  uses: [vertexRowEmission],   // the emitters' constant light per row (shaders/emission.js)
  decl: /* glsl */ `
in vec3 position;
in vec3 albedo;
in vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
out vec3 vE;                   // transferred irradiance (glossy per vertex: exit radiance)
out vec3 vE2;                  // error mode: the raw transfer's E
out vec3 vAlbedo;
out vec2 vUv;`,
  main: /* glsl */ `
  int v = gl_VertexID;
  vE = vec3(0.0);
  vE2 = vec3(0.0);`,
  tail: /* glsl */ `
  vAlbedo = albedo;
  vUv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);`,
});

const cpcaVertexData = chunk('CPCA vertex data', {
  uses: [cpcaTable],
  decl: /* glsl */ `
uniform usampler2D uCluster;   // R32UI: cluster id per vertex
uniform sampler2D uWeights;    // RGBA32F: P weights per vertex, 4 per texel`,
});

/** The CPCA reconstruction of one vertex from a per-cluster table and its np weights: the sky's
 * transfer (uTable, uWeights, P) and the sun's bounce part (uBounceTable, uBounceWeights, PB). */
export const cpcaSum = chunk('CPCA sum', {
  uses: [dataFetch],
  fn: /* glsl */ `
vec3 cpcaSum(sampler2D table, sampler2D weights, int v, int k, int np) {
  int base = k * (np + 1);
  vec3 e = texelFetch(table, at(base), 0).rgb;
  for (int j = 0; j < np; j++) e += fetch4(weights, v * np + j) * texelFetch(table, at(base + 1 + j), 0).rgb;
  return e;
}`,
});

/** CPCA mode (and the error mode's compressed side): E from the per-cluster table. */
export const cpcaIrradiance = chunk('CPCA irradiance', {
  uses: [dataFetch, cpcaVertexData, cpcaSum, modeUniform],
  fn: /* glsl */ `
int clusterId(int v) { return int(texelFetch(uCluster, at(v), 0).r); }
vec3 cpcaE(int v) { return cpcaSum(uTable, uWeights, v, clusterId(v), P); }`,
  main: '  if (uMode == 0 || uMode == 2) vE = cpcaE(v);',
});

/** Raw, direct and unshadowed modes: E = T_p . l from the mode's transfer texture. */
export const rawIrradiance = chunk('raw irradiance', {
  uses: [rawTransfer, modeUniform],
  main: '  if (uMode == 1) vE = rawE(v);',
});

/** Error mode: the raw transfer's E next to the CPCA one. */
export const errorIrradiance = chunk('error irradiance', {
  uses: [rawTransfer, modeUniform],
  main: '  if (uMode == 2) vE2 = rawE(v);',
});

/** Cube-map bundles: E = T_p . l(R) from the server (pixelbasis.js), as a vertex attribute. */
export const serverIrradiance = chunk('server irradiance', {
  decl: 'in vec3 irradiance;            // cube-map bundles: T_p . l(R) from the server (pixelbasis.js)',
  main: '  vE = irradiance;',
});

const glossyCpca = /* glsl */ `
  if (uMode == 0) {  // CPCA: per-cluster tables (M_k,j l) built on the CPU each frame
    int base = k * (P + 1);
    vec3 L = texelFetch(uTable, at(base * N2 + i), 0).rgb;
    for (int j = 0; j < P; j++) L += fetch4(uWeights, v * P + j) * texelFetch(uTable, at((base + 1 + j) * N2 + i), 0).rgb;
    return L;
  }`;

/** Transferred incident radiance coefficient i (rgb) of vertex v, L_p = M_p l (k: its cluster). */
function glossyTransfer(cpca) {
  return chunk(`glossy transfer${cpca ? ' (CPCA)' : ''}`, {
    uses: [dataFetch, lighting, rawData, modeUniform, ...(cpca ? [cpcaVertexData] : [])],
    fn: /* glsl */ `
int clusterOf(int v) { return ${cpca ? 'int(texelFetch(uCluster, at(v), 0).r)' : '0'}; }
vec3 glossyL(int v, int i, int k) {${cpca ? glossyCpca : ''}
  vec3 L = vec3(0.0);  // raw matrices M_p[c][i][j]
  for (int j = 0; j < N2; j++) {
    if (uC == 1) L += fetch4(uRaw, (v * N2 + i) * N2 + j) * uLight[j];
    else L += vec3(fetch4(uRaw, ((v * 3 + 0) * N2 + i) * N2 + j), fetch4(uRaw, ((v * 3 + 1) * N2 + i) * N2 + j),
                   fetch4(uRaw, ((v * 3 + 2) * N2 + i) * N2 + j)) * uLight[j];
  }
  return L;
}`,
  });
}

const glossyExit = /* glsl */ `
// Exit radiance toward the eye (prtkit.relight.glossy_exit_radiance).  Phong:
// albedo (d(n) . L) + k_s (s(r) . L), r = 2 (n.v) n - v, no specular when n.v <= 0.  GGX (uGgx):
// the vertex's own lobe (shaders/lobes.js ggxExit; uGgxRows: (j, f, w_d) and F0 of each row).
vec3 glossyExit(int v) {
  vec3 n = normalize(normal), vd = normalize(uCamPos - position);
  if (uGgx) {
    int kc = clusterOf(v);
    float Lf[3 * N2];
    for (int i = 0; i < N2; i++) {
      vec3 L = glossyL(v, i, kc);
      Lf[3 * i] = L.r; Lf[3 * i + 1] = L.g; Lf[3 * i + 2] = L.b;
    }
    return ggxExit(n, vd, albedo, texelFetch(uGgxRows, at(2 * v), 0).xyz, texelFetch(uGgxRows, at(2 * v + 1), 0).xyz, Lf);
  }
  float cv = dot(n, vd);
  float yn[N2], yr[N2];
  shBasis(n, yn);
  shBasis(normalize(2.0 * cv * n - vd), yr);
  int k = clusterOf(v);
  vec3 irr = vec3(0.0), spec = vec3(0.0);
  for (int l = 0; l < ORDER; l++) {
    for (int i = l * l; i < (l + 1) * (l + 1); i++) {
      vec3 L = glossyL(v, i, k);
      irr += uCosA[l] * yn[i] * L;
      spec += uPhongA[l] * yr[i] * L;
    }
  }
  return (uDiffuse ? albedo * irr : vec3(0.0)) + (cv > 0.0 ? uKs * spec : vec3(0.0));
}`;

const glossyMain = /* glsl */ `
  if (uPerPixel) {
    // Per-pixel lobe: hand L_p to the rasteriser, evaluate the BRDF in the fragment shader.
    int k = clusterOf(v);
    float Lf[4 * NV];
    for (int i = 0; i < N2; i++) {
      vec3 L = glossyL(v, i, k);
      Lf[3 * i] = L.r; Lf[3 * i + 1] = L.g; Lf[3 * i + 2] = L.b;
    }
    for (int i = 3 * N2; i < 4 * NV; i++) Lf[i] = 0.0;
    for (int q = 0; q < NV; q++) vL[q] = vec4(Lf[4 * q], Lf[4 * q + 1], Lf[4 * q + 2], Lf[4 * q + 3]);
  } else {
    vE = glossyExit(v);
    for (int q = 0; q < NV; q++) vL[q] = vec4(0.0);
  }
  vPos = position;
  vN = normal;`;

/** Glossy bundles, vertex stage: the exit radiance per vertex, or L_p for the per-pixel lobe. */
export function glossyVertex(cpca) {
  return chunk(`glossy vertex${cpca ? ' (CPCA)' : ''}`, {
    uses: [glossyTransfer(cpca), shBasis, phongLobe, ggxLobe],
    decl: /* glsl */ `
uniform sampler2D uGgxRows;    // RGBA32F, 2 texels per row: (j, f, w_d, 0), (F0, 0) (view/glossy.py ggx_rows)
in vec3 normal;
out vec4 vL[NV];               // per-pixel glossy: L_p packed, coefficient i channel c at 3i+c
out vec3 vPos;
out vec3 vN;`,
    fn: glossyExit,
    main: glossyMain,
  });
}

// ---------------------------------------------------------------- fragment stage
export const fragmentIO = chunk('vertex-row fragment IO', {
  decl: /* glsl */ `
in vec3 vE;
in vec3 vE2;
in vec3 vAlbedo;
in vec2 vUv;`,
});

/** Error mode: the relative error of the CPCA E against the raw transfer's, as a heat map. */
export const errorHeat = chunk('vertex-row error heat map', {
  uses: [errorColour, modeUniform],
  main: '  if (uMode == 2) { fragColor = errorColour(vE, vE2); return; }',
});

const glossyPixel = /* glsl */ `
// Per-pixel Phong response (prtkit.relight.response): the interpolated transferred radiance L,
// the interpolated normal n, the view vector v and the mirror direction r = 2 (n.v) n - v.
vec3 glossyPixel() {
  vec3 n = normalize(vN), vd = normalize(uCamPos - vPos);
  float cv = dot(n, vd);
  float yn[N2], yr[N2];
  shBasis(n, yn);
  shBasis(normalize(2.0 * cv * n - vd), yr);
  float Lf[4 * NV];
  for (int q = 0; q < NV; q++) {
    Lf[4 * q] = vL[q].x; Lf[4 * q + 1] = vL[q].y; Lf[4 * q + 2] = vL[q].z; Lf[4 * q + 3] = vL[q].w;
  }
  vec3 irr = vec3(0.0), spec = vec3(0.0);
  for (int l = 0; l < ORDER; l++) {
    for (int i = l * l; i < (l + 1) * (l + 1); i++) {
      vec3 L = vec3(Lf[3 * i], Lf[3 * i + 1], Lf[3 * i + 2]);
      irr += uCosA[l] * yn[i] * L;
      spec += uPhongA[l] * yr[i] * L;
    }
  }
  return (uDiffuse ? vAlbedo * irr : vec3(0.0)) + (cv > 0.0 ? uKs * spec : vec3(0.0));
}`;

/**
 * Glossy bundles, fragment stage: the per-pixel lobe when it is on (vE is exit radiance else).
 * vE holds the emitters' constant light albedo x emission of the rows either way (shaders/
 * emission.js: the lobe's L_p goes through vL), and an emitter adds its own L_e.
 */
export const glossyFragment = chunk('glossy fragment', {
  uses: [shBasis, phongLobe, toneMap, exposure, fragmentOutput, materialEmission],
  decl: /* glsl */ `
in vec4 vL[NV];
in vec3 vPos;
in vec3 vN;`,
  fn: glossyPixel,
  main: /* glsl */ `
  if (uPerPixel) {
    fragColor = vec4(srgbEncode(toneMap((glossyPixel() + vE + materialEmission()) * uExposure)), 1.0);
    return;
  }`,
});
