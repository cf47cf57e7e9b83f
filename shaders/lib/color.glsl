// Colour encoding for display.
#ifndef CURTAIN_LIB_COLOR_GLSL
#define CURTAIN_LIB_COLOR_GLSL
// The sRGB transfer function (IEC 61966-2-1), clamped to [0, 1]; NaN maps to 0.
float linearToSrgb(float c) {
  if (!(c > 0.0)) return 0.0;
  if (c >= 1.0) return 1.0;
  return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
uint packSrgb8(vec3 linear) {
  uvec3 v = uvec3(round(vec3(linearToSrgb(linear.r), linearToSrgb(linear.g),
                             linearToSrgb(linear.b)) * 255.0));
  return v.r | (v.g << 8) | (v.b << 16) | (255u << 24);
}
#endif
