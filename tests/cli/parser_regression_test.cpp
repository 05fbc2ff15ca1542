// Inputs the fuzz targets (tests/fuzz) found mishandled, each now refused with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli.hpp"
#include "app/run_setup.hpp"
#include "experiments/sweep_values.hpp"
#include "results/run_files.hpp"

namespace {

using gaitopt::app::UsageError;

// genome_json_fuzzer: a number too large for a double made nlohmann::json throw out_of_range,
// which escaped as "internal error" instead of a refusal naming the file.
TEST(ParserRegression, GenomeJsonWithANumberBeyondDoubleIsRefusedAsInvalidJson) {
  try {
    gaitopt::app::ParseGenomeJson(R"({"x": [0.5, 1e400]})", 65, "genome file g.json");
    FAIL() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("genome file g.json is not valid JSON"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(gaitopt::app::ParseConfigText(R"({"sim.friction": -1e999})", "c.json"), UsageError);
}

// sweep_values_fuzzer: --range 1e308:-1e308:3 overflowed b - a and gave the values -nan, inf
// (then refused later as settings, or used as folder names). Such ranges now give their values.
TEST(ParserRegression, SweepRangeWhoseSpanOverflowsGivesFiniteValues) {
  using gaitopt::experiments::ParseSweepValues;
  EXPECT_EQ(ParseSweepValues(std::nullopt, std::string("1e308:-1e308:3"), false),
            (std::vector<std::string>{"1e+308", "0", "-1e+308"}));
  EXPECT_EQ(ParseSweepValues(std::nullopt, std::string("-1.7e308:1.7e308:2"), false),
            (std::vector<std::string>{"-1.7e+308", "1.7e+308"}));
  // Ordinary ranges are unchanged: a + t (b - a).
  EXPECT_EQ(ParseSweepValues(std::nullopt, std::string("0.1:0.9:3"), false),
            (std::vector<std::string>{"0.1", "0.5", "0.9"}));
}

// best_json_fuzzer: a best.json holding a bare number (or an x with a string in it) made
// nlohmann::json throw type_error from --run DIR, reported as "internal error".
TEST(ParserRegression, RunFolderWhoseBestJsonIsNotAnObjectIsRefusedNamingIt) {
  const std::string run = ::testing::TempDir() + "/parser_regression_best_" +
                          std::to_string(::testing::UnitTest::GetInstance()->random_seed());
  std::filesystem::create_directories(run);
  for (const std::string& text : {std::string(" 7\0\0\0000.0424 -1.04,", 14), std::string("[0.5]"),
                                  std::string(R"({"objective": "gait", "x": [0.5, "a"]})"),
                                  std::string(R"({"objective": 3, "x": {}})")}) {
    std::ofstream(run + "/best.json", std::ios::binary | std::ios::trunc) << text;
    try {
      gaitopt::results::ReadRunBest(run);
      ADD_FAILURE() << "accepted " << text;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("best.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
