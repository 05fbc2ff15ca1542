// The command table (app/commands.hpp): dispatch, the help index and docs/commands.md's list all
// come from its rows.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "objective/input_error.hpp"

namespace {

using gaitopt::app::Commands;

TEST(CommandTable, NamesAreUniqueAndEachIsFoundAndInTheHelpIndex) {
  std::set<std::string> names;
  const std::string usage = gaitopt::app::UsageText();
  for (const auto& command : Commands()) {
    EXPECT_TRUE(names.insert(command.name).second) << command.name;
    ASSERT_NE(command.run, nullptr) << command.name;
    EXPECT_EQ(gaitopt::app::FindCommand(command.name), &command);
    EXPECT_NE(usage.find("  " + std::string(command.name) + " "), std::string::npos)
        << command.name;
    EXPECT_NE(usage.find(command.summary), std::string::npos) << command.name;
  }
  EXPECT_EQ(names.size(), 16u);
  EXPECT_EQ(gaitopt::app::FindCommand("nosuch"), nullptr);
  const std::string all = gaitopt::app::CommandNames();
  EXPECT_EQ(all.rfind("evaluate, optimize, ", 0), 0u) << all;
  EXPECT_NE(all.find(" or report"), std::string::npos) << all;
}

TEST(CommandTable, DocsCommandsListsEveryRowAndNoOther) {
  std::ifstream in(std::string(GAITOPT_SOURCE_DIR) + "/docs/commands.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  // Rows "| `NAME` | summary |" of the list.
  const std::regex row(R"(\| `([a-z]+)` \| (.*) \|)");
  std::set<std::string> listed;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[1];
    listed.insert(name);
    const auto* command = gaitopt::app::FindCommand(name);
    ASSERT_NE(command, nullptr) << "docs/commands.md lists '" << name << "', not a command";
    EXPECT_EQ((*it)[2].str(), command->summary) << name;
  }
  for (const auto& command : Commands())
    EXPECT_TRUE(listed.count(command.name)) << "docs/commands.md lacks " << command.name;
}

// The flag of a field comes from the option table the command parsed, not from a list.
TEST(FlagsFromStructure, AFieldIsNamedByTheOptionThatFillsItAndOthersKeepTheirNames) {
  namespace po = boost::program_options;
  po::options_description options("test");
  options.add_options()("first-seed", po::value<int>(), "S")("extend", "e")(
      "out", po::value<std::string>(), "D");
  po::variables_map vm;
  const char* argv[] = {"flags_test", "--first-seed", "3"};
  ASSERT_TRUE(gaitopt::app::ParseCommandLine(3, const_cast<char**>(argv), options, "usage", &vm));
  using gaitopt::objective::InputError;
  EXPECT_EQ(gaitopt::app::ForCommandLine(InputError("first_seed", "0", ">= 1", "first_seed 0 bad")),
            "--first-seed 0 bad");
  EXPECT_EQ(
      gaitopt::app::ForCommandLine(InputError("sim.friction", "-1", "> 0", "sim.friction -1")),
      "sim.friction -1");
  // A field that no option of this command fills keeps its name (`fresh` is not an option here).
  EXPECT_EQ(gaitopt::app::ForCommandLine(InputError("nosuch_field", "", "", "nosuch_field x")),
            "nosuch_field x");
  EXPECT_EQ(gaitopt::app::ForCommandLine(
                InputError("set `extend` to add them, `fresh` to start afresh, or another `out`")),
            "set --extend to add them, fresh to start afresh, or another --out");
}

}  // namespace
