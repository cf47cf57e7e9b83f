// Homogeneous participating media (docs/media.md; records in shared/media.h): phase functions,
// the ball that confines a global medium, transmittance over a segment, and the two distance
// samplers of single scattering: equiangular for point-like lights (Kulla & Fajardo 2012,
// "Importance Sampling Techniques for Path Tracing in Participating Media", sec. 4) and
// exponential, proportional to sigma e^(-sigma s), truncated to the segment (the free-flight
// density of pbrt-v4's homogeneous medium, restricted to [ta, tb]). Pure functions: the kernel
// binds the Medium[] buffer itself.
#ifndef CURTAIN_LIB_MEDIA_GLSL
#define CURTAIN_LIB_MEDIA_GLSL
#include "lib/common.glsl"
#include "shared/media.h"

const float INV_FOUR_PI = 0.07957747154594767;

float phaseIsotropic() { return INV_FOUR_PI; }

// (3 / (16 pi)) (1 + cos^2).
float phaseRayleigh(float c) { return 0.05968310365946075 * (1.0 + c * c); }

// Henyey & Greenstein 1941, (1 - g^2) / (4 pi (1 + g^2 - 2 g c)^1.5), |g| < 1.
float phaseHenyeyGreenstein(float c, float g) {
  float den = 1.0 + g * g - 2.0 * g * c;
  return INV_FOUR_PI * (1.0 - g * g) / (den * sqrt(den));
}

// Cornette & Shanks 1992: (3 / (8 pi)) (1 - g^2) (1 + c^2) / ((2 + g^2) (1 + g^2 - 2 g c)^1.5).
// Normalised for every |g| < 1; its mean cosine is not g (it is 3g(4 + g^2) / (5(2 + g^2))).
float phaseCornetteShanks(float c, float g) {
  float den = 1.0 + g * g - 2.0 * g * c;
  return 0.11936620731892150 * (1.0 - g * g) * (1.0 + c * c) / ((2.0 + g * g) * den * sqrt(den));
}

// The medium's phase function at cos theta = c (shared/media.h: the angle between the light's
// direction of travel before and after scattering).
float mediumPhase(Medium m, float c) {
  c = clamp(c, -1.0, 1.0);
  if (m.phase == PHASE_RAYLEIGH) return phaseRayleigh(c);
  if (m.phase == PHASE_HENYEY_GREENSTEIN) return phaseHenyeyGreenstein(c, m.g);
  if (m.phase == PHASE_CORNETTE_SHANKS) return phaseCornetteShanks(c, m.g);
  return phaseIsotropic();
}

// Rayleigh's law for spectral transport (shared/media.h): sigmaSRef (lambdaRef / lambda)^4.
float rayleighSigmaS(float sigmaSRef, float lambdaRef, float lambda) {
  float r = lambdaRef / lambda;
  float r2 = r * r;
  return sigmaSRef * r2 * r2;
}

vec3 mediumSigmaT(Medium m) { return m.sigmaA + m.sigmaS; }

bool isMedium(Medium m) { return maxComponent(m.sigmaA + m.sigmaS) > 0.0; }

// The part [t0, t1] of the segment o + t d, 0 <= t <= tEnd (d unit), that lies in the medium:
// the whole segment when it is unbounded (radius 0), else its overlap with the ball. False when
// empty. The ball's roots by Ray Tracing Gems ch. 7 (Haines et al. 2019): the discriminant from
// the perpendicular offset, the near root from the far one's product, so that a camera 1e-5
// radii inside a planet-sized ball keeps its exit distance.
bool mediumInterval(Medium m, vec3 o, vec3 d, float tEnd, out float t0, out float t1) {
  t0 = 0.0;
  t1 = tEnd;
  if (!(m.radius > 0.0)) return tEnd > 0.0;
  vec3 f = o - m.center;
  float b = -dot(f, d);
  vec3 perp = f + b * d;
  float disc = (m.radius - length(perp)) * (m.radius + length(perp));
  if (!(disc >= 0.0)) return false;
  float q = b + (b >= 0.0 ? sqrt(disc) : -sqrt(disc));
  float c = (length(f) - m.radius) * (length(f) + m.radius);
  float ra = q != 0.0 ? c / q : 0.0;
  float rb = q;
  float lo = min(ra, rb), hi = max(ra, rb);
  t0 = max(lo, 0.0);
  t1 = min(hi, tEnd);
  return t1 > t0;
}

// exp(-sigmaT len) per channel; a channel with sigmaT 0 is 1 even for an infinite length.
vec3 transmittanceOver(vec3 sigmaT, float len) {
  vec3 tau = sigmaT * len;
  return mix(exp(-tau), vec3(1.0), equal(sigmaT, vec3(0.0)));
}

// The medium's transmittance along o + t d, 0 <= t <= tEnd (tEnd may be INFINITY).
vec3 mediumTransmittance(Medium m, vec3 o, vec3 d, float tEnd) {
  float t0, t1;
  if (!mediumInterval(m, o, d, tEnd, t0, t1)) return vec3(1.0);
  return transmittanceOver(mediumSigmaT(m), t1 - t0);
}

