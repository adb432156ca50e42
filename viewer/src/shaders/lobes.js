// The glossy lobes of prtkit.relight, shared by vertex rows (shaders/vertex-rows.js, per vertex)
// and texel rows (shaders/texel-glossy.js, per stencil texel).  Phong: the clamped cosine's and the
// normalised Phong lobe's zonal factors (uniforms; the maths is where it is applied).  GGX (one
// BRDF, or each row's glTF roughness / metallic, prtkit.brdf.per_row): L_o = albedo w_d (d(n) . L)
// + F0 (s_F0 . L) + (s_1 . L) with the local Kautz table [c_F0, c_1] of the row's roughness at the
// view's elevation (linear in elevation and between roughness nodes: prtkit.brdf.table) rotated
// to the world frame [t, n x t, n], t the view projected on the tangent plane, by ZYZ Euler angles
// and the fixed quarter turn (prtkit.brdf.vertex_rotation).  No specular when n.v <= 0.
import { chunk } from './compose.js';
import { dataFetch, shBasis } from './common.js';

export const phongLobe = chunk('Phong lobe', {
  decl: /* glsl */ `
uniform bool uPerPixel;        // glossy: lobe per pixel (else per vertex, as prtkit.render)
uniform vec3 uCamPos;          // world-space eye, for the view direction
uniform float uCosA[ORDER];    // (1/pi) sqrt(4pi/(2l+1)) z_l of max(0, cos): diffuse response
uniform float uPhongA[ORDER];  // sqrt(4pi/(2l+1)) z_l of the normalised Phong lobe
uniform vec3 uKs;              // Phong lobe albedo per channel
uniform bool uDiffuse;         // include albedo * irradiance`,
});

export const ggxLobe = chunk('GGX exit', {
  uses: [dataFetch, shBasis, phongLobe],
  decl: /* glsl */ `
uniform bool uGgx;                   // GGX lobes (else the Phong lobe)
uniform sampler2D uGgxTable;         // RGBA32F: (K roughness nodes, uGgxViews, 2, n2) floats
uniform int uGgxViews;               // view elevations per table
uniform float uQuarter[NQ];          // D(A) of the quarter turn A, blocks band after band`,
  fn: /* glsl */ `
// D(Rz(a)) c: each (m, -m) pair of every band turned by m a (prtkit.brdf.vertex_rotation.rotate_z).
void zRotate(inout float c[N2], float a) {
  for (int m = 1; m < ORDER; m++) {
    float cm = cos(float(m) * a), sm = sin(float(m) * a);
    for (int l = m; l < ORDER; l++) {
      int ip = l * (l + 1) + m, im = l * (l + 1) - m;
      float x = c[ip], y = c[im];
      c[ip] = x * cm - y * sm;
      c[im] = x * sm + y * cm;
    }
  }
}
// D(A) c (or D(A)^T c), band by band.
void quarterTurn(inout float c[N2], bool transpose) {
  float o[N2];
  int off = 0;
  for (int l = 0; l < ORDER; l++) {
    int s = l * l, d = 2 * l + 1;
    for (int i = 0; i < d; i++) {
      float acc = 0.0;
      for (int j = 0; j < d; j++) acc += (transpose ? uQuarter[off + j * d + i] : uQuarter[off + i * d + j]) * c[s + j];
      o[s + i] = acc;
    }
    off += d * d;
  }
  c = o;
}
// Local table q (0: c_F0, 1: c_1) of roughness node j (+ f toward node j + 1) at cos(theta_o) = cv.
void ggxLocal(vec3 row, float cv, int q, out float c[N2]) {
  float N = float(uGgxViews);
  float t = clamp(acos(clamp(cv, 0.0, 1.0)) / (1.5707963267948966 / N) - 0.5, 0.0, N - 1.0);
  int jv = min(int(t), uGgxViews - 2), jv1 = min(jv + 1, uGgxViews - 1);
  float fv = t - float(jv), f = row.y;
  int k0 = int(row.x + 0.5), k1 = f > 0.0 ? k0 + 1 : k0;
  for (int i = 0; i < N2; i++) {
    float a = mix(fetch4(uGgxTable, ((k0 * uGgxViews + jv) * 2 + q) * N2 + i), fetch4(uGgxTable, ((k0 * uGgxViews + jv1) * 2 + q) * N2 + i), fv);
    float b = mix(fetch4(uGgxTable, ((k1 * uGgxViews + jv) * 2 + q) * N2 + i), fetch4(uGgxTable, ((k1 * uGgxViews + jv1) * 2 + q) * N2 + i), fv);
    c[i] = mix(a, b, f);
  }
}
// prtkit.brdf.response.build_row_response of one row: n, vd unit; row = (j, f, w_d); f0 = F0.
vec3 ggxExit(vec3 n, vec3 vd, vec3 albedo, vec3 row, vec3 f0, float Lf[3 * N2]) {
  float cv = dot(n, vd);
  float yn[N2];
  shBasis(n, yn);
  vec3 irr = vec3(0.0);
  for (int l = 0; l < ORDER; l++) {
    for (int i = l * l; i < (l + 1) * (l + 1); i++) irr += uCosA[l] * yn[i] * vec3(Lf[3 * i], Lf[3 * i + 1], Lf[3 * i + 2]);
  }
  vec3 out3 = albedo * row.z * irr;
  if (cv <= 0.0) return out3;
  // the view frame [t, n x t, n] and its ZYZ angles (prtkit.brdf.vertex_rotation.zyz_angles)
  vec3 t = vd - cv * n;
  t = length(t) > 1e-7 ? normalize(t) : normalize(abs(n.x) < 0.9 ? cross(n, vec3(1.0, 0.0, 0.0)) : cross(n, vec3(0.0, 1.0, 0.0)));
  float be = acos(clamp(n.z, -1.0, 1.0));
  float al = length(n.xy) < 1e-7 ? 0.0 : atan(n.y, n.x);
  float ca = cos(al), sa = sin(al), cb = cos(be), sb = sin(be);
  float x1 = ca * t.x + sa * t.y, y1 = -sa * t.x + ca * t.y;
  float ga = atan(y1, cb * x1 - sb * t.z);
  for (int q = 0; q < 2; q++) {
    float c[N2];
    ggxLocal(row, cv, q, c);
    zRotate(c, ga);
    quarterTurn(c, true);
    zRotate(c, be);
    quarterTurn(c, false);
    zRotate(c, al);
    vec3 s = vec3(0.0);
    for (int i = 0; i < N2; i++) s += c[i] * vec3(Lf[3 * i], Lf[3 * i + 1], Lf[3 * i + 2]);
    out3 += q == 0 ? f0 * s : s;
  }
  return out3;
}`,
});

