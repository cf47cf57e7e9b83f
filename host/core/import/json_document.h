// Parsing JSON text that may be hostile (a scene or a glTF file from anywhere): every nlohmann
// exception becomes an Error, and nesting deeper than kMaxJsonDepth is refused while parsing,
// before anything downstream (a recursive dump, tinygltf's recursive value conversion) could
// exhaust the stack on it.
#pragma once

#include <string>

#include "../error.h"
#include "json_fields.h"

namespace curtain {

// Arrays and objects nested deeper than this are an error. Curtain scenes nest about 6 deep and
// glTF files about 10 (extras and extensions may add a few more).
inline constexpr int kMaxJsonDepth = 128;

// Parses `text` (comments allowed when `allowComments`). Errors: "<name>: malformed JSON: <why>"
// (nlohmann's reason, e.g. "number overflow parsing '1e999'" for a number beyond double's range)
// and "<name>: JSON nested deeper than 128 levels (arrays and objects)".
Result<Json> parseJsonDocument(const std::string& text, const std::string& name,
                               bool allowComments);

}  // namespace curtain
