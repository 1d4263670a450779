#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/passive_waiting.hpp"

using namespace freeflight;

namespace {

bool may_run_threads(std::vector<std::string> args) {
  args.insert(args.begin(), "freeflight");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return app::subcommand_may_run_threads(int(args.size()), argv.data());
}

std::filesystem::path write_deck(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("ff_passive_" + name + ".toml");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(PassiveWaiting, OnlyRunAndGridMayRunThreads) {
  EXPECT_TRUE(may_run_threads({"run", "deck.toml"}));
  EXPECT_TRUE(may_run_threads({"-q", "run", "deck.toml", "--threads", "2"}));
  EXPECT_TRUE(may_run_threads({"grid", "deck.toml"}));
  EXPECT_FALSE(may_run_threads({"--version"}));
  EXPECT_FALSE(may_run_threads({"check", "run.toml"}));
  EXPECT_FALSE(may_run_threads({"plot", "run"}));
  EXPECT_FALSE(may_run_threads({}));
}

TEST(PassiveWaiting, EveryDeckButATrajectoryMayRunThreads) {
  EXPECT_FALSE(app::deck_may_run_threads(write_deck("trajectory", "[case]\ntype = \"trajectory\"\n")));
  EXPECT_TRUE(app::deck_may_run_threads(write_deck("flow", "[case]\ntype = \"flow\"\n")));
  EXPECT_TRUE(app::deck_may_run_threads(write_deck("free_flight", "[case]\ntype = \"free_flight\"\n")));
  // Unreadable or without a type here (an include may hold it): counted as a flow, which costs an exec.
  EXPECT_TRUE(app::deck_may_run_threads(write_deck("broken", "[case\ntype = \"trajectory\"\n")));
  EXPECT_TRUE(app::deck_may_run_threads(write_deck("untyped", "include = [\"other.toml\"]\n")));
  EXPECT_TRUE(app::deck_may_run_threads("/nonexistent/deck.toml"));
}
