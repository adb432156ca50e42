// Scene materials of a bundle (schema v2, docs/format.md) for the viewer.
//
// A bundle with meta.materials holds M materials, a material index per face (face_material), the
// base-colour images they use (texture_<i>, sRGB, row 0 = top) and optional linear vertex colours
// (colors).  The albedo of a pixel is that of its face's material m:
//     a(x) = base_color[m] * T_m(uv(x)) * colour(x)
// with T_m decoded sRGB -> linear by the GPU sampler *before* bilinear filtering (SRGB8_ALPHA8),
// addressed with the material's wrap modes, and uv, colour interpolated perspective-correctly.
// The faces are drawn in one group per material (faces sorted by material, the vertex order kept:
// per-vertex PRT data are fetched by gl_VertexID, so only the index buffer is reordered); every
// group's material shares the PRT uniforms and data textures and differs in the albedo uniforms.
//
// glTF alpha (docs/scenes.md, "Alpha masks and blending"): a MASK material's pixel is discarded where
// its coverage baseColorFactor.a x T_m.a(uv) (the alpha_<i> plane, linear, in the texture's A
// channel) is below alphaCutoff; BLEND materials are drawn opaque, as prtkit.render draws them.
// Emission (docs/scenes.md, "Emissive surfaces"): an emitter's pixel adds its own radiance
// L_e = emissive x E_m(uv) (E_m the sRGB emissive texture texture_<j>, the base-colour wrap modes),
// and every row adds the bake's constant light of the emitters, the bundle array `emission`,
// before its albedo: B = albedo x (T . l + emission) + L_e, as prtkit.render.
//
// A legacy (v1) bundle has no meta.materials: one white material, textured when the bundle has
// the array "texture" and "uvs", and its per-vertex "albedo" interpolated per pixel otherwise;
// it renders exactly as before.
import * as THREE from 'three';
import { dataTexture } from './scenes/data.js';
import { texelDummies } from './texels.js';

const WRAPS = { repeat: THREE.RepeatWrapping, clamp: THREE.ClampToEdgeWrapping, mirror: THREE.MirroredRepeatWrapping };
// Uniforms that differ between the materials of one bundle; all others are shared objects.
const PER_MATERIAL = ['uBaseColor', 'uAlbedoTex', 'uHasTex', 'uAlphaMode', 'uAlpha', 'uAlphaCutoff', 'uEmissive',
  'uEmissiveTex', 'uHasEmissiveTex', 'uNormalTex', 'uHasNormalTex', 'uNormalScale'];
const ALPHA_MODES = { OPAQUE: 0, MASK: 1, BLEND: 2 };

// The array holding texture image i (v2 "texture_<i>"; a legacy "texture" serves as image 0).
function textureArrayName(arrays, i) {
  if (arrays[`texture_${i}`]) return `texture_${i}`;
  return i === 0 && arrays.texture ? 'texture' : null;
}

// What a material without alpha or emission has.
const OPAQUE_DARK = { alphaMode: 0, alpha: 1, alphaCutoff: 0.5, alphaPlane: null, emissive: [0, 0, 0], emissiveTexture: null };

// The alpha and emission fields of material `m` (meta form) named `name`.
function alphaAndEmission(m, name, texture, arrays) {
  const mode = m.alpha_mode === undefined ? 'OPAQUE' : m.alpha_mode;
  if (!(mode in ALPHA_MODES)) throw new Error(`material '${name}' has an unknown alpha_mode '${mode}'`);
  const alpha = m.alpha === undefined ? 1 : Number(m.alpha), cutoff = m.alpha_cutoff === undefined ? 0.5 : Number(m.alpha_cutoff);
  if (!Number.isFinite(alpha) || !(cutoff >= 0 && cutoff <= 1)) throw new Error(`material '${name}' has a bad alpha or alpha_cutoff`);
  const plane = texture && mode !== 'OPAQUE' ? texture.replace(/^texture(_?)/, 'alpha$1') : null;
  const emissive = Array.isArray(m.emissive) && m.emissive.length >= 3 ? m.emissive.slice(0, 3).map(Number) : [0, 0, 0];
  if (!emissive.every((c) => Number.isFinite(c) && c >= 0)) throw new Error(`material '${name}' has a bad emissive`);
  let emissiveTexture = null;
  if (m.emissive_texture !== null && m.emissive_texture !== undefined && emissive.some((c) => c > 0)) {
    emissiveTexture = textureArrayName(arrays, m.emissive_texture);
    if (!emissiveTexture) throw new Error(`material '${name}' uses emissive texture ${m.emissive_texture}, which the bundle does not hold`);
    if (!arrays.uvs) throw new Error(`material '${name}' has an emissive texture but the bundle has no uvs`);
  }
  return { alphaMode: ALPHA_MODES[mode], alpha, alphaCutoff: cutoff, alphaPlane: plane && arrays[plane] ? plane : null,
    emissive, emissiveTexture };
}

