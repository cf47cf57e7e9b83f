// Light from outside the scene: a constant sky or a latitude-longitude environment map.
// The GPU layout and the contents of its two buffers; host side core/environment/environment_map.h,
// GLSL side lib/environment.glsl, oracle oracle/environment.h. Sizes pinned in
// host/core/environment/environment_layout_checks.cpp.
//
// Direction convention (Mitsuba 3's envmap with the identity transform, so maps made for it look
// the same here): the map's look-up direction d (unit) has
//   u = atan2(d.x, -d.z) / (2 pi) wrapped to [0, 1),  v = acos(d.y) / pi,
// so u = 0 is -Z, 0.25 is +X, 0.5 is +Z, 0.75 is -X, v = 0 is +Y (row 0, the image's top) and
// v = 1 is -Y; at the two poles (d.x = d.z = 0) u is taken as 0. Texel (x, y) covers
// u in [x/W, (x+1)/W), v in [y/H, (y+1)/H). Radiance is bilinear between texel centres
// ((x+0.5)/W, (y+0.5)/H), u wrapping round, v clamped at the top and bottom rows.
//
// Rotation: rotationRadians = a turns the map about +Y by a, right-handed (counter-clockwise seen
// from above, looking down -Y): what the unrotated map shows in direction d0 appears in world
// direction R_y(a) d0, so a world direction d is looked up at R_y(-a) d (u increases by
// a / (2 pi)). By Mitsuba 3's right-handed rotate this is its to_world = rotate([0, 1, 0], a in
// degrees), cross-checked by a render (tools/crosscheck, environment_map: the opposite sign fails).
// One difference from Mitsuba's envmap: it puts row y at v = y / (H - 1) (the first and last rows
// on the poles), this convention at the row centre (y + 0.5) / H; a map of H rows looks up to half
// a row apart in v (the same in u), negligible for maps of hundreds of rows.
//
// Sampling distribution (piecewise constant over the texels in (u, v); pbrt-v4's image infinite
// light is the model: a marginal over rows, then a conditional per row). Y(x, y) is the average
// over texel (x, y)'s cell of the bilinear look-up's Rec. 709 luminance 0.2126 R + 0.7152 G +
// 0.0722 B of radiance * texel: per axis 3/4 the texel's own luminance plus 1/8 of each
// neighbour's (u wrapping, v clamped). The radiance is bilinear, so a texel beside a small bright
// one shows up to half of its radiance; weighted by its own luminance alone it would be sampled
// rarely, and for a one-texel sun light sampling would be noisier than uniform sampling
// (tests/oracle/test_environment_oracle.cpp measures both). With sin(theta_y) = sin(pi (y + 0.5) / H) at the row centre:
//   row y:  S_y = sin(theta_y) * sum_x Y(x, y);  marginal weight S_y + ENV_PDF_FLOOR * mean_y S_y
//   texel:  conditional weight in row y  Y(x, y) + ENV_PDF_FLOOR * mean_x Y(x, y)
//           (a row whose luminance is all 0: every texel weight 1).
// A map that is black everywhere is sampled as if its luminance were 1 everywhere. The floor
// keeps every texel's probability > 0 (so light sampling alone never misses light, whatever the
// map) and every CDF step above float resolution: a texel far dimmer than its row would otherwise
// get a step that rounds to 0. With it each conditional step is at least
// ENV_PDF_FLOOR / ((1 + ENV_PDF_FLOOR) W), for W <= 16384 more than 15 ulps of 1.0f, so every
// stored step is > 0. It costs at most ENV_PDF_FLOOR / (1 + ENV_PDF_FLOOR) ~ 1.5% of the samples
// per row and of the rows.
// Densities: pdf_uv(x, y) = W H pMarginal(y) pConditional(x | y), and over the solid angle
//   pdf_omega = pdf_uv / (2 pi^2 sin(theta)),  theta = pi v of the direction itself.
// At a pole the density is unbounded: where sin(theta) < ENV_MIN_SIN_THETA pdf returns 0 and a
// sample that lands there has pdf 0 (the caller drops a sample of pdf 0); elsewhere the density is
// at most W H / (2 pi^2 ENV_MIN_SIN_THETA) < 7e21, finite in float (weigh MIS as a ratio,
// 1 / (1 + (q / p)^2), not p^2 / (p^2 + q^2), which can overflow). ENV_CONSTANT is sampled
// uniformly over the sphere, pdf 1 / (4 pi); ENV_NONE gives radiance 0 and samples of pdf 0.
#ifndef CURTAIN_SHARED_ENVIRONMENT_H
#define CURTAIN_SHARED_ENVIRONMENT_H
#include "bridge.h"
CURTAIN_BEGIN_SHARED

CURTAIN_CONST(uint, ENV_NONE, 0u);      // no light from outside: radiance 0
CURTAIN_CONST(uint, ENV_CONSTANT, 1u);  // radiance in every direction
CURTAIN_CONST(uint, ENV_MAP, 2u);       // radiance * the map's bilinear texel look-up
CURTAIN_CONST(float, ENV_PDF_FLOOR, 0.015625f);  // 2^-6: see the sampling distribution above
// Closer to a pole the pdf is 0 (see above). Above 1e-19, where |d.xz| starts to underflow in
// float (its components' squares leave the normal range), so that both sides see the same sin.
CURTAIN_CONST(float, ENV_MIN_SIN_THETA, 1e-15f);

// 32 bytes, 16-byte friendly (it is embedded in the frame's uniform block).
struct Environment {
  uint kind;              // ENV_*
  uint width;             // W: texels per row (ENV_MAP), else 0
  uint height;            // H: rows (ENV_MAP), else 0
  float rotationRadians;  // about +Y, right-handed (counter-clockwise seen from above), in
                          // [-pi, pi] (makeEnvironmentGpuData reduces it)
  vec3 radiance;          // ENV_CONSTANT: radiance; ENV_MAP: per-channel scale on every texel
  uint hiddenFromCamera;  // 1: a camera ray that leaves sees FrameParams::background instead
};

// Buffer contents (both always bound; for ENV_NONE and ENV_CONSTANT placeholders: one zero
// texel and the CDF {0, 1}):
// BINDING_ENVIRONMENT_TEXELS  vec3[W * H]: the map's linear RGB radiance, unscaled, row-major,
//                             texel (x, y) at [y * W + x], row 0 the top (v = 0, +Y).
// BINDING_ENVIRONMENT_CDF     float[(H + 1) + H * (W + 1)]: the marginal CDF over rows
//                             [0 .. H] (cdf[0] = 0, cdf[H] = 1, strictly increasing), then row
//                             y's conditional CDF over x at [(H + 1) + y * (W + 1) + x],
//                             x = 0 .. W (each from exactly 0 to exactly 1, strictly increasing).
//                             Texel (x, y) has probability (cdf[y+1] - cdf[y]) * (its row's
//                             cdf[x+1] - cdf[x]), the very floats the sampler inverts.

CURTAIN_END_SHARED
#endif
