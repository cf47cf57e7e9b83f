// `curtain converge`: error against run time per sampler (host/render/convergence.h), written by
// host/report/convergence_report.h as DIR/convergence.csv, DIR/convergence.svg (and .png where
// rsvg-convert exists), DIR/summary.md, DIR/reference.exr and DIR/images/<sampler>_<spp>.png.
#pragma once

#include "app/cli_args.h"

namespace curtain {

// Exit status: 0, or 1 after printing the error.
int runConverge(const CliOptions& options);

}  // namespace curtain