// ---- Equiangular sampling (Kulla & Fajardo 2012) ----------------------------------------------
// For a light at p and the segment o + t d, ta <= t <= tb (tb may be INFINITY): with delta the
// ray parameter of the point nearest p and D its distance from p, t = delta + D tan(theta),
// theta uniform over [thetaA, thetaB], so pdf(t) = D / ((thetaB - thetaA) (D^2 + (t - delta)^2)),
// proportional to the light's 1 / r^2. The angles themselves are never formed: near +-pi/2
// (a segment far from the light's foot point) float atan cannot tell them apart. The range is
// the angle between (D, xa) and (D, xb), atan2(D (tb - ta), D^2 + xa xb) with xa = ta - delta,
// and a sample is reached from ta by tan's addition theorem (phi = u (thetaB - thetaA)):
//   t - ta = tan(phi) (D^2 + xa^2) / (D - xa tan(phi)).
struct Equiangular {
  float delta;
  float dist;   // D > 0
  float ta;
  float xa;     // ta - delta
  float span;   // thetaB - thetaA, in (0, pi)
};

Equiangular equiangularSetup(vec3 o, vec3 d, vec3 p, float ta, float tb) {
  Equiangular e;
  e.delta = dot(p - o, d);
  e.dist = max(length(p - (o + e.delta * d)), 1e-30);
  e.ta = ta;
  e.xa = ta - e.delta;
  float xb = tb - e.delta;
  e.span = isinf(tb) ? atan(e.dist, e.xa)
                     : atan(e.dist * (tb - ta), e.dist * e.dist + e.xa * xb);
  return e;
}

float equiangularPdfAtOffset(Equiangular e, float x) {  // x = t - delta
  return e.dist / (e.span * (e.dist * e.dist + x * x));
}

float equiangularPdf(Equiangular e, float t) { return equiangularPdfAtOffset(e, t - e.delta); }

// The inverse CDF at u in [0, 1), and its pdf (0 when rounding takes it past an infinite end).
// For phi < pi / 2 the form above; beyond (only when the segment starts before the light's foot
// point, xa < 0) the same divided by tan(phi), with cot(phi) = -tan(phi - pi / 2):
//   t - ta = (D^2 + xa^2) / (-xa - D tan(phi - pi / 2)).
// Both denominators vanish only at the true pole (thetaA + phi = pi / 2, t infinite).
float equiangularSample(Equiangular e, float u, out float pdf) {
  float phi = u * e.span;
  float r2 = e.dist * e.dist + e.xa * e.xa;
  float s;
  if (phi < 0.5 * PI) {
    float tp = tan(phi);
    s = tp * (r2 / (e.dist - e.xa * tp));
  } else {
    s = r2 / (-e.xa - e.dist * tan(phi - 0.5 * PI));
  }
  if (!(s >= 0.0) || isinf(s)) {
    pdf = 0.0;
    return INFINITY;
  }
  pdf = equiangularPdfAtOffset(e, e.xa + s);
  return e.ta + s;
}

// ---- Exponential sampling truncated to [ta, tb] -----------------------------------------------
// pdf(t) = sigma e^(-sigma (t - ta)) / (1 - e^(-sigma (tb - ta))); uniform when sigma L ~ 0
// (L = tb - ta finite). GLSL has no expm1 or log1p, and lavapipe's log is too coarse near 1 for
// Kahan's and Goldberg's rounding-cancelling forms, so below 0.1 both are Taylor series (the
// first omitted term is below 2e-8 relative there), above it the plain forms (at most ~10 eps
// from the cancellation).
float oneMinusExpNeg(float x) {  // 1 - e^-x, x >= 0
  if (x >= 0.1) return 1.0 - exp(-x);
  return x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x * (1.0 / 120.0)))));
}
float negLogOneMinus(float y) {  // -log(1 - y), 0 <= y < 1
  if (y >= 0.1) return -log(1.0 - y);
  float s = 1.0 / 8.0;
  for (int k = 7; k >= 1; --k) s = 1.0 / float(k) + y * s;
  return y * s;
}

float exponentialPdf(float sigma, float ta, float tb, float t) {
  float len = tb - ta;
  if (!(sigma * len > 1e-7)) return 1.0 / len;
  return sigma * exp(-sigma * (t - ta)) / oneMinusExpNeg(sigma * len);
}

float exponentialSample(float sigma, float ta, float tb, float u, out float pdf) {
  float len = tb - ta;
  float t;
  if (!(sigma * len > 1e-7)) {
    t = ta + u * len;  // sigma L ~ 0: uniform (never with an infinite segment: sigma > 0 there)
  } else {
    t = ta + negLogOneMinus(u * oneMinusExpNeg(sigma * len)) / sigma;
    t = min(t, tb);
  }
  pdf = exponentialPdf(sigma, ta, tb, t);
  return t;
}
#endif