// Normalised material list: [{name, baseColor [r,g,b], texture (array name or null), wrap [s,t],
// doubleSided, alphaMode (0 OPAQUE, 1 MASK, 2 BLEND), alpha, alphaCutoff, alphaPlane (array name or
// null), emissive [r,g,b] (linear radiance), emissiveTexture (array name or null)}], and whether
// the bundle is legacy (no meta.materials).
export function sceneMaterials(meta, arrays) {
  const list = meta.materials;
  if (!Array.isArray(list) || list.length === 0) {
    const textured = !!(arrays.texture && arrays.uvs);
    return { legacy: true, materials: [{ name: 'albedo', baseColor: [1, 1, 1], texture: textured ? 'texture' : null,
      wrap: ['repeat', 'repeat'], doubleSided: false, ...OPAQUE_DARK }] };
  }
  const materials = list.map((m, i) => {
    const name = typeof m.name === 'string' && m.name ? m.name : `material ${i}`;
    const bc = Array.isArray(m.base_color) && m.base_color.length >= 3 ? m.base_color.slice(0, 3).map(Number) : [1, 1, 1];
    if (!bc.every(Number.isFinite)) throw new Error(`material '${name}' has a non-numeric base_color`);
    let texture = null;
    if (m.texture !== null && m.texture !== undefined) {
      texture = textureArrayName(arrays, m.texture);
      if (!texture) throw new Error(`material '${name}' uses texture ${m.texture}, which the bundle does not hold`);
      if (!arrays.uvs) throw new Error(`material '${name}' is textured but the bundle has no uvs`);
    }
    const wrap = [0, 1].map((k) => {
      const w = Array.isArray(m.wrap) ? m.wrap[k] : 'repeat';
      if (!(w in WRAPS)) throw new Error(`material '${name}' has an unknown wrap mode '${w}'`);
      return w;
    });
    // A bake with --double-sided made every face two-sided, whatever its material says.
    return { name, baseColor: bc, texture, wrap, doubleSided: !!m.double_sided || meta.double_sided === true,
      ...alphaAndEmission(m, name, texture, arrays) };
  });
  return { legacy: false, materials };
}

// The per-vertex colour factor of the shader's `albedo` attribute (V x 3 floats).
// Glossy bundles: the bundle's albedo (the BRDF applies it per vertex).  Legacy: the albedo,
// or all 1 under a texture.  v2: the linear vertex colours, or all 1.
export function vertexColourFactor({ legacy, materials }, glossy, albedo, colors, V) {
  if (glossy) return albedo;
  if (legacy) return materials[0].texture ? new Float32Array(3 * V).fill(1) : albedo;
  return colors || new Float32Array(3 * V).fill(1);
}

// Faces sorted (stably) by material: {index: Uint32Array(3F), groups: [{start, count, materialIndex}],
// order: Uint32Array(F), the bundle face drawn in each sorted slot} with start/count in index units
// (three.js BufferGeometry.addGroup).
export function groupFacesByMaterial(faces, faceMaterial, M) {
  const F = faces.length / 3;
  if (!faceMaterial || M === 1) {
    return { index: faces, groups: [{ start: 0, count: 3 * F, materialIndex: 0 }], order: Uint32Array.from({ length: F }, (_, f) => f) };
  }
  if (faceMaterial.length !== F) throw new Error(`face_material has ${faceMaterial.length} entries for ${F} faces`);
  const counts = new Uint32Array(M);
  for (let f = 0; f < F; f++) {
    const m = faceMaterial[f];
    if (m >= M) throw new Error(`face ${f} has material ${m}, but the bundle has ${M} materials`);
    counts[m]++;
  }
  const next = new Uint32Array(M), groups = [];
  for (let m = 0, s = 0; m < M; s += counts[m], m++) {
    next[m] = s;
    if (counts[m]) groups.push({ start: 3 * s, count: 3 * counts[m], materialIndex: m });
  }
  const index = new Uint32Array(3 * F), order = new Uint32Array(F);
  for (let f = 0; f < F; f++) {
    const slot = next[faceMaterial[f]]++, o = 3 * slot;
    order[slot] = f;
    index[o] = faces[3 * f]; index[o + 1] = faces[3 * f + 1]; index[o + 2] = faces[3 * f + 2];
  }
  return { index, groups, order };
}

