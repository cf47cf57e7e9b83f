// The hit classifier is the test suite's (tests/support/hit_agreement.h, header-only), so that
// the benchmark and every agreement test count agreement with the same code.
#pragma once

#include "../../tests/support/hit_agreement.h"

namespace curtain::embree {

using test::compareClosestHits;
using test::compareOcclusion;
using test::HitAgreement;

}  // namespace curtain::embree
