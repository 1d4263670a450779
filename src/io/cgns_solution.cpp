#include "io/cgns_solution.hpp"

#include <cgnslib.h>
#include <fmt/core.h>

#include <cstdint>
#include <cstring>
#include <system_error>

#include "core/error.hpp"

namespace freeflight::io {

namespace {

constexpr const char* solution_name = "FlowSolution";
constexpr std::size_t cgns_name_max = 32;  // SIDS names are at most 32 characters
constexpr CgnsExponents length{0, 1, 0, 0, 0};

// A CGNS call's status: anything but CG_OK is a WriteError with the library's reason.
void check(int status, const std::filesystem::path& file, const std::string& what) {
  if (status != CG_OK)
    throw WriteError(fmt::format("CGNS file {}: cannot {}: {}", file.string(), what, cg_get_error()));
}

std::int64_t product(const std::array<int, 3>& n) { return std::int64_t(n[0]) * n[1] * n[2]; }

void check_size(std::size_t got, std::int64_t want, const std::string& zone, const std::string& what) {
  if (std::int64_t(got) != want)
    throw RunError(
        fmt::format("CGNS output: zone '{}': {} has {} values where {} are needed", zone, what, got, want));
}

}  // namespace

CgnsSolutionWriter::CgnsSolutionWriter(const std::filesystem::path& file, double time, long step)
    : m_file(file), m_tmp(file.string() + ".tmp") {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec)
    throw WriteError(fmt::format("CGNS file {}: cannot make its folder: {}", file.string(), ec.message()));
  check(cg_open(m_tmp.c_str(), CG_MODE_WRITE, &m_fn), m_tmp, "create it");
  try {
    write_base(time, step);
  } catch (...) {
    cg_close(m_fn);  // the destructor does not run for a constructor that throws
    m_fn = -1;
    std::filesystem::remove(m_tmp, ec);
    throw;
  }
}

void CgnsSolutionWriter::write_base(double time, long step) {
  check(cg_base_write(m_fn, "Base", 3, 3, &m_base), m_tmp, "write the base");
  // Non-dimensional values (rho / rho_inf, u / a_inf, x / L_ref): SIDS's class for them, inherited by all.
  check(cg_goto(m_fn, m_base, "end"), m_tmp, "go to the base");
  check(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), m_tmp, "write the DataClass");
  // One step of time: what ParaView's reader shows as the data set's time.
  check(cg_biter_write(m_fn, m_base, "TimeIterValues", 1), m_tmp, "write BaseIterativeData");
  check(cg_goto(m_fn, m_base, "BaseIterativeData_t", 1, "end"), m_tmp, "go to BaseIterativeData");
  const cgsize_t one = 1;
  const int iteration = static_cast<int>(step);
  check(cg_array_write("TimeValues", CGNS_ENUMV(RealDouble), 1, &one, &time), m_tmp, "write TimeValues");
  check(cg_array_write("IterationValues", CGNS_ENUMV(Integer), 1, &one, &iteration), m_tmp,
        "write IterationValues");
}

CgnsSolutionWriter::~CgnsSolutionWriter() {
  if (m_fn < 0) return;
  cg_close(m_fn);
  std::error_code ec;
  std::filesystem::remove(m_tmp, ec);
}

