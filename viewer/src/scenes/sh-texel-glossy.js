// SH bundles, texel rows, glossy: each lightmap texel holds the transferred incident radiance of
// its row, L_r = M_r l (CPCA: from the per-frame glossy table with the texel's own cluster, in the
// fragment shader; raw: one atlas pass when the lighting changes), and the Phong BRDF is applied
// per pixel with the pixel's own normal and view direction (default), or per texel toward the eye
// from each texel's sample point and filtered (the "glossy lobe per pixel" box off), which is
// prtkit.render's recipe.  shaders/texel-glossy.js has the maths.  A bundle of a normal-mapped
// scene (scene.json "directional", view/directional.py) also offers the directional option: the
// normal map applied per pixel to the texels' incident radiance under the clamped cosine, as
// prtkit.render.directional (shaders/directional.js); its faces are then drawn unindexed, each
// corner with its own tangent.
import * as THREE from 'three';
import { compose, TEXEL_PRECISION } from '../shaders.js';
import { display, maskDiscard } from '../shaders/common.js';
import { lightmapVertex, stencil } from '../shaders/texel-rows.js';
import { glossyTexelVertex, glossyTexel, glossyPassFragment } from '../shaders/texel-glossy.js';
import { directionalVertex, directionalTexel } from '../shaders/directional.js';
import { cpcaAtlas, rowVectorAtlas, texelDummies, TexelAtlas } from '../texels.js';
import { defineKind, noModes, shDescription, texelDescription } from './kind.js';
import { loadCPCA, attachTable, attachRawTransfers, shLabels } from './transfer.js';
import { checkAtlas, lightmapGeometry } from './texel.js';
import { attachGgxTables } from './lobes.js';

/** The atlas (index map, the raw-mode pass into NL = ceil(3 n2 / 4) tiles) and the surface atlas. */
async function attachGlossyAtlas(b, uniforms, defines) {
  const d = texelDummies(), aw = b.meta.atlas.width, ah = b.meta.atlas.height;
  uniforms.uClusterMap.value = d.intTex;
  uniforms.uWeightMap.value = d.arrayTex;
  b.texel = new TexelAtlas(b.renderer, await b.get('texel_coords'), aw, ah, uniforms, defines, {
    layers: Math.ceil(3 * b.n2 / 4), fragmentShader: compose(TEXEL_PRECISION, [glossyPassFragment]),
  });
  uniforms.uAtlas.value = [aw, ah];
  uniforms.uIndexMap = { value: b.texel.indexTex };
  uniforms.uIncident = { value: b.texel.target.texture };
  uniforms.uGrid = { value: b.texel.grid };
  const [pos, nrm] = await Promise.all(['sample_positions', 'sample_normals'].map(b.get));
  const { row, f0 } = await attachGgx(b, uniforms, defines);
  uniforms.uSurface = { value: rowVectorAtlas(b.texel.imap, aw, ah, [pos, nrm, b.arrays.albedo, row, f0]) };
}

/**
 * GGX lobes (scene.json brdf.ggx, prtkit/view/glossy.py): the roughness-node tables, the quarter
 * turn's D(A) and, per row, (j, f, w_d) and F0 (R x 3 each, for the surface atlas).
 */
async function attachGgx(b, uniforms, defines) {
  const R = b.A.sample_positions.shape[0], rows = await attachGgxTables(b, uniforms, defines);
  const row = new Float32Array(3 * R), f0 = new Float32Array(3 * R);
  if (rows) {   // (R, 8): j, f, w_d, 0, F0 rgb, 0
    for (let r = 0; r < R; r++) {
      for (let c = 0; c < 3; c++) { row[3 * r + c] = rows[8 * r + c]; f0[3 * r + c] = rows[8 * r + 4 + c]; }
    }
  }
  return { row, f0 };
}

/**
 * The directional option's geometry: the normal map's UVs per vertex, then every face corner its
 * own vertex (three.js toNonIndexed keeps the draw groups) with the tangent of its bundle face
 * corner (corner_tangents, F x 3 x 4, in the order of `grouped.order`).
 */
