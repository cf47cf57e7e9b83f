// The oracle's height fields as a primitive kind: the walk (heightfield.h) and the hit record.
#include "heightfield.h"
#include "primitive_kinds.h"

namespace curtain::oracle {

namespace {

// bary carries the cell; u, v become the hit's continuous grid coordinates.
void fillHeightfield(const WorldHeightfield& f, glm::dvec2 cell, const glm::dvec3& p, Hit& hit) {
  glm::dvec2 grid;
  glm::dvec3 n = heightfieldNormal(f, glm::ivec2(cell), p, &grid);
  hit.geometricNormal = n;
  hit.shadingNormal = n;
  hit.u = grid.x;
  hit.v = grid.y;
  hit.material = f.material;
}

size_t heightfieldCount(const World& w) { return w.heightfields.size(); }

// bary receives the cell hit.
std::optional<double> heightfieldIntersect(const World& w, uint32_t i, const Ray& ray, double tMin,
                                           double tMax, double, glm::dvec2* bary) {
  auto h = intersectHeightfield(ray, w.heightfields[i], tMin, tMax);
  if (!h) return std::nullopt;
  if (bary) *bary = glm::dvec2(h->cell);
  return h->t;
}

void heightfieldSurface(const World& w, uint32_t i, const glm::dvec3& p, glm::dvec2 cell, double,
                        Hit& hit) {
  fillHeightfield(w.heightfields[i], cell, p, hit);
}

}  // namespace

const OracleKind& oracleHeightfields() {
  static const OracleKind kind{gpu::PRIM_HEIGHTFIELD, false, heightfieldCount, heightfieldIntersect,
                               heightfieldSurface};
  return kind;
}

}  // namespace curtain::oracle
