#include "json_document.h"

#include <exception>

namespace curtain {
namespace {

// Thrown out of the parser callback to stop at the first value that is nested too deep.
struct TooDeep {};

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string withoutPrefix(const std::string& what) {
  const size_t close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

}  // namespace

Result<Json> parseJsonDocument(const std::string& text, const std::string& name,
                               bool allowComments) {
  // The callback sees the depth of every array and object as it opens (depth 0: the root).
  const Json::parser_callback_t limitDepth = [](int depth, Json::parse_event_t event, Json&) {
    const bool opens = event == Json::parse_event_t::object_start ||
                       event == Json::parse_event_t::array_start;
    if (opens && depth >= kMaxJsonDepth) throw TooDeep{};
    return true;
  };
  try {
    return Json::parse(text, limitDepth, true, allowComments);
  } catch (const TooDeep&) {
    return makeError(name, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                               " levels (arrays and objects)");
  } catch (const Json::parse_error& e) {
    return makeError(name, "malformed JSON: " + withoutPrefix(e.what()));
  } catch (const Json::out_of_range& e) {
    return makeError(name, "malformed JSON: " + withoutPrefix(e.what()));
  } catch (const Json::exception& e) {
    return makeError(name, "malformed JSON: " + withoutPrefix(e.what()));
  } catch (const std::bad_alloc&) {
    return makeError(name, "out of memory while parsing JSON (" + std::to_string(text.size()) +
                               " bytes)");
  }
}

}  // namespace curtain
