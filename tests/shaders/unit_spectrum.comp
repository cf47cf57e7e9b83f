#version 460
#extension GL_GOOGLE_include_directive : require
// Shader unit test (tests/shaderlib/test_spectrum.cpp): lib/spectrum.glsl and lib/dispersion.glsl.
// Record in: 8 words; out: 12 words.
// mode 0: in u, lambda, r, g, b, X, Y, Z; out sampleWavelength(u), wavelengthPdf(lambda),
//         liftReflectance(rgb, lambda), spectralIlluminant(lambda), spectralCmf(lambda) (3),
//         spectralXyzToRgb(XYZ) (3), spectralToRgb(rgb as radiance, hero wavelengths of u)
//         (2: r, g).
// mode 1: in model, b (3), c (3), lambda; out dispersiveIor.
// mode 2: in r, g, b; out the colour of the lifted reflectance under the illuminant (3), by
//         Simpson's rule per 5 nm interval (exact for the linear tables).
// mode 3: in apex angle A, incidence angle t1 (radians), lambda; out the deviation of a ray
//         through a prism of apex A traced with refractDir and
//         dispersiveIor (the trace kernel's refraction) in N-BK7, its ok flag and n.
#include "lib/common.glsl"
#include "lib/spectrum.glsl"
#include "lib/dispersion.glsl"

layout(local_size_x = LINEAR_GROUP_SIZE) in;
layout(push_constant) uniform UnitTestBlock { UnitTestPush params; };
layout(std430, binding = 0) readonly buffer InBuffer { uint inWords[]; };
layout(std430, binding = 1) writeonly buffer OutBuffer { uint outWords[]; };
float inF(uint i) { return uintBitsToFloat(inWords[i]); }
vec3 inV(uint i) { return vec3(inF(i), inF(i + 1u), inF(i + 2u)); }

// Schott N-BK7 (the test's glass for mode 3).
MaterialDispersion bk7() {
  return MaterialDispersion(DISPERSION_SELLMEIER, vec3(1.03961212, 0.231792344, 1.01046945),
                            vec3(0.00600069867, 0.0200179144, 103.560653), 0u);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint b = 8u * i;
  float r[12];
  for (int k = 0; k < 12; ++k) r[k] = 0.0;
  if (params.mode == 0u) {
    float lambda = inF(b + 1u);
    r[0] = sampleWavelength(inF(b));
    r[1] = wavelengthPdf(lambda);
    r[2] = liftReflectance(inV(b + 2u), lambda);
    r[3] = spectralIlluminant(lambda);
    vec3 c = spectralCmf(lambda);
    r[4] = c.x; r[5] = c.y; r[6] = c.z;
    vec3 rgb = spectralXyzToRgb(inV(b + 5u));
    r[7] = rgb.x; r[8] = rgb.y; r[9] = rgb.z;
    vec3 s = spectralToRgb(inV(b + 2u), sampleHeroWavelengths(inF(b)));
    r[10] = s.x; r[11] = s.y;
  } else if (params.mode == 1u) {
    MaterialDispersion d = MaterialDispersion(inWords[b], inV(b + 1u), inV(b + 4u), 0u);
    r[0] = dispersiveIor(d, 1.5, inF(b + 7u));
  } else if (params.mode == 2u) {
    vec3 rgb = inV(b);
    vec3 xyz = vec3(0.0);
    const float h = SPECTRAL_LAMBDA_STEP;
    // A trip count the compiler cannot see: a fully unrolled loop takes lavapipe minutes to build.
    uint nodes = min(SPECTRAL_NODES, uint(spectralData.length()) / 2u);
    for (uint j = 0u; j + 1u < nodes; ++j) {
      float a = SPECTRAL_LAMBDA_MIN + h * float(j);
      for (int k = 0; k < 3; ++k) {
        float l = a + 0.5 * h * float(k);
        float w = k == 1 ? 4.0 : 1.0;
        xyz += (h / 6.0) * w * spectralCmf(l) * liftReflectance(rgb, l) * spectralIlluminant(l);
      }
    }
    vec3 c = spectralXyzToRgb(xyz);
    r[0] = c.x; r[1] = c.y; r[2] = c.z;
  } else {
    // The prism in the xy plane: apex at the top, faces at +-A/2 from the vertical. A ray in the
    // plane hits the left face at incidence t1 from below the normal, leaves by the right face.
    float A = inF(b), t1 = inF(b + 1u), lambda = inF(b + 2u);
    float n = dispersiveIor(bk7(), 1.5, lambda);
    vec3 n1 = vec3(-cos(0.5 * A), sin(0.5 * A), 0.0);  // outward normal of the left face
    vec3 n2 = vec3(cos(0.5 * A), sin(0.5 * A), 0.0);   // outward normal of the right face
    // Incoming direction: -n1 turned by t1 counter-clockwise (from the base side of the normal).
    vec3 d0 = -n1 * cos(t1) + vec3(n1.y, -n1.x, 0.0) * sin(t1);
    vec3 inside, leaving;
    bool ok1 = refractDir(d0, n1, 1.0 / n, inside);
    bool ok2 = refractDir(inside, -n2, n, leaving);
    // atan(|cross|, dot): lavapipe's acos is a polynomial good to ~1e-4 only.
    r[0] = atan(length(cross(d0, leaving)), dot(d0, leaving));
    r[1] = (ok1 && ok2) ? 1.0 : 0.0;
    r[2] = n;
  }
  for (uint k = 0u; k < 12u; ++k) outWords[12u * i + k] = floatBitsToUint(r[k]);
}
