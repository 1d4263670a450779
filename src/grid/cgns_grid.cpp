#include "grid/cgns_grid.hpp"

#include <cgnslib.h>
#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "grid/metrics.hpp"

namespace freeflight::grid {

namespace {

using Index3 = std::array<int, 3>;

// The library's status as text for a message.
std::string reason() { return cg_get_error(); }

// Closes a file opened for reading on every path out.
class OpenCgns {
 public:
  OpenCgns(const std::filesystem::path& file, int mode) {
    if (cg_open(file.c_str(), mode, &m_fn) != CG_OK) m_fn = -1;
  }
  OpenCgns(const OpenCgns&) = delete;
  OpenCgns& operator=(const OpenCgns&) = delete;
  ~OpenCgns() {
    if (m_fn >= 0) cg_close(m_fn);
  }
  bool ok() const { return m_fn >= 0; }
  int fn() const { return m_fn; }
  // Closes now and reports whether the library closed it cleanly.
  bool close() {
    const int fn = m_fn;
    m_fn = -1;
    return cg_close(fn) == CG_OK;
  }

 private:
  int m_fn = -1;
};

std::string range_text(const Index3& a, const Index3& b) {
  return fmt::format("({}, {}, {})-({}, {}, {})", a[0], a[1], a[2], b[0], b[1], b[2]);
}

struct Face {
  Side side = Side::imin;
  IndexBox cells;  // the boundary layer of cells under the patch
};

// The face patch of a block with `vertices` vertex counts spanned by the 1-based vertex range begin..end
// (either order per direction), or a description of why it is none.
std::optional<Face> face_of(const Index3& begin, const Index3& end, const Index3& vertices,
                            std::string& why) {
  Index3 lo{}, hi{};
  int constant = -1, constants = 0;
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::min(begin[d], end[d]);
    hi[d] = std::max(begin[d], end[d]);
    if (lo[d] < 1 || hi[d] > vertices[d]) {
      why = fmt::format("{} is outside the zone's ({}, {}, {}) vertices", range_text(begin, end), vertices[0],
                        vertices[1], vertices[2]);
      return std::nullopt;
    }
    if (lo[d] == hi[d]) {
      constant = d;
      ++constants;
    }
  }
  if (constants != 1 || (lo[constant] != 1 && lo[constant] != vertices[constant])) {
    why = fmt::format(
        "{} is not a face patch (one index fixed at the zone's first or last plane, the other two spanning "
        "at "
        "least one cell)",
        range_text(begin, end));
    return std::nullopt;
  }
  Face f;
  const bool high = lo[constant] == vertices[constant] && vertices[constant] > 1;
  f.side = side_of(constant, high);
  for (int d = 0; d < 3; ++d) {
    f.cells.lo[d] = lo[d] - 1;
    f.cells.hi[d] = hi[d] - 1;
  }
  f.cells.lo[constant] = high ? vertices[constant] - 2 : 0;
  f.cells.hi[constant] = f.cells.lo[constant] + 1;
  return f;
}

Index3 to_index3(const cgsize_t* p) { return {int(p[0]), int(p[1]), int(p[2])}; }

class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : m_path(file), m_file(file.string()) {}

