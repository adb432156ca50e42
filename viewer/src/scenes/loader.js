// The shared loader: scene.json -> the kind module (registry.js) -> the mesh, its materials and
// the per-frame data of that kind.  The page (main.js) places the mesh and shows the result.
//
// The bundle being loaded, `b`, is what the kind modules read and fill:
//   scene, meta, A (scene.json's array table), pb (its pixel_basis or null), renderer,
//   host {message(text, kind), redraw(), frameFailed(message)},
//   get(name) (the array, or null when not sent), order, n2, C, V, glossy, brdf, hasCPCA, P,
//   arrays {positions, normals, faces, albedo, uvs, faceMaterial, colors}, sceneMats, images,
//   perPixelPossible, NV (glossy: the per-pixel lobe), hasBounce and PB (sun-split bundles: the
//   bounce_* arrays of the time of day, timeofday/controller.js)
// and they set: cpca (cpca.js table), bounce (the same for bounce_*), raw {transfer, direct,
// unshadowed: {tex, C}}, texel
// (TexelAtlas), pixel (PixelFrames), irradiance (cube-map vertex rows' attribute).
import * as THREE from 'three';
import { SHRotation, clampedCosineA } from '../sh.js';
import { TEX_W } from '../shaders.js';
import { sceneMaterials, groupFacesByMaterial, buildMaterials, attachMaterialData } from '../materials.js';
import { fetchArray, dataTexture } from './data.js';
import { bundleKind } from './registry.js';
import { timeOfDayUnavailable } from '../timeofday/controller.js';

const BASE_ARRAYS = ['positions', 'normals', 'faces', 'albedo', 'uvs', 'face_material', 'colors'];

async function readBundle(scene, renderer, host, kind) {
  const meta = scene.meta, A = scene.arrays;
  const order = kind.order(meta), get = async (name) => (A[name] ? fetchArray(A[name]) : null);
  const [positions, normals, faces, albedo, uvs, faceMaterial, colors] = await Promise.all(BASE_ARRAYS.map(get));
  const b = {
    scene, meta, A, pb: scene.pixel_basis || null, renderer, host, get, order, n2: order * order,
    C: meta.channels || 1, V: positions.length / 3, glossy: meta.kind === 'glossy', brdf: scene.brdf || {},
    hasCPCA: !!A.cpca_mean, P: A.cpca_mean ? A.cpca_weights.shape[1] : 0, perPixelPossible: false, NV: 1,
    hasBounce: timeOfDayUnavailable(scene) === null, PB: A.bounce_weights ? A.bounce_weights.shape[1] : 0, bounce: null,
    arrays: { positions, normals, faces, albedo, uvs, faceMaterial, colors }, images: {},
    cpca: null, raw: {}, texel: null, pixel: null,
  };
  // Scene materials (materials.js): faces drawn in one group per material, vertex order kept.
  b.sceneMats = sceneMaterials(meta, A);
  for (const name of new Set(b.sceneMats.materials.map((m) => m.texture).filter(Boolean))) {
    b.images[name] = { data: await get(name), H: A[name].shape[0], W: A[name].shape[1] };
  }
  return b;
}

async function buildGeometry(b, kind) {
  const { positions, normals, faces, uvs, faceMaterial } = b.arrays;
  const grouped = groupFacesByMaterial(faces, faceMaterial, b.sceneMats.materials.length);
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  await kind.geometry(b, geom);
  geom.setAttribute('uv', new THREE.BufferAttribute(uvs || new Float32Array(2 * b.V), 2));
  geom.setIndex(new THREE.BufferAttribute(grouped.index, 1));
  for (const g of grouped.groups) geom.addGroup(g.start, g.count, g.materialIndex);
  geom.computeBoundingSphere();
  geom.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  return kind.finishGeometry ? kind.finishGeometry(b, geom, grouped) : geom;
}

