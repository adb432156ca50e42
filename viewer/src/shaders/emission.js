// The constant light of emissive surfaces, per row (prtkit.baking.emission): the bundle array
// `emission` (R x 3, linear, in the transfer's units: before the row's albedo) is added to the
// transferred irradiance of every row whatever the lighting, so a pixel shows
//     B = albedo x (T . l + emission) + L_e
// (L_e, the emitter's own radiance, is the material's: shaders/common.js materialEmission), as
// prtkit.render adds it to the row values before they are interpolated (vertex rows) or filtered
// through the lightmap stencil (texel rows).  materials.js attachMaterialData uploads `emission`
// as a row-indexed RGBA32F data texture (rgb = the term) and turns uHasRowEmission on; the error
// mode compares the transfer alone and leaves it out.  Glossy bundles shade exit radiance (the
// albedo inside the BRDF), so their term is uploaded already multiplied by the row's albedo,
// albedo x emission (prtkit.relight.terms.emission_exit_radiance), and added the same way.
import { chunk } from './compose.js';
import { dataFetch, modeUniform } from './common.js';

const rowEmissionData = chunk('row emission data', {
  uses: [dataFetch],
  decl: /* glsl */ `
uniform bool uHasRowEmission;  // the bundle has emitters: add their constant light
uniform sampler2D uRowEmission;  // RGBA32F, one texel per row: rgb = emission (before albedo)`,
});

/** Vertex rows: vE += emission of the vertex's row (after every mode's main, before the tails). */
export const vertexRowEmission = chunk('vertex row emission', {
  uses: [rowEmissionData, modeUniform],
  tail: '  if (uHasRowEmission && uMode != 2) vE += texelFetch(uRowEmission, at(v), 0).rgb;',
});

/** Texel rows: E += the emission filtered by the pixel's stencil (t, w), covered texels renormalised. */
export const texelRowEmission = chunk('texel row emission', {
  uses: [rowEmissionData],
  decl: 'uniform isampler2D uRowIndexMap;  // R32I atlas: row of each texel after the gutter dilation, -1 none',
  fn: /* glsl */ `
// The same bilinear as the transfer's (texel-rows.js exitLookup): empty texels dropped, the other
// weights renormalised, 0 when all four are empty.
vec3 texelEmission(ivec2 t[4], float w[4]) {
  vec3 acc = vec3(0.0);
  float ws = 0.0;
  for (int n = 0; n < 4; n++) {
    int r = texelFetch(uRowIndexMap, t[n], 0).r;
    if (r < 0 || w[n] <= 0.0) continue;
    acc += w[n] * texelFetch(uRowEmission, at(r), 0).rgb;
    ws += w[n];
  }
  return ws > 0.0 ? acc / ws : vec3(0.0);
}`,
  tail: '  if (uHasRowEmission) E += texelEmission(t, w);',
});
