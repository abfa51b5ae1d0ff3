// Library errors name configuration parameters in backquotes, never command-line flags (issue 15: 49
// messages in library code named flags, and the YAML loader found its line by searching the message for
// `--flag`). The command line shows each parameter as the running command's option.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_app.h"
#include "parameter_flags.h"
#include "spacecurve/common/error.h"
#include "spacecurve/planner/planner.h"

namespace spacecurve::tools {
namespace {
namespace fs = std::filesystem;

// Every long option of every command of the program.
std::set<std::string> everyFlag() {
  auto cli = makeCliApp();
  std::set<std::string> flags;
  for (const CLI::App* command : cli->app.get_subcommands({}))
    for (const CLI::Option* opt : command->get_options())
      for (const std::string& name : opt->get_lnames()) flags.insert("--" + name);
  return flags;
}

// The string literals of a C++ source, comments left out (enough for this tree: no raw strings, no
// comment markers inside literals that matter here).
std::vector<std::string> stringLiterals(const std::string& text) {
  std::vector<std::string> out;
  enum { kCode, kLine, kBlock, kString, kChar } state = kCode;
  std::string current;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i], next = i + 1 < text.size() ? text[i + 1] : '\0';
    switch (state) {
      case kCode:
        if (c == '/' && next == '/')
          state = kLine;
        else if (c == '/' && next == '*')
          state = kBlock;
        else if (c == '"')
          state = kString, current.clear();
        else if (c == '\'')
          state = kChar;
        break;
      case kLine:
        if (c == '\n') state = kCode;
        break;
      case kBlock:
        if (c == '*' && next == '/') state = kCode, ++i;
        break;
      case kString:
        if (c == '\\')
          current += text[++i];
        else if (c == '"')
          state = kCode, out.push_back(current);
        else
          current += c;
        break;
      case kChar:
        if (c == '\\')
          ++i;
        else if (c == '\'')
          state = kCode;
        break;
    }
  }
  return out;
}

TEST(ParameterFlags, NoLibrarySourceNamesACommandLineFlag) {
  const fs::path root = fs::path(SPACECURVE_SAMPLES_DIR).parent_path();
  const std::set<std::string> flags = everyFlag();
  ASSERT_GT(flags.size(), 50u);
  std::size_t files = 0;
  for (const char* module : {"common", "io", "filters", "fitting", "curves", "poses", "planner", "render"})
    for (const auto& entry : fs::recursive_directory_iterator(root / module)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".h" && ext != ".hpp") continue;
      ++files;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      static const std::regex kFlag("--[a-z][a-z-]*");
      for (const std::string& literal : stringLiterals(text.str())) {
        for (auto it = std::sregex_iterator(literal.begin(), literal.end(), kFlag);
             it != std::sregex_iterator(); ++it)
          EXPECT_EQ(flags.count(it->str()), 0u)
              << entry.path().string() << ": \"" << literal << "\" names the flag " << it->str();
      }
    }
  EXPECT_GT(files, 100u);
}

TEST(ParameterFlags, BackquotedParametersBecomeTheCommandsOptions) {
  auto cli = makeCliApp();
  EXPECT_EQ(flagFor(*cli->plan, "speed"), "--speed");
  EXPECT_EQ(flagFor(*cli->plan, "sampling.step"), "--step");
  EXPECT_EQ(flagFor(*cli->plan, "max_angle_deg"), "--max-angle");
  EXPECT_EQ(flagFor(*cli->plan, "max_tangent_error_deg"), "--max-tangent-error");
  EXPECT_EQ(flagFor(*cli->plan, "surface_normals.max_distance"), "--max-surface-distance");
  EXPECT_EQ(flagFor(*cli->plan, "noise_dimensions"), "");  // no option sets it
  EXPECT_EQ(flagFor(*cli->convert, "pcd"), "--pcd-format");
  EXPECT_EQ(flagFor(*cli->fit, "distance_threshold"), "--threshold");
  EXPECT_EQ(flagFor(*cli->fit, "min_inlier_fraction"), "--min-inliers");
  EXPECT_EQ(flagFor(*cli->plan, "choice.point"), "--cylinder-near");
  EXPECT_EQ(
      withFlags(*cli->plan,
                "`speed`: 0 is not a speed; expected `smoothing` or a larger `max_angle_deg`, not "
                "`noise_dimensions`"),
      "--speed: 0 is not a speed; expected --smoothing or a larger --max-angle, not `noise_dimensions`");
  EXPECT_EQ(withFlags(*cli->plan, "an odd ` quote"), "an odd ` quote");
  // The parameter at fault travels with the error.
  planner::PlannerConfig config;
  config.method = planner::Method::kPaper;
  config.normal = planner::NormalKind::kCylinder;
  try {
    config.validate();
    ADD_FAILURE() << "a cylinder normal without the robust method was taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.parameter(), "normal");
    EXPECT_EQ(std::string(e.what()),
              "`normal`: cylinder needs the recovered axis; expected `method` robust with it");
    EXPECT_EQ(withFlags(*cli->plan, e.what()),
              "--normal: cylinder needs the recovered axis; expected --method robust with it");
  }
}

}  // namespace
}  // namespace spacecurve::tools
