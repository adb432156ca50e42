// Chunks of the shaders of glossy texel bundles (scenes/sh-texel-glossy.js).  Each lightmap texel
// holds the transferred incident radiance of its row, L_r = M_r l (n2 SH coefficients per colour
// channel, world frame: self-shadowed, interreflected as baked), so the view-dependent BRDF can be
// applied where the view is known.  Two recipes, both over the 4 texels of the lightmap stencil
// (texel-rows.js `stencil`: empty texels dropped, weights renormalised):
//
//  * per pixel (default, the physically right one): each texel's L, albedo and lobe seen with the
//    pixel's own interpolated normal n and toward the eye from the pixel's own world position p
//    (v = normalize(eye - p)), then filtered: the view-dependent part follows the screen, not the
//    lightmap, so a highlight is as sharp as the pixels.
//  * per texel ("glossy lobe per pixel" off): each texel's exit radiance toward the eye from its
//    own sample point, with its own normal, then filtered: exactly prtkit.render's recipe
//    (prtkit.relight.glossy_exit_radiance per row, then the stencil).
//
// Both evaluate prtkit.relight's BRDF.  Phong: L_o = albedo (d(n) . L) + k_s (s(r) . L) with d the
// clamped cosine over pi around n and s the normalised Phong lobe around the mirror direction
// r = 2 (n.v) n - v (zonal coefficients from the server).  GGX (one BRDF, or each row's glTF
// roughness / metallic, prtkit.brdf.per_row): L_o = albedo w_d (d(n) . L) + F0 (s_F0 . L) + (s_1 . L)
// with the local Kautz table [c_F0, c_1] of the row's roughness at the view's elevation (linear in
// elevation and between roughness nodes: prtkit.brdf.table) rotated to the world frame
// [t, n x t, n], t the view projected on the tangent plane, by ZYZ Euler angles and the fixed
// quarter turn (prtkit.brdf.vertex_rotation).  No specular when n.v <= 0.
//
// L per texel comes from the CPCA table (uMode 0: L_i = t_k,0,i + sum_j w_j t_k,j,i with the texel's
// own cluster k, table of cpca.js's glossy layout) or from the raw-mode atlas pass (uMode 1: the
// pass below writes 4 of the 3 n2 floats per tile of the exit target, NL tiles).
import { chunk } from './compose.js';
import { dataFetch, modeUniform, lighting, rawData, cpcaTable, shBasis, fragmentOutput } from './common.js';
import { phongLobe, ggxLobe } from './lobes.js';

/** Vertex stage: the world position and normal for the per-pixel lobe (lightmapVertex does the rest). */
export const glossyTexelVertex = chunk('glossy texel vertex', {
  decl: /* glsl */ `
in vec3 normal;
out vec3 vPos;
out vec3 vN;`,
  tail: /* glsl */ `
  vPos = position;
  vN = normal;`,
});

export const texelIncident = chunk('texel incident radiance', {
  uses: [dataFetch, cpcaTable, modeUniform],
  decl: /* glsl */ `
uniform isampler2D uIndexMap;        // R32I atlas: row of each texel (dilated), -1 empty
uniform isampler2D uClusterMap;      // R32I atlas: cluster id of the texel's row (CPCA), -1 empty
uniform sampler2DArray uWeightMap;   // RGBA32F atlas layers: CPCA weights 4q..4q+3 in layer q
uniform sampler2D uIncident;         // raw mode: L of the texel's row, floats 4q..4q+3 in tile q
uniform int uGrid;                   // tiles per row of uIncident
uniform sampler2DArray uSurface;     // layers: sample position, sample normal, albedo of the row,
                                     // GGX (j, f, w_d) and F0 of the row (view/glossy.py ggx_rows)`,
  fn: /* glsl */ `
// L = M_r l of texel t, packed: coefficient i, channel c at 3i + c.
void texelL(ivec2 t, out float Lf[3 * N2]) {
  if (uMode == 0) {
    int k = texelFetch(uClusterMap, t, 0).r;
    int base = k * (P + 1);
    float wj[P + 1];
    for (int j = 0; j < P; j++) wj[j] = texelFetch(uWeightMap, ivec3(t, j >> 2), 0)[j & 3];
    for (int i = 0; i < N2; i++) {
      vec3 L = texelFetch(uTable, at(base * N2 + i), 0).rgb;
      for (int j = 0; j < P; j++) L += wj[j] * texelFetch(uTable, at((base + 1 + j) * N2 + i), 0).rgb;
      Lf[3 * i] = L.r; Lf[3 * i + 1] = L.g; Lf[3 * i + 2] = L.b;
    }
    return;
  }
  for (int q = 0; q < (3 * N2 + 3) / 4; q++) {
    vec4 s = texelFetch(uIncident, t + ivec2((q % uGrid) * uAtlas.x, (q / uGrid) * uAtlas.y), 0);
    for (int c = 0; c < 4; c++) if (4 * q + c < 3 * N2) Lf[4 * q + c] = s[c];
  }
}`,
});

