// The directional option of glossy SH texel bundles (scenes/sh-texel-glossy.js): the normal map
// applied per pixel to the incident radiance of the lightmap texels, as prtkit.render.directional.
// Each texel holds L = M_r l (the radiance arriving there, SH, world frame: texel-glossy.js
// texelL); a pixel with shading normal n_s shows
//     albedo(pixel) x E(n_s),   E(n) = sum_l A_l sum_m c_lm y_lm(n),   c = the stencil's filter of L
// with A_l the clamped cosine's zonal weights over pi (1, 2/3, 1/4, 0, -1/24, ...: uCosA, the
// Funk-Hecke factors of prtkit.render.directional.cosine_zonal), the stencil's empty texels dropped
// and its weights renormalised.  n_s is the normal map's (prtkit.mesh.normal_maps, glTF 2.0
// normalTexture): the map's linear code c at the normal-map UV (bilinear, level 0),
// n_t = normalize((2 c_xy - 1) scale, 2 c_z - 1), N the interpolated vertex normal normalised, T the
// interpolated corner tangent made perpendicular to N, B = w (N x T) with w the sign of the
// interpolated handedness, n_s = normalize(n_t,x T + n_t,y B + n_t,z N); N where the material has
// no normal map or the frame degenerates.  The corners' tangents come unindexed (each face corner
// its own: MikkTSpace splits them) from view/directional.py.
import { chunk } from './compose.js';
import { shBasis, materialAlbedo } from './common.js';
import { texelIncident } from './texel-glossy.js';
import { phongLobe } from './lobes.js';

/** Vertex stage: the corner tangent (T, w) and the normal map's UV (v up) through. */
export const directionalVertex = chunk('directional vertex', {
  decl: /* glsl */ `
in vec4 tangent;               // corner tangent, w = handedness (view/directional.py corner_tangents)
in vec2 normalUv;              // the normal map's texture coordinates (normal_uvs, v up)
out vec4 vTangent;
out vec2 vNuv;`,
  tail: /* glsl */ `
  vTangent = tangent;
  vNuv = normalUv;`,
});

/** Fragment stage: with uDirectional, E = albedo x E(n_s) replaces the BRDF's exit radiance. */
export const directionalTexel = chunk('directional texel', {
  uses: [texelIncident, shBasis, phongLobe, materialAlbedo],
  decl: /* glsl */ `
in vec4 vTangent;
in vec2 vNuv;
uniform bool uDirectional;     // the "directional (per-pixel normal map)" box
uniform sampler2D uNormalTex;  // RGBA8 linear normal map of the material (bilinear, no mipmaps)
uniform bool uHasNormalTex;
uniform float uNormalScale;    // glTF normalTexture.scale`,
  fn: /* glsl */ `
vec3 shadingNormal() {
  vec3 N = normalize(vN);
  if (!uHasNormalTex) return N;
  vec3 c = texture(uNormalTex, vec2(vNuv.x, 1.0 - vNuv.y)).rgb;
  vec3 nt = vec3((2.0 * c.xy - 1.0) * uNormalScale, 2.0 * c.z - 1.0);
  float ntl = length(nt);
  vec3 t = vTangent.xyz - dot(N, vTangent.xyz) * N;
  float tl = length(t);
  if (!(ntl > 1e-12) || !(tl > 0.0)) return N;
  nt /= ntl;
  t /= tl;
  vec3 bt = (vTangent.w < 0.0 ? -1.0 : 1.0) * cross(N, t);
  vec3 s = nt.x * t + nt.y * bt + nt.z * N;
  float sl = length(s);
  return sl > 0.0 ? s / sl : N;
}
vec3 directionalE(ivec2 t[4], float w[4]) {
  float yn[N2], Lf[3 * N2];
  shBasis(shadingNormal(), yn);
  vec3 acc = vec3(0.0);
  float ws = 0.0;
  for (int k = 0; k < 4; k++) {
    if (texelFetch(uIndexMap, t[k], 0).r < 0 || w[k] <= 0.0) continue;
    texelL(t[k], Lf);
    vec3 e = vec3(0.0);
    for (int l = 0; l < ORDER; l++) {
      for (int i = l * l; i < (l + 1) * (l + 1); i++) e += uCosA[l] * yn[i] * vec3(Lf[3 * i], Lf[3 * i + 1], Lf[3 * i + 2]);
    }
    acc += w[k] * e;
    ws += w[k];
  }
  return ws > 0.0 ? acc / ws : vec3(0.0);
}`,
  main: '  if (uDirectional) E = materialAlbedo() * directionalE(t, w);',
});
