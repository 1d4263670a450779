#include "coupling/loads_history.hpp"

#include <fmt/core.h>

#include "coupling/body_loads.hpp"
#include "io/csv_cut_back.hpp"

namespace freeflight::coupling {

std::filesystem::path loads_file(const std::filesystem::path& dir, const std::string& body_name) {
  return dir / ("loads_" + body_name + ".csv");
}

std::vector<std::string> loads_columns(const ReferenceScales& scales, LoadUnits units) {
  const std::string fu = force_unit(scales, units), mu = moment_unit(scales, units);
  const auto with = [](const std::string& name, const std::string& unit) {
    return unit.empty() ? name : name + "_" + unit;
  };
  std::vector<std::string> c = {"step", "time"};
  if (scales.dimensional) c.push_back("time_s");
  for (const char* axes : {"C", "body"}) {
    for (const char* n : {"Fx", "Fy", "Fz"}) c.push_back(with(fmt::format("{}_{}", n, axes), fu));
    for (const char* n : {"Mx", "My", "Mz"}) c.push_back(with(fmt::format("{}_{}", n, axes), mu));
  }
  for (const char* n : {"CX", "CY", "CZ", "Cl", "Cm", "Cn"}) c.push_back(n);
  c.push_back("area");
  return c;
}

std::vector<double> loads_row(long step, double time, const flow::WallLoads& loads, const Mat3& body_to_c,
                              const LoadsFormat& f) {
  const ForceMoment c_axes{loads.force, loads.moment};
  const ForceMoment body = to_body_axes(c_axes, body_to_c);
  const ForceMoment dc = dimensional_loads(c_axes, f.scales, f.units);
  const ForceMoment db = dimensional_loads(body, f.scales, f.units);
  const ForceMoment coef = load_coefficients(body, f.mach_ref, f.reference_area, f.reference_length);
  std::vector<double> row = {double(step), time};
  if (f.scales.dimensional) row.push_back(time * f.scales.time());
  for (const ForceMoment* fm : {&dc, &db, &coef})
    for (const Vec3& v : {fm->force, fm->moment}) row.insert(row.end(), {v.x, v.y, v.z});
  row.push_back(loads.area);
  return row;
}

LoadsHistory::LoadsHistory(const std::filesystem::path& file, const LoadsFormat& format)
    : m_table(file, loads_columns(format.scales, format.units)), m_format(format) {}

LoadsHistory LoadsHistory::resume(const std::filesystem::path& file, const LoadsFormat& format,
                                  long restart_step) {
  const std::vector<std::string> columns = loads_columns(format.scales, format.units);
  io::cut_csv_back(file, columns, double(restart_step), "loads history", restart_step > 0);
  LoadsHistory h;
  h.m_table = io::CsvTable::append(file, columns);
  h.m_format = format;
  return h;
}

void LoadsHistory::write(long step, double time, const flow::WallLoads& loads, const Mat3& body_to_c) {
  m_table.row(loads_row(step, time, loads, body_to_c, m_format));
}

}  // namespace freeflight::coupling
