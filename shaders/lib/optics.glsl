// Reflection, refraction and Fresnel terms. Directions point along the ray; n is the unit normal
// on the side the ray arrives from (dot(d, n) < 0).
#ifndef CURTAIN_LIB_OPTICS_GLSL
#define CURTAIN_LIB_OPTICS_GLSL

vec3 reflectDir(vec3 d, vec3 n) { return d - 2.0 * dot(d, n) * n; }

// Snell's law with eta = n1 / n2; returns false on total internal reflection.
bool refractDir(vec3 d, vec3 n, float eta, out vec3 t) {
  float cosI = -dot(d, n);
  float sin2T = eta * eta * max(0.0, 1.0 - cosI * cosI);
  t = vec3(0.0);
  if (sin2T >= 1.0) return false;
  float cosT = sqrt(1.0 - sin2T);
  t = normalize(eta * d + (eta * cosI - cosT) * n);
  return true;
}

// Exact unpolarised Fresnel reflectance of a dielectric interface (eta = n1 / n2), 1 on total
// internal reflection. cosI is clamped to [0, 1] so grazing rays tend to 1 without NaN.
float fresnelDielectric(float cosI, float eta) {
  cosI = clamp(cosI, 0.0, 1.0);
  float sin2T = eta * eta * (1.0 - cosI * cosI);
  if (sin2T >= 1.0) return 1.0;
  float cosT = sqrt(1.0 - sin2T);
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
