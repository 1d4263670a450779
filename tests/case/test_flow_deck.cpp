#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "case/case.hpp"
#include "case/deck_table.hpp"
#include "case/flow_deck.hpp"
#include "core/constants.hpp"
#include "coupling/trajectory_run.hpp"
#include "grid/generators.hpp"
#include "grid/plot3d.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

// A box of 4 x 4 x 2 cells with a symmetry plane at z = 0 (kmin), far field elsewhere, and `extra`
// (motion, time) appended.
std::string deck_with(std::string_view freestream, std::string_view motion, std::string_view time) {
  return fmt::format(R"([case]
type = "flow"
[freestream]
mach = 0.8
{}
[[block]]
generator = "box"
cells = [4, 4, 2]
  [[block.boundary]]
  kind = "farfield"
  face = "imin"
  [[block.boundary]]
  kind = "farfield"
  face = "imax"
  [[block.boundary]]
  kind = "farfield"
  face = "jmin"
  [[block.boundary]]
  kind = "farfield"
  face = "jmax"
  [[block.boundary]]
  kind = "symmetry"
  face = "kmin"
  [[block.boundary]]
  kind = "farfield"
  face = "kmax"
{}
[time]
steps = 2
{}
)",
                     freestream, motion, time);
}

coupling::FlowConfig parse(const std::string& text) {
  const auto d = Deck::parse(text, "f.toml");
  d->root().table("case").string("type");  // read by load_case before the flow sections
  return parse_flow_case(d->root());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FlowDeck, AnglesWithTheirUnitAreRead) {
  const coupling::FlowConfig c = parse(deck_with("alpha = \"2 deg\"\nbeta = \"0.01 rad\"", "", ""));
  EXPECT_NEAR(c.freestream.alpha, 2.0 * constants::deg, 1e-15);
  EXPECT_NEAR(c.freestream.beta, 0.01, 1e-15);
}

TEST(FlowDeck, ABareAngleIsRefusedWithTheSuggestion) {
  EXPECT_EQ(
      error_of(deck_with("alpha = 7.765", "", "")),
      "f.toml:5:9: freestream.alpha: found 7.765, expected an angle with its unit: \"7.765 deg\" (or rad)");
  EXPECT_EQ(error_of(deck_with("beta = \"3\"", "", "")),
            "f.toml:5:8: freestream.beta: found \"3\", expected an angle with its unit: \"3 deg\" (or rad)");
}

TEST(FlowDeck, ASymmetryPlaneMayMoveWithinItself) {
  // Sliding along x and y, and turning about the plane's normal z: the plane stays where it is.
  EXPECT_EQ(error_of(deck_with(
                "", "  [block.motion]\n  velocity = [-0.5, 0.2, 0]\n  rate = 0.3\n  axis = [0, 0, 1]",
                "integrator = \"bdf2\"\ndt = 0.01")),
            "");
}

TEST(FlowDeck, ATurnThatTiltsASymmetryPlaneIsRefused) {
  const std::string e = error_of(deck_with("", "  [block.motion]\n  rate = 0.3\n  axis = [1, 0, 0]",
                                           "integrator = \"bdf2\"\ndt = 0.01"));
  EXPECT_NE(e.find("block[1].motion.rate: block 1 'block1': the grid moves through its symmetry plane"),
            std::string::npos)
      << e;
}

TEST(FlowDeck, RotationNeedsAnUnsteadyIntegrator) {
  const std::string m = "  [block.motion]\n  rate = 0.3\n  axis = [0, 0, 1]";
  EXPECT_NE(error_of(deck_with("", m, "")).find("expected no rotation in a steady run"), std::string::npos);
  EXPECT_EQ(error_of(deck_with("", m, "integrator = \"backward_euler\"\ndt = 0.01")), "");
}

TEST(FlowDeck, IntegersAreRangeCheckedBeforeNarrowing) {
  // 2^32 + 1 once ran as 1 Newton iteration.
  EXPECT_NE(error_of(deck_with("", "", "newton_iterations = 4294967297")).find("expected 1 to 100"),
            std::string::npos);
}

TEST(EnumNames, EveryTableIsUniqueAndRoundTrips) {
  static_assert(names_unique<flow::Scheme>() && names_unique<flow::Limiter>() &&
                names_unique<flow::Integrator>() && names_unique<flow::BcKind>() &&
                names_unique<flow::Side>() && names_unique<coupling::BlockSource>() &&
                names_unique<coupling::LoadSource>() && names_unique<coupling::AeroUpdate>() &&
                names_unique<coupling::TelemetryUnits>() && names_unique<motion::AtmosphereModel>() &&
                names_unique<motion::EjectorTable>() && names_unique<motion::GravityModel>() &&
                names_unique<motion::HingeMode>() && names_unique<CaseType>());
  for (const auto& n : enum_names(flow::BcKind{})) EXPECT_EQ(value_named<flow::BcKind>(n.name), n.value);
  EXPECT_EQ(name_of(flow::Limiter::van_albada), "van_albada");
  EXPECT_EQ(name_of(static_cast<flow::Scheme>(7)), "?");  // a value missing from its table: no overrun
  EXPECT_FALSE(value_named<flow::Scheme>("hllc"));
  EXPECT_EQ(flow::to_string(flow::Side::kmax), "kmax");
}

TEST(FlowSummary, ShowsOnlyTheSettingsThatApplyAndPlot3dSizes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "freeflight_test_flow_summary";
  fs::create_directories(dir);
  grid::BoxParams p;
  p.cells = {4, 3, 2};
  const grid::StructuredBlock g = grid::make_box(p);
  grid::write_plot3d_grid(dir / "box.xyz", std::span(&g, 1), grid::Plot3dFormat{});
  std::string text = deck_with("", "", "cfl = 3.5");
  const std::string box = "generator = \"box\"\ncells = [4, 4, 2]";
  text.replace(text.find(box), box.size(), "generator = \"plot3d\"\nfile = \"box.xyz\"");
  {
    std::ofstream(dir / "steady.toml") << text;
    const std::string s = summarize(load_case(dir / "steady.toml"));
    EXPECT_NE(s.find("block 1: plot3d " + (dir / "box.xyz").string() + " block 1 4 x 3 x 2 cells"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("CFL 3.5"), std::string::npos) << s;
    EXPECT_EQ(s.find("dt"), std::string::npos) << s;
  }
  {
    std::string unsteady = text;
    unsteady.replace(unsteady.find("cfl = 3.5"), 9, "integrator = \"bdf2\"\ndt = 0.25");
    std::ofstream(dir / "unsteady.toml")
        << unsteady.replace(unsteady.find("[time]"), 6, "  [block.motion]\n  velocity = [0.3, 0, 0]\n[time]");
    const std::string s = summarize(load_case(dir / "unsteady.toml"));
    EXPECT_NE(s.find("dt 0.25"), std::string::npos) << s;
    EXPECT_EQ(s.find("CFL"), std::string::npos) << s;
    // The air at Mach 0.8 along x meets a grid moving at 0.3 along x: Mach 0.5 relative to it.
    EXPECT_NE(s.find("grid speed (0.3, 0, 0), Mach 0.5 relative to the grid"), std::string::npos) << s;
  }
  fs::remove_all(dir);
}