  CgnsGrid read() {
    check_regular_file();
    OpenCgns f(m_path, CG_MODE_READ);
    if (!f.ok()) fail(fmt::format("cannot be opened as a CGNS file: {}", reason()));
    m_fn = f.fn();
    read_base();
    read_zones();
    for (int z = 1; z <= int(m_grid.blocks.size()); ++z) {
      read_connectivity(z);
      read_boundaries(z);
    }
    complete_interfaces();
    for (const StructuredBlock& b : m_grid.blocks) validate_geometry(b);
    return std::move(m_grid);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("CGNS file {}: {}", m_file, what));
  }
  [[noreturn]] void fail_zone(int z, const std::string& node, const std::string& what) const {
    throw InputError(
        fmt::format("CGNS file {}: zone {} '{}', {}: {}", m_file, z, m_zone_names[z - 1], node, what));
  }

  void check_regular_file() const {
    std::error_code ec;
    const auto status = std::filesystem::status(m_path, ec);
    if (status.type() == std::filesystem::file_type::not_found) fail("cannot be opened: no such file");
    if (ec) fail(fmt::format("cannot be opened: {}", ec.message()));
    if (status.type() != std::filesystem::file_type::regular)
      fail(status.type() == std::filesystem::file_type::directory ? "is a directory, expected a CGNS file"
                                                                  : "is not a regular file");
  }

  void read_base() {
    int nbases = 0;
    if (cg_nbases(m_fn, &nbases) != CG_OK) fail(fmt::format("cannot read its bases: {}", reason()));
    if (nbases < 1) fail("has no CGNSBase_t node (no grid)");
    char name[33] = {};
    int cell_dim = 0, phys_dim = 0;
    if (cg_base_read(m_fn, m_base, name, &cell_dim, &phys_dim) != CG_OK)
      fail(fmt::format("cannot read base 1: {}", reason()));
    if (cell_dim != 3 || phys_dim != 3)
      fail(
          fmt::format("base '{}' has cell dimension {} and physical dimension {}: freeflight reads 3-D grids "
                      "(make a 2-D case one cell thick)",
                      name, cell_dim, phys_dim));
  }

  void read_zones() {
    int nzones = 0;
    if (cg_nzones(m_fn, m_base, &nzones) != CG_OK) fail(fmt::format("cannot count its zones: {}", reason()));
    if (nzones < 1) fail("base 1 has no zones");
    for (int z = 1; z <= nzones; ++z) {
      char name[33] = {};
      cgsize_t size[9] = {};
      if (cg_zone_read(m_fn, m_base, z, name, size) != CG_OK)
        fail(fmt::format("cannot read zone {}: {}", z, reason()));
      m_zone_names.emplace_back(name);
      CGNS_ENUMT(ZoneType_t) type{};
      if (cg_zone_type(m_fn, m_base, z, &type) != CG_OK)
        fail_zone(z, "ZoneType", fmt::format("cannot be read: {}", reason()));
      if (type != CGNS_ENUMV(Structured))
        fail_zone(z, "ZoneType",
                  fmt::format("is {}: freeflight reads structured zones only", cg_ZoneTypeName(type)));
      int index_dim = 0;
      if (cg_index_dim(m_fn, m_base, z, &index_dim) != CG_OK || index_dim != 3)
        fail_zone(z, "IndexDimension", fmt::format("is {}, expected 3 (a 3-D structured zone)", index_dim));
      const Index3 nv = to_index3(size);
      if (nv[0] < 2 || nv[1] < 2 || nv[2] < 2)
        fail_zone(z, "ZoneSize",
                  fmt::format("({}, {}, {}) vertices: freeflight needs at least 2 per direction", nv[0],
                              nv[1], nv[2]));
      m_vertices.push_back(nv);
      m_index_of.emplace(name, z - 1);
      StructuredBlock b(name, z - 1, {nv[0] - 1, nv[1] - 1, nv[2] - 1}, m_file);
      read_coordinates(z, b);
      extrapolate_ghost_vertices(b);
      m_grid.blocks.push_back(std::move(b));
    }
    if (m_index_of.size() != m_zone_names.size()) fail("two zones of base 1 have the same name");
  }

  void read_coordinates(int z, StructuredBlock& b) {
    if (cg_goto(m_fn, m_base, "Zone_t", z, "GridCoordinates_t", 1, "end") != CG_OK)
      fail_zone(z, "GridCoordinates", "is missing");
    int rind[6] = {};
    if (cg_rind_read(rind) == CG_OK &&
        std::any_of(std::begin(rind), std::end(rind), [](int r) { return r != 0; }))
      fail_zone(z, "GridCoordinates", "has rind planes, which freeflight does not read");
    const Index3 nv = m_vertices[std::size_t(z - 1)];
    const std::size_t n = std::size_t(nv[0]) * nv[1] * nv[2];
    std::vector<double> xyz[3];
    const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    cgsize_t rmin[3] = {1, 1, 1}, rmax[3] = {nv[0], nv[1], nv[2]};
    for (int c = 0; c < 3; ++c) {
      xyz[c].resize(n);
      // The library converts single to double precision.
      if (cg_coord_read(m_fn, m_base, z, names[c], CGNS_ENUMV(RealDouble), rmin, rmax, xyz[c].data()) !=
          CG_OK)
        fail_zone(z, fmt::format("GridCoordinates/{}", names[c]),
                  fmt::format("cannot be read ({}); freeflight needs Cartesian CoordinateX, CoordinateY, "
                              "CoordinateZ",
                              reason()));
    }
    std::size_t m = 0;
    for_each_index(b.vertex_box(), [&](int i, int j, int k) {
      b.set_vertex(i, j, k, Vec3{xyz[0][m], xyz[1][m], xyz[2][m]});
      ++m;
    });
  }

  void read_connectivity(int z) {
    int nconns = 0;
    if (cg_nconns(m_fn, m_base, z, &nconns) == CG_OK && nconns > 0)
      fail_zone(z, "ZoneGridConnectivity",
                "holds a general GridConnectivity_t node: freeflight reads point-matched interfaces as "
                "GridConnectivity1to1_t (Zone1to1) only");
    int n = 0;
    if (cg_n1to1(m_fn, m_base, z, &n) != CG_OK) n = 0;  // no ZoneGridConnectivity: nothing to join
    for (int c = 1; c <= n; ++c) {
      char cname[33] = {}, dname[33] = {};
      cgsize_t range[6] = {}, drange[6] = {};
      int transform[3] = {};
      if (cg_1to1_read(m_fn, m_base, z, c, cname, dname, range, drange, transform) != CG_OK)
        fail_zone(z, fmt::format("GridConnectivity1to1 {}", c), fmt::format("cannot be read: {}", reason()));
      BlockInterface f = interface_of(z, cname, dname, range, drange, transform);
      read_periodic(z, c, cname, f);
      check_coincident(z, cname, f);
      m_grid.interfaces.push_back(std::move(f));
    }
  }

  // A translational periodic pair (GridConnectivityProperty/Periodic): SIDS's Translation carries this
  // zone's face onto the donor's, so the receiver is the donor minus it. The library stores it in single
  // precision; check_coincident puts the vertices' own double-precision offset in its place.
  void read_periodic(int z, int c, const std::string& cname, BlockInterface& f) const {
    float center[3] = {}, angle[3] = {}, translation[3] = {};
    if (cg_1to1_periodic_read(m_fn, m_base, z, c, center, angle, translation) != CG_OK)
      return;  // not periodic
    if (angle[0] != 0.0f || angle[1] != 0.0f || angle[2] != 0.0f)
      fail_zone(z, fmt::format("ZoneGridConnectivity/{}/GridConnectivityProperty/Periodic", cname),
                fmt::format("RotationAngle ({}, {}, {}): freeflight joins translated periodic faces only",
                            angle[0], angle[1], angle[2]));
    f.translation = Vec3{-double(translation[0]), -double(translation[1]), -double(translation[2])};
  }

  // Every vertex of the receiver's face lies on its donor vertex (plus the periodic translation), to 1e-6 of
  // the patch's smallest edge: the tolerance of automatic interface detection (FlowConnectivityConfig).
  void check_coincident(int z, const std::string& cname, BlockInterface& f) const {
    const StructuredBlock& r = m_grid.blocks[std::size_t(f.block)];
    const StructuredBlock& o = m_grid.blocks[std::size_t(f.donor)];
    const int d = side_dir(f.side);
    IndexBox face{f.cells.lo, {f.cells.hi[0] + 1, f.cells.hi[1] + 1, f.cells.hi[2] + 1}};
    face.lo[d] = side_is_high(f.side) ? f.cells.hi[d] : 0;
    face.hi[d] = face.lo[d] + 1;
    double h = std::numeric_limits<double>::infinity();
    for_each_index(face, [&](int i, int j, int k) {
      for (int e = 0; e < 3; ++e) {
        std::array<int, 3> n{i, j, k};
        if (e == d || ++n[e] >= face.hi[e]) continue;
        h = std::min(h, norm(r.vertex(n[0], n[1], n[2]) - r.vertex(i, j, k)));
      }
    });
    const double tol = 1e-6 * h;
    auto donor_of = [&](int i, int j, int k) {
      const auto b = f.to_donor.vertex({i, j, k});
      return o.vertex(b[0], b[1], b[2]);
    };
    const std::string node = fmt::format("ZoneGridConnectivity/{}", cname);
    if (norm(f.translation) > 0.0) {
      const Vec3 exact =
          r.vertex(face.lo[0], face.lo[1], face.lo[2]) - donor_of(face.lo[0], face.lo[1], face.lo[2]);
      // Single precision: 2^-24 relative per component; 1e-6 of the length leaves room for three.
      if (norm(exact - f.translation) > 1e-6 * norm(f.translation) + tol)
        fail_zone(z, node,
                  fmt::format(
                      "the periodic Translation ({}, {}, {}) does not carry this face onto the donor's: the "
                      "vertices are ({}, {}, {}) apart",
                      -f.translation.x, -f.translation.y, -f.translation.z, -exact.x, -exact.y, -exact.z));
      f.translation = exact;
    }
    for_each_index(face, [&](int i, int j, int k) {
      const double gap = norm(r.vertex(i, j, k) - (donor_of(i, j, k) + f.translation));
      if (gap > tol)
        fail_zone(
            z, node,
            fmt::format(
                "vertex ({}, {}, {}) lies {:.3g} from its donor vertex under Transform ({}, {}, {}), over "
                "1e-6 of the patch's smallest edge ({:.3g}): the faces are not point-matched",
                i + 1, j + 1, k + 1, gap, f.to_donor.cgns_code(0), f.to_donor.cgns_code(1),
                f.to_donor.cgns_code(2), h));
    });
  }

  BlockInterface interface_of(int z, const std::string& cname, const std::string& dname,
                              const cgsize_t* range, const cgsize_t* drange, const int* transform) const {
    const std::string node = fmt::format("ZoneGridConnectivity/{}", cname);
    const auto donor = m_index_of.find(dname);
    if (donor == m_index_of.end())
      fail_zone(z, node, fmt::format("names donor zone '{}', which base 1 lacks", dname));
    IndexTransform t;
    for (int d = 0; d < 3; ++d) {
      const int code = transform[d];
      if (code == 0 || std::abs(code) > 3)
        fail_zone(z, node,
                  fmt::format("Transform ({}, {}, {}) is not a signed permutation of 1, 2, 3", transform[0],
                              transform[1], transform[2]));
      t.axis[d] = std::abs(code) - 1;
      t.sign[d] = code > 0 ? 1 : -1;
    }
    if (!t.proper())
      fail_zone(z, node,
                fmt::format("Transform ({}, {}, {}) is {}", transform[0], transform[1], transform[2],
                            t.axis[0] == t.axis[1] || t.axis[1] == t.axis[2] || t.axis[0] == t.axis[2]
                                ? "not a permutation of 1, 2, 3"
                                : "a mirror (determinant -1): it cannot join two right-handed zones"));
    const Index3 b1 = to_index3(range), e1 = to_index3(range + 3);
    const Index3 b2 = to_index3(drange), e2 = to_index3(drange + 3);
    // Index2 = T.(Index1 - Begin1) + Begin2; in 0-based vertices b = T.a + offset.
    for (int d = 0; d < 3; ++d) t.offset[t.axis[d]] = (b2[t.axis[d]] - 1) - t.sign[d] * (b1[d] - 1);
    Index3 end0{e1[0] - 1, e1[1] - 1, e1[2] - 1};
    const Index3 mapped = t.vertex(end0);
    if (mapped != Index3{e2[0] - 1, e2[1] - 1, e2[2] - 1})
      fail_zone(
          z, node,
          fmt::format("Transform ({}, {}, {}) maps PointRange {} onto {}, not PointRangeDonor {}",
                      transform[0], transform[1], transform[2], range_text(b1, e1),
                      range_text(b2, {mapped[0] + 1, mapped[1] + 1, mapped[2] + 1}), range_text(b2, e2)));
    std::string why;
    const std::optional<Face> face = face_of(b1, e1, m_vertices[std::size_t(z - 1)], why);
    if (!face) fail_zone(z, node, "PointRange " + why);
    const std::optional<Face> dface = face_of(b2, e2, m_vertices[std::size_t(donor->second)], why);
    if (!dface) fail_zone(z, node, fmt::format("PointRangeDonor (in zone '{}') {}", dname, why));
    BlockInterface f;
    f.block = z - 1;
    f.side = face->side;
    f.cells = face->cells;
    f.donor = donor->second;
    f.to_donor = t;
    f.origin = fmt::format("{}:{}/{}", m_file, m_zone_names[std::size_t(z - 1)], cname);
    if (donor_side(f) != dface->side)
      fail_zone(z, node,
                fmt::format("Transform ({}, {}, {}) pairs this zone's {} face with the donor's {} face, but "
                            "PointRangeDonor lies on its {} face (the zones would overlap)",
                            transform[0], transform[1], transform[2], name_of(f.side), name_of(donor_side(f)),
                            name_of(dface->side)));
    return f;
  }

  void read_boundaries(int z) {
    int n = 0;
    if (cg_nbocos(m_fn, m_base, z, &n) != CG_OK) n = 0;  // no ZoneBC
    for (int c = 1; c <= n; ++c) {
      char bname[33] = {};
      CGNS_ENUMT(BCType_t) type{};
      CGNS_ENUMT(PointSetType_t) ptset{};
      cgsize_t npnts = 0, normal_size = 0;
      int normal_index[3] = {}, ndataset = 0;
      CGNS_ENUMT(DataType_t) normal_type{};
      if (cg_boco_info(m_fn, m_base, z, c, bname, &type, &ptset, &npnts, normal_index, &normal_size,
                       &normal_type, &ndataset) != CG_OK)
        fail_zone(z, fmt::format("ZoneBC BC {}", c), fmt::format("cannot be read: {}", reason()));
      const std::string node = fmt::format("ZoneBC/{}", bname);
      if (ptset != CGNS_ENUMV(PointRange) || npnts != 2)
        fail_zone(
            z, node,
            fmt::format("is given by {} with {} points: freeflight reads boundary patches as a PointRange",
                        cg_PointSetTypeName(ptset), npnts));
      cgsize_t pts[6] = {};
      std::vector<double> normals(std::size_t(std::max<cgsize_t>(normal_size, 0)) * 3);
      if (cg_boco_read(m_fn, m_base, z, c, pts, normals.empty() ? nullptr : normals.data()) != CG_OK)
        fail_zone(z, node, fmt::format("cannot be read: {}", reason()));
      CGNS_ENUMT(GridLocation_t) location = CGNS_ENUMV(Vertex);
      if (cg_boco_gridlocation_read(m_fn, m_base, z, c, &location) != CG_OK) location = CGNS_ENUMV(Vertex);
      Index3 begin = to_index3(pts), end = to_index3(pts + 3);
      const int face_dir = location == CGNS_ENUMV(IFaceCenter)   ? 0
                           : location == CGNS_ENUMV(JFaceCenter) ? 1
                           : location == CGNS_ENUMV(KFaceCenter) ? 2
                                                                 : -1;
      if (location != CGNS_ENUMV(Vertex) && face_dir < 0)
        fail_zone(z, node,
                  fmt::format("GridLocation {}: freeflight reads Vertex or I/J/KFaceCenter ranges",
                              cg_GridLocationName(location)));
      // A face-centre range names cells across the face: cells lo..hi are vertices lo..hi + 1.
      if (face_dir >= 0)
        for (int d = 0; d < 3; ++d)
          if (d != face_dir) (begin[d] <= end[d] ? end[d] : begin[d]) += 1;
      std::string why;
      const std::optional<Face> face = face_of(begin, end, m_vertices[std::size_t(z - 1)], why);
      if (!face) fail_zone(z, node, "PointRange " + why);
      CgnsBoundaryPatch p;
      p.zone = z - 1;
      p.side = face->side;
      p.cells = face->cells;
      p.name = bname;
      p.bc_type = cg_BCTypeName(type);
      char family[33] = {};
      if (cg_goto(m_fn, m_base, "Zone_t", z, "ZoneBC_t", 1, "BC_t", c, "end") == CG_OK &&
          cg_famname_read(family) == CG_OK)
        p.family = family;
      if (type == CGNS_ENUMV(FamilySpecified) && !p.family.empty())
        if (const std::optional<std::string> t = family_bc(p.family)) p.bc_type = *t;
      m_grid.patches.push_back(std::move(p));
    }
  }

  // The BCType of the base's family `name`, when it has a FamilyBC.
  std::optional<std::string> family_bc(const std::string& name) const {
    int nfam = 0;
    if (cg_nfamilies(m_fn, m_base, &nfam) != CG_OK) return std::nullopt;
    for (int f = 1; f <= nfam; ++f) {
      char fname[33] = {};
      int nboco = 0, ngeo = 0;
      if (cg_family_read(m_fn, m_base, f, fname, &nboco, &ngeo) != CG_OK || name != fname || nboco < 1)
        continue;
      char bcname[33] = {};
      CGNS_ENUMT(BCType_t) type{};
      if (cg_fambc_read(m_fn, m_base, f, 1, bcname, &type) == CG_OK) return std::string(cg_BCTypeName(type));
    }
    return std::nullopt;
  }

  // Adds the other side of every interface the file gives from one side only.
  void complete_interfaces() {
    auto same = [](const BlockInterface& a, const BlockInterface& b) {
      return a.block == b.block && a.side == b.side && a.cells == b.cells && a.donor == b.donor &&
             a.to_donor == b.to_donor;
    };
    const std::size_t n = m_grid.interfaces.size();
    for (std::size_t i = 0; i < n; ++i) {
      const BlockInterface r = reversed(m_grid.interfaces[i]);
      if (std::none_of(m_grid.interfaces.begin(), m_grid.interfaces.end(),
                       [&](const BlockInterface& g) { return same(g, r); }))
        m_grid.interfaces.push_back(r);
    }
  }

  std::filesystem::path m_path;
  std::string m_file;
  int m_fn = -1;
  const int m_base = 1;  // the first base
  std::vector<std::string> m_zone_names;
  std::vector<Index3> m_vertices;
  std::map<std::string, int> m_index_of;
  CgnsGrid m_grid;
};