// An sRGB base-colour image (H x W x 3 uint8, row 0 = top) as an SRGB8_ALPHA8 texture, mipmapped,
// with the material's wrap modes; `alpha` (H x W uint8, linear: WebGL never decodes A) is the
// coverage plane of a MASK / BLEND material, else A = 255.  The shader looks it up at (u, 1 - v).
export function albedoTexture(rgb, W, H, wrap, alpha = null) {
  const rgba = new Uint8Array(W * H * 4);
  for (let i = 0; i < W * H; i++) {
    rgba[4 * i] = rgb[3 * i]; rgba[4 * i + 1] = rgb[3 * i + 1]; rgba[4 * i + 2] = rgb[3 * i + 2];
    rgba[4 * i + 3] = alpha ? alpha[i] : 255;
  }
  const tex = new THREE.DataTexture(rgba, W, H, THREE.RGBAFormat, THREE.UnsignedByteType);
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.flipY = false;
  tex.minFilter = THREE.LinearMipmapLinearFilter; tex.magFilter = THREE.LinearFilter;
  tex.generateMipmaps = true;
  tex.wrapS = WRAPS[wrap[0]]; tex.wrapT = WRAPS[wrap[1]];
  tex.needsUpdate = true;
  return tex;
}

// A tangent-space normal map (H x W x 3 uint8 linear codes (n + 1) / 2, row 0 = top) as an RGBA8
// texture read as stored (no sRGB decoding), bilinear at level 0 (no mipmaps), as the CPU's
// prtkit.mesh.normal_maps.tangent_space_normals samples it, with the map's wrap modes.
export function normalMapTexture(rgb, W, H, wrap) {
  const rgba = new Uint8Array(W * H * 4);
  for (let i = 0; i < W * H; i++) {
    rgba[4 * i] = rgb[3 * i]; rgba[4 * i + 1] = rgb[3 * i + 1]; rgba[4 * i + 2] = rgb[3 * i + 2]; rgba[4 * i + 3] = 255;
  }
  const tex = new THREE.DataTexture(rgba, W, H, THREE.RGBAFormat, THREE.UnsignedByteType);
  tex.colorSpace = THREE.NoColorSpace;
  tex.flipY = false;
  tex.minFilter = THREE.LinearFilter; tex.magFilter = THREE.LinearFilter;
  tex.generateMipmaps = false;
  tex.wrapS = WRAPS[wrap[0]]; tex.wrapT = WRAPS[wrap[1]];
  tex.needsUpdate = true;
  return tex;
}

// The 1 x 1 white sRGB placeholder every unused material sampler holds (never an incompatible format).
const placeholder = (() => { let t = null; return () => t || (t = albedoTexture(new Uint8Array([255, 255, 255]), 1, 1, ['clamp', 'clamp'])); })();

/**
 * After the kind's attach, before buildMaterials: fetch what the materials' alpha and emission
 * need (alpha planes, emissive images into b.images) and give the shared material `base` the
 * uniforms of shaders/common.js (material alpha and emission, placeholders) and
 * shaders/emission.js (the rows' constant emitter light, `emission`, R x 3: a row-indexed
 * RGBA32F data texture; texel bundles look its rows up through the dilated index map).
 * Glossy bundles shade exit radiance (the albedo inside the BRDF): their rows' term is uploaded as
 * albedo x emission, the Lambertian light of the emitters (prtkit.relight.terms.emission_exit_radiance).
 */
export async function attachMaterialData(b, base) {
  const mats = b.sceneMats.materials;
  for (const name of new Set(mats.flatMap((m) => [m.alphaPlane, m.emissiveTexture]).filter(Boolean))) {
    if (!b.images[name]) b.images[name] = { data: await b.get(name), H: b.A[name].shape[0], W: b.A[name].shape[1] };
  }
  const u = base.uniforms, dummy = placeholder();
  Object.assign(u, {
    uAlphaMode: { value: 0 }, uAlpha: { value: 1 }, uAlphaCutoff: { value: 0.5 },
    uEmissive: { value: new THREE.Vector3() }, uEmissiveTex: { value: dummy }, uHasEmissiveTex: { value: false },
    uHasRowEmission: { value: false }, uRowEmission: { value: dataTexture(b.renderer, new Float32Array(4), 4, 'float') },
    uRowIndexMap: { value: b.texel ? b.texel.indexTex : texelDummies().intTex },
  });
  if (!b.A.emission) return;
  const em = await b.get('emission'), R = em.length / 3, rgba = new Float32Array(4 * R);
  const a = b.glossy ? b.arrays.albedo : null;   // glossy: the row's albedo (R x 3) times its emission
  for (let r = 0; r < R; r++) {
    for (let c = 0; c < 3; c++) rgba[4 * r + c] = a ? a[3 * r + c] * em[3 * r + c] : em[3 * r + c];
  }
  u.uRowEmission.value = dataTexture(b.renderer, rgba, 4, 'float');
  u.uHasRowEmission.value = true;
}

