#pragma once
// The text of a JSON document whose strings come from the user: file and folder names, column
// and material names, --set values. Linux allows any byte in a file name, and a table or a scene
// may be in Latin-1; nlohmann::json's dump() throws on bytes that are not UTF-8, which would
// turn a finished run or analysis into an internal error. Here they are written as U+FFFD.
// Header-only, for every module that writes JSON.
#include <string>

#include <nlohmann/json.hpp>

namespace clod {

/// `json.dump(indent)`, with bytes that are not UTF-8 replaced by U+FFFD.
inline std::string json_text(const nlohmann::json& json, int indent = -1) {
  return json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace clod
