// `curtain merge PART.exr... [-o out.png] [--exr out.exr] [--report] [--allow-gaps]`: adds the
// partials' sums by the accumulation contract (core/partial_image.h, docs/scale_out.md), writes
// the image (PNG through the render's own resolve kernel, so exposure and tone mapping are the
// render's; EXR linear) and prints the merged half-buffer error estimate.
#pragma once

#include "app/cli_args.h"

namespace curtain {

int runMerge(const CliOptions& options);

}  // namespace curtain
