#pragma once
// Errors in user input: always say where (file and line), what (the key) and how to fix it.
#include <stdexcept>
#include <string>

namespace clod {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line: key: message" (line omitted when unknown, i.e. <= 0).
std::string located_message(const std::string& file, int line, const std::string& key,
                            const std::string& message);

/// The candidate closest to `word` by edit distance, or "" if none is close.
std::string closest_word(const std::string& word,
                         const std::initializer_list<const char*>& candidates);

}  // namespace clod