// The sun's shadow map (timeofday/sunlight.js) is drawn by three.js's own depth material, which
// knows nothing of our shaders: for a MASK material it is told the coverage through the two
// properties it copies from the material it stands for, `map` (our base-colour texture, whose A
// is the alpha plane) and `alphaTest` (it discards where map.a < alphaTest).  Our test is
// alpha x T.a < cutoff, i.e. T.a < cutoff / alpha; an untextured MASK material is all hole or
// all solid (the white placeholder, A = 1).  The depth pass samples at the texture's transform
// applied to `uv`: (u, 1 - v), as our shaders look it up.  RawShaderMaterial ignores both
// properties in its own pass (three adds no chunks to raw shaders).
function shadowCoverage(mat, m, tex) {
  if (m.alphaMode !== 1 || !(m.alphaCutoff > 0)) return;
  const map = tex || placeholder();
  map.offset.set(0, 1);
  map.repeat.set(1, -1);
  mat.map = map;
  mat.alphaTest = m.alpha > 0 ? m.alphaCutoff / m.alpha : 2;
}

// One RawShaderMaterial per scene material.  `base` (material 0) carries every uniform; the
// others reference its uniform objects (so setting base.uniforms.X.value reaches all of them)
// except the albedo ones.  `images[name]` = {data, W, H} of each texture array used.
export function buildMaterials(base, { materials }, images) {
  const cache = new Map();  // one GPU texture per (image, alpha plane, wrap modes)
  const textureOf = (name, plane, wrap) => {
    if (!name) return null;
    const key = `${name}/${plane}/${wrap[0]}/${wrap[1]}`;
    if (!cache.has(key)) {
      const im = images[name];
      cache.set(key, albedoTexture(im.data, im.W, im.H, wrap, plane ? images[plane].data : null));
    }
    return cache.get(key);
  };
  return materials.map((m, i) => {
    let mat = base;
    if (i > 0) {
      const uniforms = {};
      for (const [k, u] of Object.entries(base.uniforms)) uniforms[k] = PER_MATERIAL.includes(k) ? { value: u.value } : u;
      uniforms.uBaseColor = { value: new THREE.Vector3() };
      if (uniforms.uEmissive) uniforms.uEmissive = { value: new THREE.Vector3() };
      mat = new THREE.RawShaderMaterial({ glslVersion: base.glslVersion, vertexShader: base.vertexShader,
        fragmentShader: base.fragmentShader, defines: { ...base.defines }, uniforms });
    }
    const tex = textureOf(m.texture, m.alphaPlane, m.wrap);
    mat.name = m.name;
    mat.uniforms.uBaseColor.value.set(...m.baseColor);
    mat.uniforms.uHasTex.value = !!tex;
    if (tex) mat.uniforms.uAlbedoTex.value = tex;
    if (mat.uniforms.uEmissive) {   // attachMaterialData ran: alpha and emission (shaders/common.js)
      mat.uniforms.uAlphaMode.value = m.alphaMode;
      mat.uniforms.uAlpha.value = m.alpha;
      mat.uniforms.uAlphaCutoff.value = m.alphaCutoff;
      mat.uniforms.uEmissive.value.set(...m.emissive);
      const etex = textureOf(m.emissiveTexture, null, m.wrap);
      mat.uniforms.uHasEmissiveTex.value = !!etex;
      if (etex) mat.uniforms.uEmissiveTex.value = etex;
    }
    if (mat.uniforms.uNormalTex && m.normalMap) {   // the directional option (scenes/sh-texel-glossy.js)
      const nm = m.normalMap, im = nm.texture ? images[nm.texture] : null;
      mat.uniforms.uHasNormalTex.value = !!im;
      mat.uniforms.uNormalScale.value = nm.scale;
      if (im) mat.uniforms.uNormalTex.value = normalMapTexture(im.data, im.W, im.H, nm.wrap);
    }
    shadowCoverage(mat, m, tex);
    mat.side = m.doubleSided ? THREE.DoubleSide : THREE.FrontSide;
    return mat;
  });
}
