// Chunks every bundle kind shares: precision, data-texture addressing, the SH basis, the
// material albedo, the tone map and sRGB encoding of prtkit.render, and the error heat scale.
//
// Per-row data live in 2D float/uint textures addressed by an integer index (gl_VertexID, the
// index value of indexed draws, or a texel's row) wrapped to rows of TEX_W texels, so there is
// no 1D-texture or attribute limit on the row count.
import { chunk } from './compose.js';

export const TEX_W = 4096;

export const PRECISION = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp usampler2D;
`;

/** Texel bundles also read integer atlases and texture arrays. */
export const TEXEL_PRECISION = /* glsl */ `${PRECISION}precision highp isampler2D;
precision highp sampler2DArray;
`;

export const dataFetch = chunk('data fetch', {
  fn: /* glsl */ `
ivec2 at(int i) { return ivec2(i % TEX_W, i / TEX_W); }
float fetch4(sampler2D t, int i) { return texelFetch(t, at(i >> 2), 0)[i & 3]; }`,
});

export const modeUniform = chunk('mode', {
  decl: 'uniform int uMode;             // 0 CPCA, 1 raw transfer / exit map / server frame, 2 error',
});

export const lighting = chunk('lighting', {
  decl: 'uniform vec3 uLight[N2];       // rotated lighting coefficients (rgb)',
});

export const fragmentOutput = chunk('fragment output', { decl: 'out vec4 fragColor;' });

export const shBasis = chunk('SH basis', {
  fn: /* glsl */ `
// Real SH basis (prtkit convention: orthonormal, +Z pole, no Condon-Shortley phase), the same
// recurrence as prtkit.sh.basis: Ptilde_l^m(z) times Re/Im (x + i y)^m.
void shBasis(vec3 d, out float y[N2]) {
  float cm = 1.0, sm = 0.0, pmm = 0.28209479177387814;
  for (int m = 0; m < ORDER; m++) {
    if (m > 0) {
      float c = d.x * cm - d.y * sm;
      sm = d.x * sm + d.y * cm;
      cm = c;
      pmm *= sqrt(float(2 * m + 1) / float(2 * m));
    }
    float p0 = pmm, p1 = 0.0;
    for (int l = m; l < ORDER; l++) {
      float p;
      if (l == m) p = p0;
      else if (l == m + 1) { p1 = sqrt(float(2 * m + 3)) * d.z * p0; p = p1; }
      else {
        float fl = float(l), fm = float(m);
        float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
        float b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) / (4.0 * (fl - 1.0) * (fl - 1.0) - 1.0));
        float p2 = a * (d.z * p1 - b * p0);
        p0 = p1; p1 = p2; p = p2;
      }
      int i = l * (l + 1);
      if (m == 0) y[i] = p;
      else { y[i + m] = 1.4142135623730951 * p * cm; y[i - m] = 1.4142135623730951 * p * sm; }
    }
  }
}`,
});

export const toneMap = chunk('tone map', {
  decl: 'uniform int uToneMap;          // 0 linear, 1 reinhard, 2 aces',
  fn: /* glsl */ `
// Tone maps of prtkit.render, applied per channel to exposure-scaled linear radiance, then the
// sRGB transfer function (IEC 61966-2-1).
vec3 toneMap(vec3 x) {
  x = max(x, vec3(0.0));
  if (uToneMap == 1) return x / (1.0 + x);
  if (uToneMap == 2) {  // ACES filmic fit (Narkowicz 2015)
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  }
  return clamp(x, 0.0, 1.0);
}
vec3 srgbEncode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}`,
});

export const exposure = chunk('exposure', { decl: 'uniform float uExposure;       // linear multiplier 2^EV' });

// The albedo of a pixel is that of its own material (materials.js: one draw group, and one
// material sharing every PRT uniform, per bundle material): base colour factor x sRGB texture at
// the interpolated UV (decoded to linear by the sampler before filtering) x interpolated vertex
// colour (all 1 when the bundle has none, or a legacy bundle's per-vertex albedo when it has no
// texture).  Needs the varyings vUv and vAlbedo.
export const materialUniforms = chunk('material uniforms', {
  decl: /* glsl */ `
uniform sampler2D uAlbedoTex;  // SRGB8_ALPHA8: decoded to linear by the sampler (material's wrap modes); A = coverage
uniform bool uHasTex;
uniform vec3 uBaseColor;       // material base colour factor, linear (1 for legacy bundles)
uniform int uAlphaMode;        // glTF alphaMode: 0 OPAQUE, 1 MASK, 2 BLEND (drawn opaque, as prtkit.render)
uniform float uAlpha;          // baseColorFactor.a
uniform float uAlphaCutoff;    // MASK: alphaCutoff`,
  fn: /* glsl */ `
vec4 materialTexel() { return uHasTex ? texture(uAlbedoTex, vec2(vUv.x, 1.0 - vUv.y)) : vec4(1.0); }`,
});