// Every mesh material has the same uniforms (main.js sets them whatever the kind); samplers start
// on placeholders of the right sampler type (a sampler must never see an incompatible format).
function meshUniforms(b) {
  const brdf = b.brdf;
  const orderA = (zh) => Float32Array.from({ length: b.order }, (_, l) => Math.sqrt(4 * Math.PI / (2 * l + 1)) * (zh ? zh[l] : 0));
  const dummy = dataTexture(b.renderer, new Float32Array(4), 4, 'float');
  const dummyU = dataTexture(b.renderer, new Uint32Array(1), 1, 'uint');
  return {
    uPerPixel: { value: b.perPixelPossible }, uCamPos: { value: new THREE.Vector3() },
    uCosA: { value: Float32Array.from(clampedCosineA(b.order), (a) => a / Math.PI) },
    uPhongA: { value: orderA(brdf.phong_zh) }, uKs: { value: new THREE.Vector3(...(brdf.specular || [0, 0, 0])) },
    uDiffuse: { value: brdf.diffuse !== false },
    uCluster: { value: dummyU }, uWeights: { value: dummy }, uTable: { value: dummy }, uRaw: { value: dummy },
    uLight: { value: new Float32Array(3 * b.n2) }, uMode: { value: 0 }, uC: { value: 1 },
    uAlbedoTex: { value: dummy }, uHasTex: { value: false }, uBaseColor: { value: new THREE.Vector3(1, 1, 1) },
    uExposure: { value: 1 }, uToneMap: { value: 2 }, uErrMax: { value: 0.1 },
    uClusterMap: { value: null }, uWeightMap: { value: null }, uExit: { value: null }, uAtlas: { value: [1, 1] },
    ...(b.hasBounce ? sunUniforms(dummy) : {}),
  };
}

// Sun-split bundles (shaders/sun.js): the bounce table and weights, the sun and its shadow map.
function sunUniforms(dummy) {
  return {
    uSunOn: { value: false }, uSunDir: { value: new THREE.Vector3(0, 1, 0) }, uSunE: { value: new THREE.Vector3() },
    uBounceTable: { value: dummy }, uBounceWeights: { value: dummy }, uBounceWeightMap: { value: null },
    // the shadow maps (timeofday/sunlight.js: one, or 3 cascades); uShadowMap holds the dummy
    uCascades: { value: 1 }, uShadowMap: { value: dummy }, uShadowMaps: { value: [dummy, dummy, dummy] },
    uShadowMatrices: { value: [new THREE.Matrix4(), new THREE.Matrix4(), new THREE.Matrix4()] },
    uCascadeFar: { value: [1e30, 1e30, 1e30] }, uShadowMapSize: { value: new THREE.Vector2(1, 1) }, uShadowBias: { value: 0 },
  };
}

function meshMaterial(b, kind, errMax) {
  const uniforms = meshUniforms(b);
  uniforms.uErrMax.value = errMax;
  return new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3, ...kind.shaders(b),
    defines: { N2: b.n2, P: b.P, TEX_W, ORDER: b.order, NV: b.perPixelPossible ? b.NV : 1, ...(b.hasBounce ? { PB: b.PB } : {}) },
    uniforms,
  });
}

function infoLine(b, kind) {
  const mats = b.sceneMats, M = mats.materials.length;
  return `${b.scene.name}: ${kind.describe(b)}${b.V.toLocaleString()} vertices, ${(b.arrays.faces.length / 3).toLocaleString()} faces`
    + (mats.legacy ? '' : `, ${M} material${M > 1 ? 's' : ''}`);
}

/**
 * Load the bundle scene.json describes.  Returns {kind, geom, material (the shared one), materials
 * (one per scene material), avail (mode -> available), labels, hiddenModes, info, state (the
 * page state: order, n2, rot, glossy, perPixelPossible, cpca, raw, texel, pixel)}.
 */
export async function loadBundle(scene, renderer, host, { errMax }) {
  const kind = bundleKind(scene);
  const b = await readBundle(scene, renderer, host, kind);
  const geom = await buildGeometry(b, kind);
  kind.prepare(b);
  const material = meshMaterial(b, kind, errMax);
  const avail = await kind.attach(b, material);
  await attachMaterialData(b, material);   // alpha, emission (materials.js)
  const materials = buildMaterials(material, b.sceneMats, b.images);  // after every shared uniform is set
  return {
    kind, geom, material, materials, avail, labels: kind.labels(b, avail), hiddenModes: kind.hiddenModes,
    info: infoLine(b, kind),
    state: { order: b.order, n2: b.n2, rot: new SHRotation(b.order), glossy: b.glossy, perPixelPossible: b.perPixelPossible,
      directionalPossible: !!b.directional,
      cpca: b.cpca, raw: b.raw, texel: b.texel, pixel: b.pixel, bounce: b.bounce },
  };
}
