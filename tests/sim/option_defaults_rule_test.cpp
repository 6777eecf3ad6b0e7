// An option's default is its struct's initial value and nothing else: a config read whose fallback
// is a literal (`r.number("pause_s", 0.0)`) states a second default beside the struct's, and the
// two drift apart (the co-located light's 300 cd in the reader against 1000 in render, before the
// keys were declared once). Reads either take the field itself as the fallback, or are required
// (`requiredNumber`, `requiredVector`, `requiredChoice`: the key is known to be there).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {
namespace fs = std::filesystem;

// A ConfigReader read whose second argument starts a literal: a number, a string, a braced list,
// true/false, or an Eigen constructor.
const std::regex kLiteralFallback(
    R"(\.(number|integer|unsignedInteger|boolean|string|choice|numbers|strings|vector<\d+>)\(\s*[^,()]+,\s*(-?\.?[0-9]|"|\{|true\b|false\b|Eigen::))");

std::string literalFallbacks(const fs::path& root) {
  std::string found;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const auto comment = line.find("//");
      if (std::regex_search(comment == std::string::npos ? line : line.substr(0, comment), kLiteralFallback))
        found += fs::relative(entry.path(), LEOSIM_SOURCE_DIR).string() + ":" + std::to_string(n) + ": " + line + "\n";
    }
  }
  return found;
}

TEST(OptionDefaults, TheRuleSeesALiteralFallback) {
  EXPECT_TRUE(std::regex_search(std::string(R"(spec.pause_s = w.number("pause_s", 0.0);)"), kLiteralFallback));
  EXPECT_TRUE(std::regex_search(std::string(R"(m.albedo = r.vector<3>("albedo_rgb", Eigen::Vector3d::Ones());)"), kLiteralFallback));
  EXPECT_TRUE(std::regex_search(std::string(R"(r.choice(panel_key, "none", names))"), kLiteralFallback));
  EXPECT_TRUE(std::regex_search(std::string(R"(st.strings("colocated", {"true"}))"), kLiteralFallback));
  EXPECT_FALSE(std::regex_search(std::string(R"(spec.pause_s = w.number("pause_s", spec.pause_s);)"), kLiteralFallback));
  EXPECT_FALSE(std::regex_search(std::string(R"(w.requiredNumber("time_s"))"), kLiteralFallback));
}

TEST(OptionDefaults, NoConfigReadWritesADefaultBesideItsStruct) {
  std::string found;
  for (const char* module : {"sim", "tools", "detect", "eventcam", "render", "core"})
    found += literalFallbacks(fs::path(LEOSIM_SOURCE_DIR) / module);
  EXPECT_EQ(found, "") << "read with the field as the fallback (its struct's default) or with a required read";
}

}  // namespace
