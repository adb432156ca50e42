// The interface every bundle kind (scenes/<kind>.js) exports, with the defaults most share.
//
// A kind module turns one sort of bundle into a mesh material and its per-frame data.  The loader
// (scenes/loader.js) calls, in order, on the bundle being loaded `b` (loader.js says its fields):
//   check(scene)                 throws if scene.json lacks what the kind needs
//   order(meta)                  the SH order the page lights with (its rotation, the arrow)
//   geometry(b, geom)            async: the `albedo` attribute and the kind's own attributes
//   finishGeometry(b, geom, grouped)  optional, async: the geometry to draw, from the indexed one
//                                (grouped: materials.js groupFacesByMaterial's faces, groups, order)
//   prepare(b)                   kind facts the material needs (glossy: the per-pixel lobe)
//   shaders(b)                   {vertexShader, fragmentShader}: the kind's GLSL chunks composed
//   attach(b, material)          async: per-kind data on the GPU (material.uniforms, .defines);
//                                returns the modes available {cpca, compressed, raw, direct, ...}
//   labels(b, avail)             the mode menu's labels
//   describe(b)                  the info line's middle part ("diffuse, order 3, ")
// and reads `name` (for people) and `hiddenModes` (menu entries that never apply to the kind).
import * as THREE from 'three';
import { vertexColourFactor } from '../materials.js';

/** A kind module's export: `spec` with the shared defaults filled in. */
export function defineKind(spec) {
  return Object.freeze({
    check() {},
    order: (meta) => meta.order,
    prepare() {},
    async geometry(b, geom) { geom.setAttribute('albedo', vertexAlbedo(b)); },
    hiddenModes: ['compressed'],
    ...spec,
  });
}

/** Every mode off but `on` (the menu's entries: cpca, compressed, raw, direct, unshadowed, error). */
export function noModes(on = {}) {
  return { cpca: false, compressed: false, raw: false, direct: false, unshadowed: false, error: false, ...on };
}

/** Vertex rows: the per-vertex colour factor (materials.js; glossy bundles: the albedo). */
export function vertexAlbedo(b) {
  const { albedo, colors } = b.arrays;
  return new THREE.BufferAttribute(vertexColourFactor(b.sceneMats, b.glossy, albedo, colors, b.V), 3);
}

/** "N bounce(s)" / "shadowed" / "unshadowed": what the transfer contains (meta.bounces, meta.shadows). */
export function transportText(meta, interreflected = '') {
  const bounces = meta.bounces || 0, shadowed = meta.shadows !== false;
  if (bounces > 0) return `${interreflected}${bounces} bounce${bounces > 1 ? 's' : ''}`;
  return shadowed ? 'shadowed' : 'unshadowed';
}

/** The info line's "<kind>, order N, " of an SH bundle. */
export const shDescription = (b) => `${b.meta.kind}, order ${b.order}, `;

/** The info line's "N texels (WxH atlas), " of a texel bundle. */
export const texelDescription = (atlas) => `${atlas.covered.toLocaleString()} texels (${atlas.W}x${atlas.H} atlas), `;