async function directionalGeometry(b, geom, grouped) {
  geom.setAttribute('normalUv', new THREE.BufferAttribute(await b.get('normal_uvs'), 2));
  const flat = geom.toNonIndexed(), ct = await b.get('corner_tangents'), order = grouped.order;
  const tangent = new Float32Array(4 * 3 * order.length);
  for (let s = 0; s < order.length; s++) tangent.set(ct.subarray(12 * order[s], 12 * order[s] + 12), 12 * s);
  flat.setAttribute('tangent', new THREE.BufferAttribute(tangent, 4));
  flat.computeBoundingSphere();
  geom.dispose();
  return flat;
}

/** The directional option's uniforms and each material's normal map (materials.js buildMaterials). */
async function attachDirectional(b, uniforms) {
  uniforms.uDirectional = { value: false };
  uniforms.uNormalTex = { value: uniforms.uAlbedoTex.value };
  uniforms.uHasNormalTex = { value: false };
  uniforms.uNormalScale = { value: 1 };
  const list = b.directional.materials;
  if (list.length !== b.sceneMats.materials.length) throw new Error(`directional: ${list.length} normal-map entries for ${b.sceneMats.materials.length} materials`);
  for (const [i, nm] of list.entries()) {
    if (nm.texture && !b.images[nm.texture]) {
      b.images[nm.texture] = { data: await b.get(nm.texture), H: b.A[nm.texture].shape[0], W: b.A[nm.texture].shape[1] };
    }
    b.sceneMats.materials[i].normalMap = { texture: nm.texture, scale: nm.scale, wrap: nm.wrap };
  }
}

/** The info line's lobe: "GGX (per-row glTF materials)", "GGX r=0.3" or "phong, s=32". */
function lobeText(brdf) {
  if (brdf.ggx) return brdf.ggx.per_row ? 'GGX (per-row glTF materials)' : `GGX r=${brdf.roughness}`;
  return `phong, s=${brdf.exponent}`;
}

export default defineKind({
  name: 'SH texel rows, glossy',
  check(scene) {
    checkAtlas(scene);
    if (!scene.arrays.sample_positions || !scene.arrays.sample_normals) {
      throw new Error('glossy texel bundle without sample_positions or sample_normals');
    }
  },
  geometry: lightmapGeometry,
  finishGeometry: (b, geom, grouped) => (b.scene.directional ? directionalGeometry(b, geom, grouped) : geom),
  prepare(b) {
    // L is fetched per texel in the fragment shader: no varyings limit, any order.
    b.perPixelPossible = true;
    b.directional = b.scene.directional || null;
  },
  shaders: (b) => (b.directional ? {
    vertexShader: compose(TEXEL_PRECISION, [lightmapVertex, glossyTexelVertex, directionalVertex]),
    fragmentShader: compose(TEXEL_PRECISION, [maskDiscard, stencil, glossyTexel, directionalTexel, display('vec3(1.0)', 'E', true)]),
  } : {
    vertexShader: compose(TEXEL_PRECISION, [lightmapVertex, glossyTexelVertex]),
    // E is exit radiance already (the albedo is inside the BRDF); MASK holes discarded first, the
    // rows' emitter light (albedo x emission, through the stencil: stencil's tail) and an
    // emitter's own L_e added.
    fragmentShader: compose(TEXEL_PRECISION, [maskDiscard, stencil, glossyTexel, display('vec3(1.0)', 'E', true)]),
  }),
  async attach(b, { uniforms, defines }) {
    await attachGlossyAtlas(b, uniforms, defines);
    if (b.directional) await attachDirectional(b, uniforms);
    const avail = noModes();
    if (b.hasCPCA) {
      const { cluster, weights } = await loadCPCA(b);
      const at = cpcaAtlas(b.texel.imap, b.texel.W, b.texel.H, cluster, weights, b.P);
      uniforms.uClusterMap.value = at.clusterMap;
      uniforms.uWeightMap.value = at.weightMap;
      attachTable(b, uniforms);
      avail.cpca = true;
    }
    await attachRawTransfers(b, avail);
    if (b.texel.exitUnavailable && avail.raw) {
      avail.raw = false;
      b.host.message(`The raw mode is not available: ${b.texel.exitUnavailable}.`, 'info');
    }
    return avail;
  },
  labels: shLabels,
  describe: (b) => `${shDescription(b)}${lobeText(b.brdf)}, ${texelDescription(b.texel)}`,
});
