// SH bundles, vertex rows, glossy: the transferred radiance L_p = M_p l (CPCA table or raw
// matrices) and the bundle's lobe: Phong, evaluated per vertex (as prtkit.render) or, where the
// GPU has the varyings for L_p, per pixel; GGX (one BRDF, or each row's glTF roughness /
// metallic: shaders/lobes.js), per vertex with the vertex's own lobe, as prtkit.render.
import { compose, PRECISION } from '../shaders.js';
import { display, maskDiscard } from '../shaders/common.js';
import { vertexIO, glossyVertex, fragmentIO, glossyFragment } from '../shaders/vertex-rows.js';
import { defineKind, noModes } from './kind.js';
import { attachGgxTables } from './lobes.js';
import { dataTexture } from './data.js';
import { attachVertexCPCA, attachRawTransfers, shLabels } from './transfer.js';

export default defineKind({
  name: 'SH vertex rows, glossy',
  prepare(b) {
    // The per-pixel lobe needs L_p (3 n2 floats) as varyings: NV vec4 plus 4 others.
    const gl = b.renderer.getContext();
    b.NV = Math.ceil(3 * b.n2 / 4);
    b.perPixelPossible = b.NV + 4 <= gl.getParameter(gl.MAX_VARYING_VECTORS);
    if (b.brdf.ggx) {   // GGX lobes per vertex only (a row's lobe is not interpolated between rows)
      b.perPixelPossible = false;
      const what = b.brdf.ggx.per_row ? 'per-row GGX (glTF roughness / metallic)' : 'GGX';
      b.host.message(`This glossy bundle's BRDF is ${what}: the viewer evaluates each vertex's own lobe per vertex, as prtkit render does.`, 'info');
    }
  },
  shaders: (b) => ({
    vertexShader: compose(PRECISION, [vertexIO, glossyVertex(b.hasCPCA)]),
    // vE is exit radiance already (the albedo is inside the BRDF); MASK holes discarded first, an
    // emitter adds its own L_e.
    fragmentShader: compose(PRECISION, [fragmentIO, maskDiscard, glossyFragment, display('vec3(1.0)', 'vE', true)]),
  }),
  async attach(b, { uniforms, defines }) {
    const rows = await attachGgxTables(b, uniforms, defines);
    uniforms.uGgxRows = { value: rows ? dataTexture(b.renderer, rows, 4, 'float') : uniforms.uTable.value };
    const avail = noModes();
    if (b.hasCPCA) {
      await attachVertexCPCA(b, uniforms);
      avail.cpca = true;
    }
    await attachRawTransfers(b, avail);
    return avail;
  },
  labels: shLabels,
  describe: (b) => `${b.meta.kind} (${b.brdf.ggx ? (b.brdf.ggx.per_row ? 'GGX per-row glTF materials' : `GGX r=${b.brdf.roughness}`)
    : `${b.brdf.model}, s=${b.brdf.exponent}`}), order ${b.order}, `,
});
