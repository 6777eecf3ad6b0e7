#include "leo/sim/config/config_node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

namespace leo::sim {
namespace fs = std::filesystem;

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const ConfigNode::Entry* ConfigNode::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

std::string ConfigNode::describe() const {
  switch (kind) {
    case Kind::kNull: return "nothing";
    case Kind::kScalar: return scalar.empty() ? "''" : scalar;
    case Kind::kSequence: return "a list of " + std::to_string(items.size()) + " items";
    case Kind::kMap: return "a map";
  }
  return "?";
}

namespace {

SourceLocation locationOf(const YAML::Mark& mark, const std::string& file) { return {file, mark.line + 1, mark.column + 1}; }

// A config file is a few hundred nodes; a long waypoint list some thousands. yaml-cpp shares an
// aliased node, but the tree built here copies it at each use, so a few lines of nested aliases
// (the "billion laughs") would expand to 10^9 nodes: the budget stops that at the line doing it.
constexpr long kMaxConfigNodes = 1'000'000;
// No config is near this; /dev/zero or a misnamed data file is.
constexpr std::uintmax_t kMaxConfigFileBytes = 16u << 20;

ConfigNodePtr convert(const YAML::Node& yaml, const std::string& file, long& budget) {
  auto node = std::make_shared<ConfigNode>();
  node->where = locationOf(yaml.Mark(), file);
  if (--budget < 0)
    throw ConfigError(node->where, "more than " + std::to_string(kMaxConfigNodes) +
                                       " settings after expanding YAML aliases (an alias that repeats itself without bound?)");
  switch (yaml.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: node->kind = ConfigNode::Kind::kNull; break;
    case YAML::NodeType::Scalar:
      node->kind = ConfigNode::Kind::kScalar;
      node->scalar = yaml.Scalar();
      break;
    case YAML::NodeType::Sequence:
      node->kind = ConfigNode::Kind::kSequence;
      for (const auto& item : yaml) node->items.push_back(convert(item, file, budget));
      break;
    case YAML::NodeType::Map:
      node->kind = ConfigNode::Kind::kMap;
      for (const auto& kv : yaml) {
        const SourceLocation key_where = locationOf(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) throw ConfigError(key_where, "map keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (node->find(key)) throw ConfigError(key_where, "key '" + key + "' appears twice");
        node->entries.push_back({key, key_where, convert(kv.second, file, budget)});
      }
      break;
  }
  return node;
}

// Deep merge: overlay's map keys replace or merge into base's; the result shares subtrees.
ConfigNodePtr merge(const ConfigNodePtr& base, const ConfigNodePtr& overlay) {
  if (!base || base->kind != ConfigNode::Kind::kMap || overlay->kind != ConfigNode::Kind::kMap) return overlay;
  auto merged = std::make_shared<ConfigNode>(*base);
  merged->where = overlay->where;
  for (const auto& e : overlay->entries) {
    auto it = std::find_if(merged->entries.begin(), merged->entries.end(), [&](const ConfigNode::Entry& m) { return m.key == e.key; });
    if (it == merged->entries.end()) {
      merged->entries.push_back(e);
    } else {
      it->value = merge(it->value, e.value);
      it->key_where = e.key_where;
    }
  }
  return merged;
}

std::string displayName(const fs::path& path) { return path.lexically_normal().string(); }

ConfigNodePtr parseText(const std::string& text, const std::string& file) {
  YAML::Node yaml;
  try {
    yaml = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(locationOf(e.mark, file), "malformed YAML: " + e.msg);
  }
  long budget = kMaxConfigNodes;
  auto root = convert(yaml, file, budget);
  if (root->kind == ConfigNode::Kind::kNull) {  // an empty file is an empty map
    root->kind = ConfigNode::Kind::kMap;
    root->where = {file, 1, 1};
  }
  if (root->kind != ConfigNode::Kind::kMap)
    throw ConfigError(root->where, "expected a map of settings at the top of the file, got " + root->describe());
  return root;
}

ConfigNodePtr load(const fs::path& path, const SourceLocation* named_at, std::vector<fs::path>& chain);

ConfigNodePtr resolveExtends(const ConfigNodePtr& root, const fs::path& path, std::vector<fs::path>& chain) {
  const ConfigNode::Entry* ext = root->find("extends");
  if (!ext) return root;
  std::vector<ConfigNodePtr> names;
  if (ext->value->kind == ConfigNode::Kind::kScalar)
    names.push_back(ext->value);
  else if (ext->value->kind == ConfigNode::Kind::kSequence)
    names = ext->value->items;
  else
    throw ConfigError(ext->value->where, "key 'extends': expected a file name or a list of file names, got " + ext->value->describe());
  ConfigNodePtr base;
  for (const auto& name : names) {
    if (name->kind != ConfigNode::Kind::kScalar || name->scalar.empty())
      throw ConfigError(name->where, "key 'extends': expected a file name, got " + name->describe());
    const fs::path target = path.parent_path() / name->scalar;
    auto included = load(target, &name->where, chain);
    base = base ? merge(base, included) : included;
  }
  auto own = std::make_shared<ConfigNode>(*root);
  own->entries.erase(
      std::remove_if(own->entries.begin(), own->entries.end(), [](const ConfigNode::Entry& e) { return e.key == "extends"; }),
      own->entries.end());
  return base ? merge(base, own) : own;
}

ConfigNodePtr load(const fs::path& path, const SourceLocation* named_at, std::vector<fs::path>& chain) {
  const std::string file = displayName(path);
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  for (const auto& p : chain)
    if (p == canonical) {
      std::string cycle;
      for (const auto& q : chain) cycle += q.filename().string() + " -> ";
      throw ConfigError(named_at ? *named_at : SourceLocation{file},
                        "key 'extends': include cycle " + cycle + canonical.filename().string());
    }
  // Only a regular file of bounded size is read: a device, a FIFO or a huge file would hang or take
  // the memory before a word of it was checked.
  const auto refuse = [&](const std::string& open_or_read, const std::string& why) {
    if (named_at) throw ConfigError(*named_at, "key 'extends': " + open_or_read + " '" + file + "'" + why);
    throw ConfigError(SourceLocation{file}, open_or_read + " config file" + why);
  };
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) refuse("cannot open", " (no such file)");
  if (fs::is_directory(status)) refuse("cannot read", ": expected a regular file, got a folder");
  if (!fs::is_regular_file(status)) refuse("cannot read", ": expected a regular file, got a device, pipe or socket");
  if (const std::uintmax_t bytes = fs::file_size(path, ec); !ec && bytes > kMaxConfigFileBytes)
    refuse("cannot read", ": " + std::to_string(bytes) + " bytes, more than a config file may hold (" +
                              std::to_string(kMaxConfigFileBytes >> 20) + " MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse("cannot open", " (cannot read: permission denied?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  chain.push_back(canonical);
  auto root = resolveExtends(parseText(buffer.str(), file), path, chain);
  chain.pop_back();
  return root;
}

void collectUnused(const ConfigNode& node, const std::string& prefix, std::vector<std::pair<SourceLocation, std::string>>& out) {
  if (node.kind == ConfigNode::Kind::kMap) {
    for (const auto& e : node.entries) {
      const std::string path = prefix.empty() ? e.key : prefix + "." + e.key;
      if (!e.value->used) {
        std::string msg = "key '" + path + "': unknown key";
        if (!node.known_keys.empty()) {
          std::set<std::string> known(node.known_keys.begin(), node.known_keys.end());
          msg += " (expected one of:";
          for (const auto& k : known) msg += " " + k;
          msg += ")";
        }
        out.emplace_back(e.key_where, msg);
      } else {
        collectUnused(*e.value, path, out);
      }
    }
  } else if (node.kind == ConfigNode::Kind::kSequence) {
    for (size_t i = 0; i < node.items.size(); ++i) collectUnused(*node.items[i], prefix + "[" + std::to_string(i) + "]", out);
  }
}

}  // namespace

ConfigNodePtr loadConfigFile(const fs::path& path) {
  std::vector<fs::path> chain;
  return load(path, nullptr, chain);
}

ConfigNodePtr parseConfigText(const std::string& text, const std::string& file_name) { return parseText(text, file_name); }

void rejectUnusedKeys(const ConfigNode& root) {
  std::vector<std::pair<SourceLocation, std::string>> unused;
  collectUnused(root, "", unused);
  if (!unused.empty()) throw ConfigError(unused.front().first, unused.front().second);
}

}  // namespace leo::sim