void CgnsSolutionWriter::add_zone(const CgnsZoneSolution& z) {
  const auto& n = z.vertices;
  if (z.name.empty() || z.name.size() > cgns_name_max || z.name.find('/') != std::string::npos)
    throw RunError(fmt::format("CGNS output: zone name '{}' is not 1 to 32 characters without '/'", z.name));
  for (const std::string& other : m_zone_names)
    if (other == z.name) throw RunError(fmt::format("CGNS output: two zones are named '{}'", z.name));
  if (n[0] < 2 || n[1] < 2 || n[2] < 2)
    throw RunError(fmt::format("CGNS output: zone '{}' has ({}, {}, {}) vertices, at least 2 each needed",
                               z.name, n[0], n[1], n[2]));
  const std::int64_t nv = product(n);
  const std::int64_t nc = product({n[0] - 1, n[1] - 1, n[2] - 1});
  check_size(z.x.size(), nv, z.name, "CoordinateX");
  check_size(z.y.size(), nv, z.name, "CoordinateY");
  check_size(z.z.size(), nv, z.name, "CoordinateZ");
  if (!z.iblank.empty()) check_size(z.iblank.size(), nc, z.name, "Iblank");
  for (const CgnsCellField& f : z.fields) {
    if (f.name.empty() || f.name.size() > cgns_name_max || f.name == "Iblank")
      throw RunError(fmt::format("CGNS output: zone '{}': field name '{}' is unusable", z.name, f.name));
    check_size(f.values.size(), nc, z.name, f.name);
  }

  const std::string where = fmt::format("zone '{}'", z.name);
  cgsize_t size[9] = {n[0], n[1], n[2], n[0] - 1, n[1] - 1, n[2] - 1, 0, 0, 0};
  int zone = 0;
  check(cg_zone_write(m_fn, m_base, z.name.c_str(), size, CGNS_ENUMV(Structured), &zone), m_tmp,
        "write " + where);
  const char* coordinates[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  const std::span<const double> xyz[3] = {z.x, z.y, z.z};
  for (int d = 0; d < 3; ++d) {
    int c = 0;
    check(cg_coord_write(m_fn, m_base, zone, CGNS_ENUMV(RealDouble), coordinates[d], xyz[d].data(), &c),
          m_tmp, "write the coordinates of " + where);
    check(cg_goto(m_fn, m_base, "Zone_t", zone, "GridCoordinates_t", 1, "DataArray_t", c, "end"), m_tmp,
          "go to the coordinates of " + where);
    check(cg_exponents_write(CGNS_ENUMV(RealDouble), length.data()), m_tmp,
          "write the DimensionalExponents of the coordinates of " + where);
  }
  int sol = 0;
  check(cg_sol_write(m_fn, m_base, zone, solution_name, CGNS_ENUMV(CellCenter), &sol), m_tmp,
        "write the solution of " + where);
  // What a field is made of: its exponents, or for a pure number (Mach) the class of one, which is what
  // SIDS wants in place of all-zero exponents.
  auto describe_field = [&](int field, const CgnsExponents& e, CGNS_ENUMT(DataClass_t) number_class,
                            const std::string& name) {
    check(cg_goto(m_fn, m_base, "Zone_t", zone, "FlowSolution_t", sol, "DataArray_t", field, "end"), m_tmp,
          fmt::format("go to field {} of {}", name, where));
    if (e == CgnsExponents{0, 0, 0, 0, 0})
      check(cg_dataclass_write(number_class), m_tmp,
            fmt::format("write the DataClass of field {} of {}", name, where));
    else
      check(cg_exponents_write(CGNS_ENUMV(RealDouble), e.data()), m_tmp,
            fmt::format("write the DimensionalExponents of field {} of {}", name, where));
  };
  int field = 0;
  for (const CgnsCellField& f : z.fields) {
    check(cg_field_write(m_fn, m_base, zone, sol, CGNS_ENUMV(RealDouble), f.name.c_str(), f.values.data(),
                         &field),
          m_tmp, fmt::format("write field {} of {}", f.name, where));
    if (f.exponents) describe_field(field, *f.exponents, CGNS_ENUMV(NondimensionalParameter), f.name);
  }
  if (!z.iblank.empty()) {
    check(cg_field_write(m_fn, m_base, zone, sol, CGNS_ENUMV(Integer), "Iblank", z.iblank.data(), &field),
          m_tmp, "write the iblank of " + where);
    describe_field(field, {0, 0, 0, 0, 0}, CGNS_ENUMV(DimensionlessConstant), "Iblank");  // a flag
  }
  // The zone's solution at the base's one time step.
  check(cg_ziter_write(m_fn, m_base, zone, "ZoneIterativeData"), m_tmp,
        "write ZoneIterativeData of " + where);
  check(cg_goto(m_fn, m_base, "Zone_t", zone, "ZoneIterativeData_t", 1, "end"), m_tmp,
        "go to ZoneIterativeData of " + where);
  char pointer[cgns_name_max] = {};
  std::memcpy(pointer, solution_name, std::strlen(solution_name));  // blank-padded per SIDS
  std::memset(pointer + std::strlen(solution_name), ' ', cgns_name_max - std::strlen(solution_name));
  const cgsize_t dims[2] = {cgsize_t(cgns_name_max), 1};
  check(cg_array_write("FlowSolutionPointers", CGNS_ENUMV(Character), 2, dims, pointer), m_tmp,
        "write FlowSolutionPointers of " + where);
  m_zone_names.push_back(z.name);
}

void CgnsSolutionWriter::close() {
  if (m_fn < 0) return;
  const int fn = m_fn;
  m_fn = -1;
  if (cg_close(fn) != CG_OK) {
    const std::string reason = cg_get_error();
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
    throw WriteError(fmt::format("CGNS file {}: cannot close it: {}", m_tmp.string(), reason));
  }
  std::error_code ec;
  std::filesystem::rename(m_tmp, m_file, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(m_tmp, ec);
    throw WriteError(
        fmt::format("CGNS file {}: cannot rename {} to it: {}", m_file.string(), m_tmp.string(), reason));
  }
}

void write_cgns_solution(const std::filesystem::path& file, std::span<const CgnsZoneSolution> zones,
                         double time, long step) {
  CgnsSolutionWriter w(file, time, step);
  for (const CgnsZoneSolution& z : zones) w.add_zone(z);
  w.close();
}

}  // namespace freeflight::io
