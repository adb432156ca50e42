// The GGX lobes of glossy SH bundles on the GPU (scene.json brdf.ggx, prtkit/view/glossy.py),
// shared by vertex rows (scenes/sh-vertex-glossy.js) and texel rows (scenes/sh-texel-glossy.js):
// the roughness-node tables, the quarter turn's D(A) and the rows' (j, f, w_d, F0).
import { dataTexture } from './data.js';

/**
 * Set uGgx, uGgxViews, uQuarter, uGgxTable (placeholders for a Phong bundle) and defines.NQ;
 * returns the rows' ggx_rows array (R x 8: j, f, w_d, 0, F0 rgb, 0), or null for Phong.
 */
export async function attachGgxTables(b, uniforms, defines) {
  const ggx = b.brdf.ggx || null;
  defines.NQ = (b.order * (4 * b.order * b.order - 1)) / 3;
  uniforms.uGgx = { value: !!ggx };
  uniforms.uGgxViews = { value: ggx ? ggx.views : 2 };
  uniforms.uQuarter = { value: Float32Array.from(ggx ? ggx.quarter : new Array(defines.NQ).fill(0)) };
  uniforms.uGgxTable = { value: ggx ? dataTexture(b.renderer, await b.get('ggx_table'), 4, 'float') : uniforms.uTable.value };
  return ggx ? b.get('ggx_rows') : null;
}
