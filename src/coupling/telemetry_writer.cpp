#include "coupling/telemetry_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"

namespace freeflight::coupling {

namespace {

struct UnitSet {
  const char* length;    // position, altitude
  const char* speed;     // velocities
  const char* pressure;  // dynamic pressure
  const char* force;
  const char* moment;
  double per_length, per_pressure, per_force, per_moment;  // SI value x factor = value in these units
};

UnitSet unit_set(TelemetryUnits u) {
  using namespace constants;
  if (u == TelemetryUnits::imperial)
    return {"ft",
            "ft_s",
            "lbf_ft2",
            "lbf",
            "ft_lbf",
            1.0 / foot,
            foot * foot / pound_force,
            1.0 / pound_force,
            1.0 / (foot * pound_force)};
  return {"m", "m_s", "Pa", "N", "N_m", 1.0, 1.0, 1.0, 1.0};
}

bool valid_hinge_name(const std::string& name) {
  if (name.empty()) return false;
  for (unsigned char c : name)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

}  // namespace

std::filesystem::path telemetry_file(const std::filesystem::path& dir, const std::string& body_name) {
  return dir / ("telemetry_" + body_name + ".csv");
}

std::vector<std::string> telemetry_columns(TelemetryUnits units, const std::vector<std::string>& hinge_names,
                                           const std::vector<std::string>& ejector_names) {
  const UnitSet u = unit_set(units);
  const auto with = [](const char* name, const char* unit) { return fmt::format("{}_{}", name, unit); };
  std::vector<std::string> c = {"time_s"};
  for (const char* n : {"x", "y", "z"}) c.push_back(with(n, u.length));
  for (const char* n : {"yaw", "pitch", "roll"}) c.push_back(with(n, "deg"));
  for (const char* n : {"u", "v", "w", "vx", "vy", "vz"}) c.push_back(with(n, u.speed));
  for (const char* n : {"p", "q", "r"}) c.push_back(with(n, "deg_s"));
  c.push_back("mach");
  c.push_back(with("altitude", u.length));
  c.push_back(with("qbar", u.pressure));
  for (const char* n : {"alpha", "beta", "alpha_total"}) c.push_back(with(n, "deg"));
  for (const char* n : {"Fx", "Fy", "Fz"}) c.push_back(with(n, u.force));
  for (const char* n : {"Mx", "My", "Mz"}) c.push_back(with(n, u.moment));
  for (const char* n : {"CX", "CY", "CZ", "Cl", "Cm", "Cn"}) c.push_back(n);
  for (const std::string& h : hinge_names) {
    if (!valid_hinge_name(h))
      throw std::invalid_argument(fmt::format("telemetry: hinge name '{}' is not a plain word", h));
    c.push_back(fmt::format("hinge_{}_deg", h));
  }
  for (const std::string& e : ejector_names) {
    if (!valid_hinge_name(e))
      throw std::invalid_argument(fmt::format("telemetry: ejector name '{}' is not a plain word", e));
    c.push_back(fmt::format("ejector_{}_force_{}", e, u.force));
    c.push_back(fmt::format("ejector_{}_stroke_{}", e, u.length));
    c.push_back(fmt::format("ejector_{}_phase", e));
  }
  return c;
}

namespace {
void fill_row(std::vector<double>& row, const motion::TelemetrySample& s, TelemetryUnits units,
              std::span<const double> hinge_angles, std::span<const EjectorTelemetry> ejectors) {
  const UnitSet u = unit_set(units);
  const double to_deg = 1.0 / constants::deg;
  row.clear();
  const auto push3 = [&](const Vec3& v, double f) {
    row.push_back(v.x * f);
    row.push_back(v.y * f);
    row.push_back(v.z * f);
  };
  row.push_back(s.time);
  push3(s.position, u.per_length);
  row.push_back(s.yaw * to_deg);
  row.push_back(s.pitch * to_deg);
  row.push_back(s.roll * to_deg);
  push3(s.velocity_air_body, u.per_length);
  push3(s.velocity_inertial, u.per_length);
  push3(s.rates, to_deg);
  row.push_back(s.mach);
  row.push_back(s.altitude * u.per_length);
  row.push_back(s.dynamic_pressure * u.per_pressure);
  row.push_back(s.alpha * to_deg);
  row.push_back(s.beta * to_deg);
  row.push_back(s.alpha_total * to_deg);
  push3(s.force, u.per_force);
  push3(s.moment, u.per_moment);
  push3(s.force_coefficient, 1.0);
  push3(s.moment_coefficient, 1.0);
  for (double h : hinge_angles) row.push_back(h * to_deg);
  for (const EjectorTelemetry& e : ejectors) {
    row.push_back(e.force * u.per_force);
    row.push_back(e.stroke * u.per_length);
    row.push_back(static_cast<double>(static_cast<int>(e.phase)));
  }
}
}  // namespace

std::vector<double> telemetry_row(const motion::TelemetrySample& s, TelemetryUnits units,
                                  std::span<const double> hinge_angles,
                                  std::span<const EjectorTelemetry> ejectors) {
  std::vector<double> row;
  fill_row(row, s, units, hinge_angles, ejectors);
  return row;
}

std::vector<std::string> ejector_column_names(const std::vector<motion::Ejector>& ejectors) {
  std::vector<std::string> names;
  for (std::size_t e = 0; e < ejectors.size(); ++e) {
    const std::string& n = ejectors[e].name;
    bool plain = !n.empty() && std::find(names.begin(), names.end(), n) == names.end();
    for (unsigned char c : n) plain = plain && (std::isalnum(c) || c == '_' || c == '-' || c == '.');
    names.push_back(plain ? n : std::to_string(e + 1));
  }
  return names;
}

TelemetryWriter::TelemetryWriter(const std::filesystem::path& file, TelemetryUnits units,
                                 std::vector<std::string> hinge_names,
                                 const std::vector<std::string>& ejector_names)
    : m_table(file, telemetry_columns(units, hinge_names, ejector_names)),
      m_units(units),
      m_hinges(hinge_names.size()),
      m_ejectors(ejector_names.size()) {
  m_row.reserve(m_table.columns().size());
}

TelemetryWriter TelemetryWriter::resume(const std::filesystem::path& file, TelemetryUnits units,
                                        std::vector<std::string> hinge_names, double restart_time,
                                        const std::vector<std::string>& ejector_names) {
  const std::vector<std::string> columns = telemetry_columns(units, hinge_names, ejector_names);
  std::string expected_header;
  for (std::size_t c = 0; c < columns.size(); ++c) expected_header += (c ? "," : "") + columns[c];

  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw RunError(fmt::format("{}: cannot read the telemetry to continue it", file.string()));
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Only whole lines count: a last line without its newline was cut by a kill in mid-write.
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;
    lines.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  if (lines.empty() || lines.front() != expected_header)
    throw RunError(file.string() +
                   (lines.empty() ? ": holds no telemetry header to continue"
                                  : ": its columns differ from this run's telemetry (units or components "
                                    "changed since the checkpoint?)"));
  std::vector<std::string> kept;
  double last_time = -1.0;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::string& line = lines[l];
    if (line.empty()) continue;
    if (std::size_t(std::count(line.begin(), line.end(), ',')) + 1 != columns.size()) break;  // torn
    // Rows are written with 17 significant digits, so a row's time reads back as the exact double.
    const double t = std::strtod(line.c_str(), nullptr);
    if (t > restart_time) break;
    kept.push_back(line);
    last_time = t;
  }
  if (last_time < 0.0)
    throw RunError(fmt::format("{}: has no row up to the checkpoint's time {} s; it cannot be continued",
                               file.string(), restart_time));
  {
    const std::filesystem::path tmp = temporary_of(file);
    OutputFile out(tmp);
    std::string body = expected_header + '\n';
    for (const std::string& l : kept) body += l + '\n';
    out.write(body);
    out.sync();
    out.close();
    replace_keeping_previous(tmp, file);
    std::error_code ec;
    std::filesystem::remove(previous_of(file), ec);  // the rows are all in the new file
  }
  TelemetryWriter w;
  w.m_table = io::CsvTable::append(file, columns);
  w.m_units = units;
  w.m_hinges = hinge_names.size();
  w.m_ejectors = ejector_names.size();
  w.m_row.reserve(columns.size());
  return w;
}

void TelemetryWriter::write(const motion::TelemetrySample& s, std::span<const double> hinge_angles,
                            std::span<const EjectorTelemetry> ejectors) {
  if (hinge_angles.size() != m_hinges)
    throw std::invalid_argument(
        fmt::format("telemetry: {} hinge angles for {} components", hinge_angles.size(), m_hinges));
  if (ejectors.size() != m_ejectors)
    throw std::invalid_argument(
        fmt::format("telemetry: {} ejector states for {} ejectors", ejectors.size(), m_ejectors));
  fill_row(m_row, s, m_units, hinge_angles, ejectors);
  m_table.row(m_row);
}

}  // namespace freeflight::coupling