// glTF 2.0 alphaMode MASK: a fragment whose coverage baseColorFactor.a x T.a(uv) (the texture's
// alpha is linear) is below alphaCutoff is discarded, so the surface behind it shows (prtkit.mesh.alpha,
// prtkit.render.cutout).  BLEND is drawn opaque (no sorting of transparent layers), as on the CPU.
export const alphaMask = chunk('alpha mask', {
  uses: [materialUniforms],
  fn: /* glsl */ `
void discardMasked() {
  if (uAlphaMode == 1 && uAlpha * materialTexel().a < uAlphaCutoff) discard;
}`,
});

/** Glossy bundles (the albedo is inside their BRDF): a MASK material's holes are discarded first. */
export const maskDiscard = chunk('mask discard', {
  uses: [alphaMask],
  main: '  discardMasked();',
});

export const materialAlbedo = chunk('material albedo', {
  uses: [materialUniforms, alphaMask],
  fn: /* glsl */ `
vec3 materialAlbedo() {
  discardMasked();
  return uBaseColor * materialTexel().rgb * vAlbedo;
}`,
});

// The emitter's own radiance L_e = emissive (factor x strength, linear) x the sRGB emissive texture
// at the base-colour UV, with the base-colour wrap modes (prtkit.mesh.emission); 0 off emitters.
export const materialEmission = chunk('material emission', {
  decl: /* glsl */ `
uniform vec3 uEmissive;        // emitted radiance factor x strength, linear (0: not an emitter)
uniform sampler2D uEmissiveTex;  // SRGB8_ALPHA8 emissive image
uniform bool uHasEmissiveTex;`,
  fn: /* glsl */ `
vec3 materialEmission() {
  vec3 tex = uHasEmissiveTex ? texture(uEmissiveTex, vec2(vUv.x, 1.0 - vUv.y)).rgb : vec3(1.0);
  return uEmissive * tex;
}`,
});

/**
 * The displayed colour: albedo x radiance x exposure, tone-mapped and sRGB-encoded.  A surface
 * shaded with its scene material (albedo 'materialAlbedo()', or `emits` true: glossy bundles, whose
 * radiance is exit radiance with the albedo inside) also adds its own emission, as prtkit.render
 * does: (albedo x radiance + L_e) x exposure.
 */
export function display(albedo, radiance, emits = albedo === 'materialAlbedo()') {
  const own = emits;
  const lin = own ? `(${albedo} * ${radiance} + materialEmission())` : `${albedo} * ${radiance}`;
  return chunk(`display ${albedo} * ${radiance}${own ? ' + L_e' : ''}`, {
    uses: [toneMap, exposure, fragmentOutput, ...(own ? [materialEmission] : [])],
    tail: `  fragColor = vec4(srgbEncode(toneMap(${lin} * uExposure)), 1.0);`,
  });
}

export const errorColour = chunk('error heat scale', {
  uses: [fragmentOutput, alphaMask],
  decl: 'uniform float uErrMax;         // relative error mapped to the top of the heat scale',
  fn: /* glsl */ `
// A perceptually ordered heat scale (black - blue - magenta - orange - yellow - white).
vec3 heat(float t) {
  t = clamp(t, 0.0, 1.0);
  vec3 c0 = vec3(0.0, 0.0, 0.05), c1 = vec3(0.1, 0.15, 0.8), c2 = vec3(0.8, 0.1, 0.6),
       c3 = vec3(1.0, 0.5, 0.05), c4 = vec3(1.0, 1.0, 0.6);
  if (t < 0.25) return mix(c0, c1, t * 4.0);
  if (t < 0.5) return mix(c1, c2, t * 4.0 - 1.0);
  if (t < 0.75) return mix(c2, c3, t * 4.0 - 2.0);
  return mix(c3, c4, t * 4.0 - 3.0);
}
// Relative error of the CPCA reconstruction E against the uncompressed E2, same lighting (a MASK
// material's holes are discarded here too).
vec4 errorColour(vec3 E, vec3 E2) {
  discardMasked();
  float rel = length(E - E2) / max(length(E2), 1e-6);
  return vec4(heat(rel / uErrMax), 1.0);
}`,
});

export const rawData = chunk('raw transfer data', {
  decl: /* glsl */ `
uniform sampler2D uRaw;        // RGBA32F: raw transfer (rows, C, n2) or (rows, C, n2, n2), 4 floats per texel
uniform int uC;                // channels of the raw transfer (1 or 3)`,
});

/** E = T_r . l of row r from the raw transfer (n2 multiply-adds per channel). */
export const rawTransfer = chunk('raw transfer', {
  uses: [dataFetch, lighting, rawData],
  fn: /* glsl */ `
vec3 rawE(int v) {
  vec3 e = vec3(0.0);
  if (uC == 1) {
    int o = v * N2;
    for (int i = 0; i < N2; i++) e += fetch4(uRaw, o + i) * uLight[i];
  } else {
    int o = v * 3 * N2;
    for (int i = 0; i < N2; i++) {
      e += vec3(fetch4(uRaw, o + i), fetch4(uRaw, o + N2 + i), fetch4(uRaw, o + 2 * N2 + i)) * uLight[i];
    }
  }
  return e;
}`,
});

export const cpcaTable = chunk('CPCA table', {
  decl: 'uniform sampler2D uTable;      // RGBA32F: (K, P+1) per-frame projections t_k,j (rgb; glossy: n2 texels each)',
});