// ---- writing -------------------------------------------------------------------------------------

void check_write(int status, const std::filesystem::path& file, const std::string& what) {
  if (status != CG_OK)
    throw WriteError(fmt::format("CGNS file {}: cannot {}: {}", file.string(), what, reason()));
}

// The 1-based vertex range of a patch's face: the tangential vertices of its cells, the face's plane.
void face_range(const Side side, const IndexBox& cells, const std::array<int, 3>& n, Index3& begin0,
                Index3& end0) {
  const int d = side_dir(side);
  begin0 = cells.lo;
  end0 = cells.hi;
  begin0[d] = end0[d] = side_is_high(side) ? n[d] : 0;
}

CGNS_ENUMT(BCType_t) bc_type_named(const std::string& name) {
  for (int t = 0; t < int(NofValidBCTypes); ++t)
    if (name == cg_BCTypeName(CGNS_ENUMT(BCType_t)(t))) return CGNS_ENUMT(BCType_t)(t);
  throw RunError(fmt::format("CGNS output: '{}' is not a SIDS BCType name (BCWall, BCFarfield, ...)", name));
}

void write_grid(int fn, const std::filesystem::path& tmp, std::span<const StructuredBlock> blocks,
                std::span<const BlockInterface> interfaces, std::span<const CgnsBoundaryPatch> patches) {
  int base = 0;
  check_write(cg_base_write(fn, "Base", 3, 3, &base), tmp, "write the base");
  // freeflight's lengths have no unit of their own (a grid file's, or x / L_ref): SIDS's name for that.
  check_write(cg_goto(fn, base, "end"), tmp, "go to the base");
  check_write(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), tmp, "write the DataClass");
  std::set<std::string> names;
  for (const StructuredBlock& b : blocks) {
    if (b.name().empty() || b.name().size() > 32 || b.name().find('/') != std::string::npos ||
        !names.insert(b.name()).second)
      throw RunError(fmt::format("CGNS output: block name '{}' is not unique, 1 to 32 characters without '/'",
                                 b.name()));
    const auto nv = b.vertex_counts();
    cgsize_t size[9] = {nv[0], nv[1], nv[2], nv[0] - 1, nv[1] - 1, nv[2] - 1, 0, 0, 0};
    int zone = 0;
    check_write(cg_zone_write(fn, base, b.name().c_str(), size, CGNS_ENUMV(Structured), &zone), tmp,
                "write zone " + b.name());
    std::vector<double> xyz[3];
    for_each_index(b.vertex_box(), [&](int i, int j, int k) {
      const Vec3 x = b.vertex(i, j, k);
      xyz[0].push_back(x.x);
      xyz[1].push_back(x.y);
      xyz[2].push_back(x.z);
    });
    const char* cn[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for (int c = 0; c < 3; ++c) {
      int index = 0;
      check_write(cg_coord_write(fn, base, zone, CGNS_ENUMV(RealDouble), cn[c], xyz[c].data(), &index), tmp,
                  "write the coordinates of zone " + b.name());
      // A length (mass, length, time, temperature, angle exponents), in whatever unit the grid has.
      const double length[5] = {0, 1, 0, 0, 0};
      check_write(cg_goto(fn, base, "Zone_t", zone, "GridCoordinates_t", 1, "DataArray_t", index, "end"), tmp,
                  "go to the coordinates of zone " + b.name());
      check_write(cg_exponents_write(CGNS_ENUMV(RealDouble), length), tmp,
                  "write the DimensionalExponents of zone " + b.name());
    }
  }
  auto block_at = [&](int index, const char* what) -> const StructuredBlock& {
    if (index < 0 || index >= int(blocks.size()))
      throw RunError(fmt::format("CGNS output: {} names block {} of {}", what, index, blocks.size()));
    return blocks[std::size_t(index)];
  };
  int count = 0;
  for (const BlockInterface& f : interfaces) {
    const StructuredBlock& r = block_at(f.block, "an interface");
    const StructuredBlock& d = block_at(f.donor, "an interface's donor");
    Index3 a0{}, a1{};
    face_range(f.side, f.cells, r.cells(), a0, a1);
    const Index3 b0 = f.to_donor.vertex(a0), b1 = f.to_donor.vertex(a1);
    cgsize_t range[6] = {a0[0] + 1, a0[1] + 1, a0[2] + 1, a1[0] + 1, a1[1] + 1, a1[2] + 1};
    cgsize_t drange[6] = {b0[0] + 1, b0[1] + 1, b0[2] + 1, b1[0] + 1, b1[1] + 1, b1[2] + 1};
    int transform[3] = {f.to_donor.cgns_code(0), f.to_donor.cgns_code(1), f.to_donor.cgns_code(2)};
    const std::string name = fmt::format("Interface{}", ++count);
    int index = 0;
    check_write(cg_1to1_write(fn, base, f.block + 1, name.c_str(), d.name().c_str(), range, drange, transform,
                              &index),
                tmp, fmt::format("write {} of zone {}", name, r.name()));
    if (norm(f.translation) > 0.0) {  // SIDS's Translation carries this face onto the donor's
      const float center[3] = {0, 0, 0}, angle[3] = {0, 0, 0};
      const float shift[3] = {-float(f.translation.x), -float(f.translation.y), -float(f.translation.z)};
      check_write(cg_1to1_periodic_write(fn, base, f.block + 1, index, center, angle, shift), tmp,
                  fmt::format("write the periodic translation of {} of zone {}", name, r.name()));
      const double length[5] = {0, 1, 0, 0, 0}, radians[5] = {0, 0, 0, 0, 1};
      for (const char* array : {"RotationCenter", "RotationAngle", "Translation"}) {
        check_write(
            cg_goto(fn, base, "Zone_t", f.block + 1, "ZoneGridConnectivity_t", 1, "GridConnectivity1to1_t",
                    index, "GridConnectivityProperty_t", 1, "Periodic_t", 1, array, 0, "end"),
            tmp, fmt::format("go to {} of {}", array, name));
        const bool angular = std::string_view(array) == "RotationAngle";
        check_write(cg_exponents_write(CGNS_ENUMV(RealDouble), angular ? radians : length), tmp,
                    fmt::format("write the DimensionalExponents of {} of {}", array, name));
      }
    }
  }
  std::map<std::string, CGNS_ENUMT(BCType_t)> families;
  count = 0;
  for (const CgnsBoundaryPatch& p : patches) {
    const StructuredBlock& b = block_at(p.zone, "a boundary patch");
    const CGNS_ENUMT(BCType_t) type = bc_type_named(p.bc_type);
    if (!p.family.empty() && !families.contains(p.family)) {
      int fam = 0, fambc = 0;
      check_write(cg_family_write(fn, base, p.family.c_str(), &fam), tmp, "write family " + p.family);
      check_write(cg_fambc_write(fn, base, fam, "FamBC", type, &fambc), tmp,
                  "write the FamilyBC of " + p.family);
      families.emplace(p.family, type);
    }
    Index3 a0{}, a1{};
    face_range(p.side, p.cells, b.cells(), a0, a1);
    cgsize_t pts[6] = {a0[0] + 1, a0[1] + 1, a0[2] + 1, a1[0] + 1, a1[1] + 1, a1[2] + 1};
    const std::string name = p.name.empty() ? fmt::format("BC{}", count + 1) : p.name;
    ++count;
    int bc = 0;
    check_write(cg_boco_write(fn, base, p.zone + 1, name.c_str(),
                              p.family.empty() ? type : CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointRange),
                              2, pts, &bc),
                tmp, fmt::format("write boundary condition {} of zone {}", name, b.name()));
    if (!p.family.empty()) {
      check_write(cg_goto(fn, base, "Zone_t", p.zone + 1, "ZoneBC_t", 1, "BC_t", bc, "end"), tmp,
                  "go to boundary condition " + name);
      check_write(cg_famname_write(p.family.c_str()), tmp, "write the family name of " + name);
    }
  }
}

}  // namespace

