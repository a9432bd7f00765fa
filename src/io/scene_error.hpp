#pragma once
// Errors in user input: always say where (file and line), what (the key) and how to fix it.
#include <initializer_list>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace clod {

/// The scene reader's name for InputError (exit 2): one type for every bad input.
using SceneError = InputError;

/// The candidate closest to `word` by edit distance, or "" if none is close.
std::string closest_word(const std::string& word,
                         const std::initializer_list<const char*>& candidates);
std::string closest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace clod
