// The built-in default scene: Whitted's 1980 composition (a mirror sphere and a glass sphere over
// a red and yellow checkerboard, two point lights, a blue sky), in classic Whitted terms.
#pragma once

#include "scene.h"

namespace curtain {

Scene makeWhittedScene();

}  // namespace curtain
