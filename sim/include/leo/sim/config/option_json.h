#pragma once
// An options struct's values as JSON, through its visit() (leo/core/option_archive.h): every key it
// declares with the value it holds, nested sections as objects, enums by name. The run manifest
// records the options a run used this way, defaults included.
#include <nlohmann/json.hpp>
#include <string>

#include "leo/core/option_archive.h"

namespace leo::sim {

class OptionJsonArchive {
 public:
  explicit OptionJsonArchive(nlohmann::json& out) : out_(out) {}

  template <class Value>
  void operator()(const char* key, const Value& v, const char*) { out_[key] = v; }

  template <class Enum>
  void choice(const char* key, const Enum& v, OptionChoices<Enum> choices, const char*) {
    const char* name = optionChoiceName(choices, v);
    out_[key] = name ? nlohmann::json(name) : nlohmann::json(nullptr);
  }

  template <class Options>
  void section(const char* key, Options& v, const char*) {
    nlohmann::json sub = nlohmann::json::object();
    OptionJsonArchive a(sub);
    v.visit(a);
    out_[key] = std::move(sub);
  }

  template <class Options>
  void inlined(Options& v) { v.visit(*this); }

 private:
  nlohmann::json& out_;
};

// visit() is not const (the read archive writes through it), so the values are visited on a copy.
template <class Options>
nlohmann::json optionsJson(Options options) {
  nlohmann::json out = nlohmann::json::object();
  OptionJsonArchive a(out);
  options.visit(a);
  return out;
}

}  // namespace leo::sim
