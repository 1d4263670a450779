#include "case/interface_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "case/flow_deck.hpp"
#include "grid/block_interface.hpp"

namespace freeflight::deck {

namespace {

using flow::Side;

constexpr char index_name(int d) { return "ijk"[d]; }

// The deck block a name or 1-based number stands for (0-based).
int block_of(const Table& t, const Table::NameOrNumber& id, const std::vector<BlockTables>& blocks) {
  std::string names;
  for (const BlockTables& b : blocks) names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", b.name);
  if (id.name.empty()) {
    if (id.number < 1 || id.number > std::int64_t(blocks.size()))
      t.fail("blocks", fmt::format("found block {}, expected a 1-based block number 1 to {} or a name: {}",
                                   id.number, blocks.size(), names));
    return int(id.number - 1);
  }
  int found = -1;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b].name != id.name) continue;
    if (found >= 0)
      t.fail("blocks", fmt::format("found \"{}\", which names blocks {} and {}: give the block's number or "
                                   "distinct names",
                                   id.name, found + 1, b + 1));
    found = int(b);
  }
  if (found < 0)
    t.fail("blocks", fmt::format("found \"{}\", expected the name of a block: {}", id.name, names));
  return found;
}

// The cells of a patch along each direction (the face's own direction: 1).
std::array<int, 3> extent(const IndexBox& cells, Side side) {
  std::array<int, 3> e{};
  for (int d = 0; d < 3; ++d) e[d] = d == flow::side_dir(side) ? 1 : cells.hi[d] - cells.lo[d];
  return e;
}

std::string size_text(const std::array<int, 3>& e, Side side) {
  const int d = flow::side_dir(side);
  const int a = d == 0 ? 1 : 0, b = d == 2 ? 1 : 2;
  return fmt::format("{} x {} cells ({} x {})", e[a], e[b], index_name(a), index_name(b));
}

coupling::InterfaceConfig parse_interface(const Table& t, const std::vector<BlockTables>& blocks) {
  auto label = [&](int b) { return fmt::format("block {} '{}'", b + 1, blocks[std::size_t(b)].name); };
  coupling::InterfaceConfig f;
  f.origin = file_line(t);
  const std::vector<Table::NameOrNumber> ids = t.name_or_number_list("blocks", "a block");
  t.expect(ids.size() == 2, "blocks",
           "two blocks [\"a\", \"b\"], by name or 1-based number (the same twice for a seam)");
  f.block_a = block_of(t, ids[0], blocks);
  f.block_b = block_of(t, ids[1], blocks);

  const std::vector<std::string> faces = t.string_list("faces");
  t.expect(faces.size() == 2, "faces", "two faces [\"imax\", \"imin\"], one per block");
  std::array<Side, 2> side{};
  for (int e = 0; e < 2; ++e) {
    const std::optional<Side> s = value_named<Side>(faces[std::size_t(e)]);
    if (!s)
      t.fail("faces", fmt::format("found \"{}\", expected one of imin, imax, jmin, jmax, kmin, kmax",
                                  faces[std::size_t(e)]));
    side[std::size_t(e)] = *s;
  }
  f.side_a = side[0];
  f.side_b = side[1];

  const std::array<int, 3>& na = blocks[std::size_t(f.block_a)].cells;
  const std::array<int, 3>& nb = blocks[std::size_t(f.block_b)].cells;
  f.cells_a = IndexBox{{0, 0, 0}, na};
  f.cells_b = IndexBox{{0, 0, 0}, nb};
  if (t.has("ranges")) {
    const std::vector<std::string> ranges = t.string_list("ranges");
    t.expect(ranges.size() == 2, "ranges",
             "two ranges [\"(i1,j1,k1) (i2,j2,k2)\", \"...\"], one per block (1-based cells, * the last)");
    f.cells_a = parse_region(t, "ranges", ranges[0], faces[0], na, flow::BcKind::farfield).cells;
    f.cells_b = parse_region(t, "ranges", ranges[1], faces[1], nb, flow::BcKind::farfield).cells;
  }

  const std::string_view size_key = t.has("ranges") ? "ranges" : "faces";
  const std::array<int, 3> ea = extent(f.cells_a, f.side_a), eb = extent(f.cells_b, f.side_b);
  if (t.has("transform")) {
    const grid::IndexTransform tr = parse_transform(t, "transform");
    f.transform = std::array<int, 3>{tr.cgns_code(0), tr.cgns_code(1), tr.cgns_code(2)};
    // Leaving a through its face must enter b through b's face.
    grid::BlockInterface probe;
    probe.side = f.side_a;
    probe.to_donor = tr;
    const Side enters = grid::donor_side(probe);
    if (enters != f.side_b)
      t.fail("transform",
             fmt::format("found {}, expected a transform under which leaving {} through face {} enters "
                         "{} through face {} (this one enters through face {})",
                         t.raw("transform"), label(f.block_a), flow::to_string(f.side_a), label(f.block_b),
                         flow::to_string(f.side_b), flow::to_string(enters)));
    for (int d = 0; d < 3; ++d)
      if (ea[d] != eb[tr.axis[d]])
        t.fail(size_key, fmt::format("the patches differ in size under transform {}: {} face {} has {}, {} "
                                     "face {} has {} (the first's {} runs along the second's {})",
                                     t.raw("transform"), label(f.block_a), flow::to_string(f.side_a),
                                     size_text(ea, f.side_a), label(f.block_b), flow::to_string(f.side_b),
                                     size_text(eb, f.side_b), index_name(d), index_name(tr.axis[d])));
  } else {
    // The orientation comes from the vertices later; the two sizes must agree in some order.
    std::array<int, 3> sa = ea, sb = eb;
    std::sort(sa.begin(), sa.end());
    std::sort(sb.begin(), sb.end());
    if (sa != sb)
      t.fail(size_key, fmt::format("the patches differ in size: {} face {} has {}, {} face {} has {}",
                                   label(f.block_a), flow::to_string(f.side_a), size_text(ea, f.side_a),
                                   label(f.block_b), flow::to_string(f.side_b), size_text(eb, f.side_b)));
  }
  if (f.block_a == f.block_b && f.side_a == f.side_b) {
    IndexBox common = f.cells_a;
    bool overlap = true;
    for (int d = 0; d < 3; ++d) {
      common.lo[d] = std::max(f.cells_a.lo[d], f.cells_b.lo[d]);
      common.hi[d] = std::min(f.cells_a.hi[d], f.cells_b.hi[d]);
      overlap = overlap && common.lo[d] < common.hi[d];
    }
    if (overlap)
      t.fail(size_key, fmt::format("found two patches of {} face {} that overlap: an interface joins two "
                                   "different pieces of face",
                                   label(f.block_a), flow::to_string(f.side_a)));
  }
  return f;
}

}  // namespace

