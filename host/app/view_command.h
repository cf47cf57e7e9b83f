// `curtain view`: the interactive preview window (host/render/window_*).
#pragma once

#include "app/cli_args.h"

namespace curtain {

// Exit status: 0, or 1 with a message (no display, bad scene, validation messages, ...).
int runView(const CliOptions& options);

}  // namespace curtain
