#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/results_marker.hpp"
#include "core/error.hpp"

using namespace freeflight;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_marker_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(ResultsMarker, WrittenEntriesReadBack) {
  const fs::path d = fresh_dir("round_trip");
  {
    app::MarkerWriter w(d / app::results_marker, false);
    w.comment("run of x");
    w.file("case.toml");
    w.folder("flow_000010");
    w.file("flow_000010/flow_000010_0.vts");
  }
  const auto m = app::read_marker(d);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->files.size(), 2u);
  EXPECT_EQ(m->files[1], fs::path("flow_000010/flow_000010_0.vts"));
  ASSERT_EQ(m->folders.size(), 1u);
}

TEST(ResultsMarker, AFileWithoutTheSignatureIsNoMarker) {
  const fs::path d = fresh_dir("stray");
  std::ofstream(d / app::results_marker) << "run of /somewhere/deck.toml at noon\nfile case.toml\n";
  EXPECT_FALSE(app::read_marker(d));
}

TEST(ResultsMarker, EntriesLeavingTheFolderAreRefused) {
  const fs::path d = fresh_dir("escape");
  std::ofstream(d / app::results_marker) << app::marker_signature << "\nfile ../../home/me/thesis.tex\n";
  EXPECT_THROW(app::read_marker(d), InputError);
  EXPECT_FALSE(app::stays_inside("/etc/passwd"));
  EXPECT_FALSE(app::stays_inside("a/../../b"));
  EXPECT_FALSE(app::stays_inside("a\nb"));
  EXPECT_TRUE(app::stays_inside("plots/convergence.png"));
}