grid::IndexTransform parse_transform(const Table& t, std::string_view key) {
  const std::vector<std::int64_t> v = t.integer_list(key);
  const std::string_view expected =
      "a proper orientation [t1, t2, t3]: a permutation of 1, 2, 3 with signs (a's direction d runs along "
      "b's |t[d]|, reversed when negative) whose determinant is +1";
  t.expect(v.size() == 3, key, expected);
  grid::IndexTransform tr;
  for (int d = 0; d < 3; ++d) {
    const std::int64_t c = v[std::size_t(d)];
    t.expect(c != 0 && std::abs(c) <= 3, key, expected);
    tr.axis[d] = int(std::abs(c)) - 1;
    tr.sign[d] = c < 0 ? -1 : 1;
  }
  if (!tr.proper()) {
    const bool permutation = tr.axis[0] != tr.axis[1] && tr.axis[1] != tr.axis[2] && tr.axis[0] != tr.axis[2];
    t.fail(key, fmt::format("found {}, expected {}{}", t.raw(key), expected,
                            permutation ? " (this one mirrors: determinant -1)" : " (a direction repeats)"));
  }
  return tr;
}

std::vector<Table> parse_connectivity(const Table& root, const std::vector<BlockTables>& blocks,
                                      coupling::FlowConnectivityConfig& c) {
  std::vector<Table> tables = root.tables("interface");
  for (const Table& t : tables) c.interfaces.push_back(parse_interface(t, blocks));

  if (const auto k = root.optional_table("connectivity")) {
    c.automatic = k->boolean_or("automatic", c.automatic);
    c.tolerance = k->number_or("tolerance", c.tolerance);
    k->expect(c.tolerance > 0.0 && c.tolerance < 0.1, "tolerance",
              "a coincidence tolerance relative to the local cell size, 0 < t < 0.1");
  }
  if (const auto p = root.optional_table("partition")) {
    constexpr std::int64_t most = std::int64_t(1) << 40;  // far beyond any memory
    c.max_piece_cells =
        p->integer_in_or("max_piece_cells", 0, most, 0, "0 (never split) or at least 8 cells per piece");
    p->expect(c.max_piece_cells == 0 || c.max_piece_cells >= 8, "max_piece_cells",
              "0 (never split) or at least 8 cells per piece");
  }
  return tables;
}

}  // namespace freeflight::deck
