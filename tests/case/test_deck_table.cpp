#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "case/deck_table.hpp"
#include "flow/schemes.hpp"

using namespace freeflight;
using namespace freeflight::deck;

namespace {

// Runs f and returns the InputError message it throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::unique_ptr<Deck> parse(std::string_view text) { return Deck::parse(text, "store.toml"); }

}  // namespace

TEST(DeckTable, ReadsQuantitiesWithAndWithoutUnits) {
  const auto d = parse(R"(
[body]
mass = "62.7 slug"
length = 3.5
cg = ["10 ft", 0, "-2 in"]
stations = ["1 ft", "2 ft"]
steps = 40
name = "mk84"
)");
  const Table body = d->root().table("body");
  EXPECT_NEAR(body.quantity("mass", Dimension::mass), 62.7 * 14.593902937206364, 1e-9);
  EXPECT_EQ(body.quantity("length", Dimension::length), 3.5);
  const Vec3 cg = body.vec3("cg", Dimension::length);
  EXPECT_NEAR(cg.x, 3.048, 1e-15);
  EXPECT_EQ(cg.y, 0.0);
  EXPECT_NEAR(cg.z, -0.0508, 1e-15);
  EXPECT_EQ(body.quantity_list("stations", Dimension::length).size(), 2u);
  EXPECT_EQ(body.integer("steps"), 40);
  EXPECT_EQ(body.string("name"), "mk84");
  EXPECT_EQ(body.quantity_or("absent", Dimension::time, 7.0), 7.0);
  EXPECT_NO_THROW(d->finish());
}

TEST(DeckTable, UnknownUnitNamesFileLineColumnKeyAndValidUnits) {
  const auto d = parse("[case]\n\n[body]\nmass = \"62.7 slugz\"\n");
  EXPECT_EQ(error_of([&] { d->root().table("body").quantity("mass", Dimension::mass); }),
            "store.toml:4:8: body.mass: unknown unit \"slugz\" (mass units: kg, g, slug, lbm)");
}

TEST(DeckTable, UnknownKeySuggestsTheNearest) {
  const auto d = parse("[body]\nmass = 1\nintertia = 2\n");
  const Table body = d->root().table("body");
  body.quantity("mass", Dimension::mass);
  body.quantity_or("inertia", Dimension::inertia, 0);
  EXPECT_EQ(error_of([&] { d->finish(); }),
            "store.toml:3:1: body.intertia: unknown key (did you mean \"inertia\"?)");
}

TEST(DeckTable, UnknownTableAtTopLevelIsReported) {
  const auto d = parse("[case]\nname = \"x\"\n[bodyy]\nmass = 1\n");
  const Table root = d->root();
  root.table("case").string_or("name", "");
  root.optional_table("body");
  EXPECT_EQ(error_of([&] { d->finish(); }), "store.toml:3:2: bodyy: unknown key (did you mean \"body\"?)");
}

TEST(DeckTable, MissingRequiredKeyAndWrongTypes) {
  const auto d = parse("[body]\nname = 3\nflag = \"yes\"\ncount = 2.5\ncg = [1, 2]\n");
  const Table body = d->root().table("body");
  EXPECT_EQ(error_of([&] { body.quantity("mass", Dimension::mass); }),
            "store.toml:1:1: body.mass: missing required key");
  EXPECT_EQ(error_of([&] { body.string("name"); }),
            "store.toml:2:8: body.name: found 3 (an integer), expected a string");
  EXPECT_EQ(error_of([&] { body.boolean("flag"); }),
            "store.toml:3:8: body.flag: found \"yes\" (a string), expected true or false");
  EXPECT_EQ(error_of([&] { body.integer("count"); }),
            "store.toml:4:9: body.count: found 2.5 (a number), expected an integer");
  EXPECT_NE(error_of([&] { body.vec3("cg", Dimension::length); }).find("expected an array of three values"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { body.quantity("name", Dimension::none); }), "");
  EXPECT_NE(error_of([&] { body.quantity("flag", Dimension::mass); }).find("expected a mass"),
            std::string::npos);
}

TEST(DeckTable, UnitOnADimensionlessNumberIsRefused) {
  const auto d = parse("[flow]\nmach = \"2 ft\"\n");
  EXPECT_EQ(error_of([&] { d->root().table("flow").number("mach"); }),
            "store.toml:2:8: flow.mach: found \"2 ft\", expected a plain number without a unit");
}

TEST(DeckTable, RangeCheckShowsTheValueAsWritten) {
  const auto d = parse("[body]\nmass = \"-3 kg\"\n");
  const Table body = d->root().table("body");
  const double m = body.quantity("mass", Dimension::mass);
  EXPECT_EQ(error_of([&] { body.expect(m > 0, "mass", "a positive mass"); }),
            "store.toml:2:8: body.mass: found \"-3 kg\", expected a positive mass");
}

TEST(DeckTable, ChoiceListsTheValidNames) {
  using flow::Scheme;
  const auto d = parse("[numerics]\nscheme = \"rose\"\nlimiter = \"minmod\"\n");
  const Table n = d->root().table("numerics");
  EXPECT_EQ(error_of([&] { n.choice<Scheme>("scheme"); }),
            "store.toml:2:10: numerics.scheme: found \"rose\", expected one of \"roe\", \"steger_warming\"");
  EXPECT_EQ(n.choice_or("other", Scheme::steger_warming), Scheme::steger_warming);
  EXPECT_EQ(n.choice_or("limiter", flow::Limiter::van_albada), flow::Limiter::minmod);
}

