// Reflection, refraction and Fresnel terms. Directions point along the ray; n is the unit normal
// on the side the ray arrives from (dot(d, n) < 0).
#ifndef CURTAIN_LIB_OPTICS_GLSL
#define CURTAIN_LIB_OPTICS_GLSL

vec3 reflectDir(vec3 d, vec3 n) { return d - 2.0 * dot(d, n) * n; }

// cos^2 of the transmitted angle, 1 - eta^2 (1 - cosI^2), written as (1 - eta^2) + eta^2 cosI^2:
// the direct form rounds 1 - cosI^2 to 1 for cosI < 2.4e-4, which turned grazing rays at IOR 1
// (eta = 1, where cosT = cosI exactly) into total internal reflection.
float cos2Transmitted(float cosI, float eta) { return (1.0 - eta * eta) + eta * eta * (cosI * cosI); }

// Snell's law with eta = n1 / n2; returns false on total internal reflection, including exactly
// at the critical angle (cos2T == 0: grazing transmission carries no power, Fresnel R = 1).
bool refractDir(vec3 d, vec3 n, float eta, out vec3 t) {
  float cosI = -dot(d, n);
  float cos2T = cos2Transmitted(cosI, eta);
  t = vec3(0.0);
  if (!(cos2T > 0.0)) return false;
  float cosT = sqrt(cos2T);
  t = normalize(eta * d + (eta * cosI - cosT) * n);
  if (TEST_FAULT == TEST_FAULT_REFRACTION_TILT) {  // tests only (shared/config.h)
    vec3 b = cross(t, n);  // turned by atan(1e-3) in the plane of t and n
    if (dot(b, b) > 0.0) t = normalize(t + 1e-3 * normalize(cross(b, t)));
  }
  return true;
}

// Exact unpolarised Fresnel reflectance of a dielectric interface (eta = n1 / n2), 1 on total
// internal reflection. cosI is clamped to [0, 1] so grazing rays tend to 1 without NaN.
float fresnelDielectric(float cosI, float eta) {
  cosI = clamp(cosI, 0.0, 1.0);
  float cos2T = cos2Transmitted(cosI, eta);
  if (!(cos2T > 0.0)) return 1.0;
  float cosT = sqrt(cos2T);
  // With n1 = eta and n2 = 1 (only the ratio matters):
  float rPar = (cosI - eta * cosT) / (cosI + eta * cosT);
  float rPerp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return 0.5 * (rPar * rPar + rPerp * rPerp);
}

// Schlick's approximation with a coloured F0 (Schlick 1994), used for conductors.
vec3 fresnelSchlick(vec3 f0, float cosI) {
  float m = 1.0 - clamp(cosI, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (vec3(1.0) - f0) * (m2 * m2 * m);
}
#endif
