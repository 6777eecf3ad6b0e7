// The bad-input corpus (tests/bad_inputs/*.cases, format in its README): every case must end in exit
// code 2 with one line naming what was wrong, within its time and memory, having written nothing and
// changed nothing that was there.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace {
namespace fs = std::filesystem;

struct FileStep {
  enum Kind { kText, kTextCrlf, kCopy, kRandomBytes, kTruncate, kMkdir } kind;
  std::string name, text;
  long long count = 0;
};

struct Case {
  std::string source;  // FILE:LINE of its ### line
  std::string name;
  std::vector<FileStep> files;
  std::string args;
  std::string expect;
  int timeout_s = 30;
};

std::string substituted(std::string s) {
  const std::string key = "{src}";
  for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p)) s.replace(p, key.size(), LEOSIM_SOURCE_DIR);
  return s;
}

std::string testName(const std::string& file_stem, const std::string& name) {
  std::string out = file_stem + "_";
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::vector<Case> readCorpus() {
  std::vector<Case> cases;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(LEOSIM_SOURCE_DIR) / "tests/bad_inputs"))
    if (e.path().extension() == ".cases") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::ifstream in(file);
    std::string line;
    int line_no = 0;
    const auto fail = [&](const std::string& why) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + why + ": " + line);
    };
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty() || (line[0] == '#' && line.rfind("### ", 0) != 0)) continue;
      std::istringstream words(line);
      std::string verb;
      words >> verb;
      std::string rest;
      std::getline(words, rest);
      if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
      if (verb == "###") {
        cases.push_back({file.string() + ":" + std::to_string(line_no), testName(file.stem().string(), rest), {}, {}, {}, 30});
        continue;
      }
      if (cases.empty()) fail("a directive before the first ### case");
      Case& c = cases.back();
      if (verb == "file" || verb == "file-crlf") {
        FileStep step{verb == "file" ? FileStep::kText : FileStep::kTextCrlf, rest, {}, 0};
        const std::string eol = verb == "file" ? "\n" : "\r\n";
        while (std::getline(in, line) && (++line_no, line != ".")) step.text += substituted(line) + eol;
        c.files.push_back(step);
      } else if (verb == "copy" || verb == "bytes" || verb == "truncate") {
        std::istringstream parts(rest);
        std::string name, what;
        parts >> name >> what;
        if (what.empty()) fail("expected NAME and a source or count");
        if (verb == "copy")
          c.files.push_back({FileStep::kCopy, name, substituted(what), 0});
        else
          c.files.push_back({verb == "bytes" ? FileStep::kRandomBytes : FileStep::kTruncate, name, {}, std::stoll(what)});
      } else if (verb == "mkdir") {
        c.files.push_back({FileStep::kMkdir, rest, {}, 0});
      } else if (verb == "run") {
        c.args = substituted(rest);
      } else if (verb == "expect") {
        c.expect = substituted(rest);
      } else if (verb == "timeout") {
        c.timeout_s = std::stoi(rest);
      } else {
        fail("unknown directive");
      }
    }
  }
  for (const Case& c : cases)
    if (c.args.empty() || c.expect.empty()) throw std::runtime_error(c.source + ": a case needs run and expect");
  return cases;
}

const std::vector<Case>& corpus() {
  static const std::vector<Case> cases = readCorpus();
  return cases;
}

void makeFiles(const Case& c, const fs::path& dir) {
  for (const FileStep& f : c.files) {
    const fs::path p = dir / f.name;
    if (f.kind != FileStep::kMkdir && p.has_parent_path()) fs::create_directories(p.parent_path());
    switch (f.kind) {
      case FileStep::kText:
      case FileStep::kTextCrlf: std::ofstream(p, std::ios::binary) << f.text; break;
      case FileStep::kCopy: fs::copy_file(f.text, p, fs::copy_options::overwrite_existing); break;
      case FileStep::kRandomBytes: {
        std::mt19937 rng(static_cast<unsigned>(f.count));
        std::string bytes(static_cast<size_t>(f.count), '\0');
        for (char& b : bytes) b = static_cast<char>(rng() & 0xff);
        std::ofstream(p, std::ios::binary) << bytes;
        break;
      }
      case FileStep::kTruncate: fs::resize_file(p, static_cast<std::uintmax_t>(f.count)); break;
      case FileStep::kMkdir: fs::create_directories(p); break;
    }
  }
}

// Every regular file under dir with its contents: what a failing command must leave as it was.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = leo::testing::readFile(e.path());
  return files;
}

struct Outcome {
  int rc;
  std::string output;
};

// The command in dir, under a wall-clock limit and a 12 GiB address-space limit (a case that would
// take the machine's memory fails here instead).
Outcome runIn(const fs::path& dir, const Case& c) {
  const std::string cmd = "cd '" + dir.string() + "' && ulimit -v 12582912 && exec timeout -k 5 " + std::to_string(c.timeout_s) + " " +
                          LEOSIM_CLI_PATH + " " + c.args + " 2>&1 </dev/null";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

class BadInput : public ::testing::TestWithParam<size_t> {};

TEST_P(BadInput, ExitsTwoWithOneLineAndWritesNothing) {
  const Case& c = corpus()[GetParam()];
  leo::testing::TempDir dir;
  makeFiles(c, dir.path());
  const auto before = snapshot(dir.path());
  const Outcome r = runIn(dir.path(), c);
  SCOPED_TRACE(c.source + ": leosim " + c.args);
  EXPECT_NE(r.rc, 124) << "timed out after " << c.timeout_s << " s";
  EXPECT_EQ(r.rc, 2) << r.output;
  const std::string prefix = "leosim: error: ";
  EXPECT_EQ(r.output.rfind(prefix, 0), 0u) << r.output;
  EXPECT_TRUE(!r.output.empty() && r.output.find('\n') == r.output.size() - 1) << "not one line:\n" << r.output;
  EXPECT_NE(r.output.find(c.expect), std::string::npos) << "expected the message to hold\n  " << c.expect << "\ngot\n  " << r.output;
  for (const char ch : r.output) EXPECT_TRUE(ch == '\n' || static_cast<unsigned char>(ch) >= ' ') << "a control byte in the message";
  const auto after = snapshot(dir.path());
  for (const auto& [name, contents] : before) {
    const auto it = after.find(name);
    EXPECT_TRUE(it != after.end() && it->second == contents) << name << " was removed or changed";
  }
  for (const auto& [name, contents] : after) EXPECT_TRUE(before.count(name)) << name << " was written";
}

std::string caseName(const ::testing::TestParamInfo<size_t>& info) { return corpus()[info.param].name; }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::Range<size_t>(0, corpus().size()), caseName);

TEST(BadInputCorpus, HoldsAtLeast150DistinctCases) {
  std::map<std::string, std::string> names;
  for (const Case& c : corpus()) EXPECT_TRUE(names.emplace(c.name, c.source).second) << c.source << ": the name of " << names[c.name];
  EXPECT_GE(corpus().size(), 150u);
}

}  // namespace
