#pragma once
// Running the `spacecurve` executable from tests: exit code, stdout, stderr, and what it left in a folder.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.h"

namespace spacecurve::test {
namespace fs = std::filesystem;

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// FNV-1a 64 of a file's bytes: the input checksum the bad-input matrix compares before and after.
inline std::uint64_t checksum(const fs::path& path) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : readFile(path)) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

/// Lines of stderr that are not "spacecurve ...: warning: ..." lines (a plan's evidence warnings).
inline long linesBesidesWarnings(const std::string& err) {
  long lines = 0;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.find(": warning: ") == std::string::npos) ++lines;
  return lines;
}

struct CliRun {
  int exit_code;
  std::string out, err;
};

/// Runs `[prefix] spacecurve ARGS` in `dir`; stdout and stderr go to files outside it. A signal gives
/// 128 + its number, as a shell reports it. `prefix` is e.g. an environment assignment or setpriv.
inline CliRun runCli(const fs::path& dir, const std::string& args, const std::string& prefix = "") {
  const fs::path out = dir.parent_path() / (dir.filename().string() + ".stdout");
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string command = "cd '" + dir.string() + "' && " + prefix + " '" SPACECURVE_CLI "' " + args +
                              " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliRun run{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), readFile(out), readFile(err)};
  fs::remove(out);
  fs::remove(err);
  return run;
}

inline std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.insert(e.path().lexically_relative(dir).string());
  return names;
}

/// A fresh scratch folder per test, named after it, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = scratchDir("cli"); }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

/// The same fixture under the name the convert and config tests use.
using TempDirTest = Cli;

}  // namespace spacecurve::test
