// Bad user input: carries where (file, line, key) and what was expected.
// Kept apart from internal bugs (assertions) and from solver statuses (see STYLE.md).
#pragma once

#include <stdexcept>
#include <string>

namespace colibri {

class InputError : public std::runtime_error {
 public:
  // `where` is "file:line" (or "file" when no line is known); `key` the dotted key path.
  InputError(const std::string& where, const std::string& key, const std::string& what)
      : std::runtime_error(where + ": " + (key.empty() ? std::string() : "'" + key + "': ") + what),
        where_(where),
        key_(key) {}
  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }

 private:
  std::string where_;
  std::string key_;
};

}  // namespace colibri