const texelPhong = chunk('texel Phong exit', {
  uses: [shBasis, phongLobe],
  fn: /* glsl */ `
// prtkit.relight.glossy_exit_radiance (Phong) of radiance L at normal n toward view vd.
vec3 phongExit(vec3 n, vec3 vd, vec3 albedo, float Lf[3 * N2]) {
  float cv = dot(n, vd);
  float yn[N2], yr[N2];
  shBasis(n, yn);
  shBasis(normalize(2.0 * cv * n - vd), yr);
  vec3 irr = vec3(0.0), spec = vec3(0.0);
  for (int l = 0; l < ORDER; l++) {
    for (int i = l * l; i < (l + 1) * (l + 1); i++) {
      vec3 L = vec3(Lf[3 * i], Lf[3 * i + 1], Lf[3 * i + 2]);
      irr += uCosA[l] * yn[i] * L;
      spec += uPhongA[l] * yr[i] * L;
    }
  }
  return (uDiffuse ? albedo * irr : vec3(0.0)) + (cv > 0.0 ? uKs * spec : vec3(0.0));
}`,
});

/** Fragment stage: E = exit radiance (albedo inside the BRDF), per pixel or per texel. */
export const glossyTexel = chunk('glossy texel exit', {
  uses: [texelIncident, texelPhong, ggxLobe],
  decl: /* glsl */ `
in vec3 vPos;
in vec3 vN;`,
  fn: /* glsl */ `
vec3 glossyTexelExit(ivec2 t[4], float w[4]) {
  float Lf[3 * N2];
  vec3 acc = vec3(0.0);
  float ws = 0.0;
  for (int n = 0; n < 4; n++) {
    if (texelFetch(uIndexMap, t[n], 0).r < 0 || w[n] <= 0.0) continue;
    texelL(t[n], Lf);
    vec3 a = texelFetch(uSurface, ivec3(t[n], 2), 0).rgb;
    // per pixel: the pixel's normal and point; per texel (prtkit.render): the texel's own
    vec3 p = uPerPixel ? vPos : texelFetch(uSurface, ivec3(t[n], 0), 0).xyz;
    vec3 nn = normalize(uPerPixel ? vN : texelFetch(uSurface, ivec3(t[n], 1), 0).xyz);
    vec3 vd = normalize(uCamPos - p);
    acc += w[n] * (uGgx ? ggxExit(nn, vd, a, texelFetch(uSurface, ivec3(t[n], 3), 0).xyz, texelFetch(uSurface, ivec3(t[n], 4), 0).xyz, Lf)
                        : phongExit(nn, vd, a, Lf));
    ws += w[n];
  }
  return ws > 0.0 ? acc / ws : vec3(0.0);
}`,
  main: '  E = glossyTexelExit(t, w);',
});

// ---------------------------------------------------------------- the raw-mode atlas pass
// One fragment per texel and tile q writes floats 4q..4q+3 of L = M_r l of the texel's row r
// (raw matrices M_r[c][i][j] in uRaw, one channel shared by RGB when uC == 1).
export const glossyPassFragment = chunk('glossy atlas pass fragment', {
  uses: [dataFetch, lighting, rawData, fragmentOutput],
  decl: /* glsl */ `
uniform isampler2D uIndexMap;  // R32I atlas: row of each texel, -1 none
uniform int uGrid;             // tiles per row of the target
uniform ivec2 uTile;           // atlas width, height`,
  main: /* glsl */ `
  ivec2 px = ivec2(gl_FragCoord.xy), tile = px / uTile;
  int q = tile.y * uGrid + tile.x;
  int r = texelFetch(uIndexMap, px - tile * uTile, 0).r;
  vec4 out4 = vec4(0.0);        // (a fragment output takes constant indices only)
  if (r >= 0 && q < NL) {
    for (int c4 = 0; c4 < 4; c4++) {
      int idx = 4 * q + c4;
      if (idx >= 3 * N2) break;
      int i = idx / 3, c = idx - 3 * i, m = uC == 1 ? 0 : c;
      float s = 0.0;
      for (int j = 0; j < N2; j++) s += fetch4(uRaw, ((r * uC + m) * N2 + i) * N2 + j) * uLight[j][c];
      out4[c4] = s;
    }
  }
  fragColor = out4;`,
});