CgnsGrid read_cgns_grid(const std::filesystem::path& file) { return Reader(file).read(); }

std::vector<BlockInterface> interfaces_for_blocks(const CgnsGrid& grid, std::span<const int> block_of_zone) {
  auto block_of = [&](int zone) {
    return zone >= 0 && zone < int(block_of_zone.size()) ? block_of_zone[zone] : -1;
  };
  std::vector<BlockInterface> out;
  for (BlockInterface f : grid.interfaces) {
    f.block = block_of(f.block);
    f.donor = block_of(f.donor);
    if (f.block >= 0 && f.donor >= 0) out.push_back(std::move(f));
  }
  return out;
}

void write_cgns_grid(const std::filesystem::path& file, std::span<const StructuredBlock> blocks,
                     std::span<const BlockInterface> interfaces, std::span<const CgnsBoundaryPatch> patches) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  std::error_code ec;
  {
    OpenCgns f(tmp, CG_MODE_WRITE);
    if (!f.ok()) throw WriteError(fmt::format("CGNS file {}: cannot create it: {}", tmp.string(), reason()));
    try {
      write_grid(f.fn(), tmp, blocks, interfaces, patches);
    } catch (...) {
      f.close();
      std::filesystem::remove(tmp, ec);
      throw;
    }
    if (!f.close()) {
      const std::string why = reason();
      std::filesystem::remove(tmp, ec);
      throw WriteError(fmt::format("CGNS file {}: cannot close it: {}", tmp.string(), why));
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw WriteError(
        fmt::format("CGNS file {}: cannot rename {} to it: {}", file.string(), tmp.string(), why));
  }
}

}  // namespace freeflight::grid
