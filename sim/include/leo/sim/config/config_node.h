#pragma once
// A YAML document as a tree whose every node remembers the file, line and column it was written at,
// after `extends:` files have been merged in. Only sim/config knows YAML; the modules get plain structs.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "leo/core/error.h"

namespace leo::sim {

struct SourceLocation {
  std::string file;
  int line = 0;             // 1-based; 0 when unknown
  int column = 0;           // 1-based
  std::string str() const;  // "file:line:column"
};

class ConfigError : public InputError {
 public:
  ConfigError(const SourceLocation& where, const std::string& what) : InputError(where.str() + ": " + what), where_(where) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

class ConfigNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry {
    std::string key;
    SourceLocation key_where;
    std::shared_ptr<ConfigNode> value;
  };

  Kind kind = Kind::kNull;
  SourceLocation where;
  std::string scalar;
  std::vector<std::shared_ptr<ConfigNode>> items;  // kSequence
  std::vector<Entry> entries;                      // kMap, in file order

  const Entry* find(const std::string& key) const;
  std::string describe() const;  // how a value is shown after "got": its text, or "a map", ...

  // Bookkeeping for the unused-key check: readers mark what they consume.
  mutable bool used = false;
  mutable std::vector<std::string> known_keys;  // keys a reader asked for in this map
};

using ConfigNodePtr = std::shared_ptr<ConfigNode>;

// Loads a YAML file and merges the files named by its top-level `extends:` (a path or a list of
// paths, relative to the file; later ones override earlier ones, the file itself overrides all).
// Maps merge key by key, anything else is replaced. Errors (missing file, malformed YAML, include
// cycle, bad `extends`) throw ConfigError at the place they were written.
ConfigNodePtr loadConfigFile(const std::filesystem::path& path);
ConfigNodePtr parseConfigText(const std::string& text, const std::string& file_name);

// Every map key that no reader asked for, as one error at its location (the first in file order).
void rejectUnusedKeys(const ConfigNode& root);

}  // namespace leo::sim
