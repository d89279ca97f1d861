// Where one map of a case was written: its file, dotted key path and line, and the line of
// each key given in it (keys of maps nested in it as "flight.forward_velocity"). Kept in the
// specs so that checks made after reading, which involve two keys, can name the line of the
// key at fault without reading the file again.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace colibri {

struct SourceLines {
  std::string file;
  std::string path;  // dotted key path of the map, "" at the top level
  int line = 0;      // line of the map (1-based; 0: not read from a file)
  std::vector<std::pair<std::string, int>> keys;  // key given -> its line

  bool has(const std::string& key) const {
    for (const auto& k : keys)
      if (k.first == key) return true;
    return false;
  }
  // The key's line, or the map's when the key was not given (where it is missing).
  int line_of(const std::string& key) const {
    for (const auto& k : keys)
      if (k.first == key) return k.second;
    return line;
  }
  std::string where(const std::string& key) const {
    return file + ":" + std::to_string(line_of(key));
  }
  std::string key_path(const std::string& key) const {
    if (key.empty()) return path;
    return path.empty() ? key : path + "." + key;
  }
  // Adds the keys of a map nested under `key`.
  void add(const std::string& key, const SourceLines& nested) {
    for (const auto& k : nested.keys) keys.emplace_back(key + "." + k.first, k.second);
  }
};

}  // namespace colibri