TEST(DeckTable, ArraysOfTablesAreNumberedInPaths) {
  const auto d = parse("[[fin]]\nangle = \"10 deg\"\n[[fin]]\nangle = \"10 degs\"\n");
  const std::vector<Table> fins = d->root().tables("fin");
  ASSERT_EQ(fins.size(), 2u);
  EXPECT_NEAR(fins[0].quantity("angle", Dimension::angle), 0.17453292519943295, 1e-15);
  EXPECT_EQ(error_of([&] { fins[1].quantity("angle", Dimension::angle); }),
            "store.toml:4:9: fin[2].angle: unknown unit \"degs\" (angle units: rad, deg)");
  EXPECT_TRUE(d->root().tables("absent").empty());
}

TEST(DeckTable, SyntaxErrorNamesTheLine) {
  const std::string e = error_of([] { parse("[body]\nmass = = 3\n"); });
  EXPECT_EQ(e.rfind("store.toml:2:", 0), 0u) << e;
}

TEST(Deck, IncludesMergeWithTheIncludingFileWinning) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "freeflight_test_include";
  fs::create_directories(dir);
  std::ofstream(dir / "store.toml") << "[body]\nmass = \"10 kg\"\nlength = \"2 m\"\n";
  std::ofstream(dir / "main.toml")
      << "include = [\"store.toml\"]\n[body]\nmass = \"20 kg\"\n[case]\nname = \"m\"\n";
  const auto d = Deck::load(dir / "main.toml");
  const Table body = d->root().table("body");
  EXPECT_EQ(body.quantity("mass", Dimension::mass), 20.0);
  EXPECT_EQ(body.quantity("length", Dimension::length), 2.0);
  // An error in the included file names that file and its line.
  std::ofstream(dir / "store.toml") << "[body]\nmass = \"10 kg\"\nlength = \"2 mm2\"\n";
  const auto d2 = Deck::load(dir / "main.toml");
  const std::string e = error_of([&] { d2->root().table("body").quantity("length", Dimension::length); });
  EXPECT_NE(e.find("store.toml:3:10: body.length: unknown unit \"mm2\""), std::string::npos) << e;
  // A cycle is an error, not a hang.
  std::ofstream(dir / "store.toml") << "include = \"main.toml\"\n";
  EXPECT_NE(error_of([&] { Deck::load(dir / "main.toml"); }).find("include cycle"), std::string::npos);
  std::ofstream(dir / "main.toml") << "include = [\"nothere.toml\"]\n";
  EXPECT_NE(error_of([&] { Deck::load(dir / "main.toml"); }).find("no such file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Deck, IncludesOfDirectoriesDevicesPipesAndHugeFilesAreInputErrors) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "freeflight_test_include_kinds";
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  auto include_error = [&](const std::string& target) {
    std::ofstream(dir / "main.toml") << "include = \"" << target << "\"\n";
    return error_of([&] { Deck::load(dir / "main.toml"); });
  };
  EXPECT_NE(include_error("sub").find("sub is a directory, expected a deck file"), std::string::npos);
  EXPECT_NE(include_error("/dev/zero").find("/dev/zero is not a regular file"), std::string::npos);
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_NE(include_error("pipe").find("is not a regular file"), std::string::npos);  // no hang
  {
    std::ofstream big(dir / "big.toml");
    const std::string line = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 17 * 1024; ++i) big << line;  // 17 MiB of comments
  }
  EXPECT_NE(include_error("big.toml").find("big.toml is larger than 16 MiB"), std::string::npos);
  // The deck itself follows the same rules.
  EXPECT_NE(error_of([&] { Deck::load("/dev/zero"); }).find("/dev/zero is not a regular file"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(DeckTable, NamesOrNumbersAndStringLists) {
  const auto d =
      parse("blocks = [\"left\", 2]\nzone = \"wing\"\nn = 3\nbad = [\"a\", 2.5]\nfaces = [\"imin\", 1]\n");
  const Table t = d->root();
  const std::vector<Table::NameOrNumber> b = t.name_or_number_list("blocks", "a block");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].name, "left");
  EXPECT_EQ(b[1].name, "");
  EXPECT_EQ(b[1].number, 2);
  EXPECT_EQ(t.name_or_number("zone", "a zone").name, "wing");
  EXPECT_EQ(t.name_or_number("n", "a zone").number, 3);
  EXPECT_EQ(
      error_of([&] { t.name_or_number_list("bad", "a block"); }),
      "store.toml:4:13: bad: found 2.5 (a number), expected a block by name (a string) or 1-based number");
  EXPECT_EQ(
      error_of([&] { t.name_or_number_list("n", "a block"); }),
      "store.toml:3:5: n: found 3 (an integer), expected an array, each a block by name or 1-based number");
  EXPECT_EQ(error_of([&] { t.string_list("faces"); }),
            "store.toml:5:18: faces: found 1 (an integer), expected a string");
  EXPECT_EQ(error_of([&] { d->finish(); }), "");
}
