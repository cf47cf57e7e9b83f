// Double-precision ray-primitive intersections of the oracle. Each returns the smallest t with
// tMin < t < tMax (open interval), or nothing. They are the independent references that the
// shader intersection tests compare against, so they favour clarity and accuracy over speed.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "ray.h"

namespace curtain::oracle {

// Moller & Trumbore 1997, "Fast, Minimum Storage Ray/Triangle Intersection", in double. Edges and
// vertices count as inside (u >= 0, v >= 0, u + v <= 1). Zero-area triangles never hit
// (docs/whitted.md), nor do rays parallel to the triangle's plane. When `barycentrics` is given,
// it receives (u, v) of the hit: p = (1-u-v) v0 + u v1 + v v2.
std::optional<double> intersectTriangle(const Ray& ray, const glm::dvec3& v0, const glm::dvec3& v1,
                                        const glm::dvec3& v2, double tMin, double tMax,
                                        glm::dvec2* barycentrics = nullptr);

// Haines, Guenther & Akenine-Moller 2019, "Precision Improvements for Ray/Sphere Intersection"
// (Ray Tracing Gems ch. 7): the discriminant from the perpendicular distance of the centre to the
// ray, and the two roots by the cancellation-free pair q/a, c/q. The first root in range: from
// outside the near side, from inside the far side.
std::optional<double> intersectSphere(const Ray& ray, const glm::dvec3& center, double radius,
                                      double tMin, double tMax);

// The lateral surface of a truncated cone (NFF "c": open, no caps) between the disk of radius
// `baseRadius` around `base` and the disk of radius `apexRadius` around `apex`, both perpendicular
// to the axis; a cylinder when the radii are equal. The surface is |q| = r(h) with h the axial
// coordinate from `base`, q the radial vector and r linear in h, kept where 0 <= h <= |apex-base|.
// A zero-length axis never hits.
std::optional<double> intersectCone(const Ray& ray, const glm::dvec3& base, double baseRadius,
                                    const glm::dvec3& apex, double apexRadius, double tMin,
                                    double tMax);

// Outward unit normal of that cone surface at a point p on it: the gradient of |q| - r(h),
// q/|q| - (dr/dh) axis. At the tip of a pointed cone (q = 0) it is the axis direction.
glm::dvec3 coneNormal(const glm::dvec3& p, const glm::dvec3& base, double baseRadius,
                      const glm::dvec3& apex, double apexRadius);

// Axial fraction h / |apex - base| of a point (0 at the base disk, 1 at the apex disk).
double coneAxialFraction(const glm::dvec3& p, const glm::dvec3& base, const glm::dvec3& apex);

}  // namespace curtain::oracle
