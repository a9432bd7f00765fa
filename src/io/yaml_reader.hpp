#pragma once
// Typed, strict access to one YAML node of a scene, with errors that name file, line and key.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

/// yaml-cpp's own exceptions, whose texts ("bad conversion", "operator[] call on a scalar") mean
/// nothing to a user, as an InputError naming the file and line: for what the typed readers
/// below did not catch.
[[noreturn]] void throw_yaml_error(const YAML::Exception& e, const std::string& file);

/// Applies one "dotted.path=yaml-value" override (list entries by index) to a document; the
/// `--set` of every command. Throws SceneError naming `file`.
void apply_yaml_override(YAML::Node root, const std::string& assignment, const std::string& file);

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path, const std::string& file);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  int line() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const char* key) const {
    return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
  }
  std::size_t size() const { return node_.size(); }
  const YAML::Node& node() const { return node_; }

  /// Rejects keys not in `allowed`, suggesting the closest allowed key.
  void allow_only(std::initializer_list<const char*> allowed) const;
  void allow_only(const std::vector<std::string>& allowed) const;
  void expect_map() const;
  void expect_sequence() const;

  YamlReader child(const char* key) const;  ///< required
  YamlReader at(std::size_t index) const;
  /// The entries of this mapping in file order, keys checked to be plain names given once.
  std::vector<std::pair<std::string, YamlReader>> entries() const;

  double number(const char* key) const;  ///< required
  double number(const char* key, double fallback) const;
  double positive(const char* key) const;
  double positive(const char* key, double fallback) const;
  double non_negative(const char* key, double fallback) const;
  long long integer(const char* key, long long fallback) const;
  /// A count-like whole number that must lie in [min, max] (a bound keeps a typing mistake
  /// from allocating without end, and the value within an int).
  long long integer(const char* key, long long fallback, long long min, long long max) const;
  bool boolean(const char* key, bool fallback) const;
  std::string text(const char* key) const;  ///< required
  std::string text(const char* key, const std::string& fallback) const;
  Vec3 vec3(const char* key) const;  ///< required
  Vec3 vec3(const char* key, const Vec3& fallback) const;
  double as_number() const;     ///< this node itself
  std::string as_text() const;  ///< this node itself, a single value

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail(const char* key, const std::string& message) const;

 private:
  std::string key_path(const char* key) const;
  std::string key_text(const YAML::Node& key) const;
  std::string unique_key(const YAML::Node& key, std::vector<std::string>& seen) const;
  YAML::Node node_;
  std::string path_;
  std::string file_;
};

}  // namespace clod
