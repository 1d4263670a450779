#pragma once
// Writes a body's telemetry (motion/telemetry_frame.hpp) to `telemetry_<body>.csv`, one row per step
// (issue 4 item 7). Column names carry their units (`x_ft`, `u_ft_s`, `yaw_deg`, `Fx_lbf`, ...), so the
// plot script and a spreadsheet need nothing else. Angles and rates are in degrees (deg, deg/s) in both
// unit systems; `imperial` gives lengths in ft, speeds in ft/s, pressure in lbf/ft^2, forces in lbf and
// moments in ft lbf. Hinge angles of the body's components follow as `hinge_<name>_deg`.
//
// Columns, in order (SI names; imperial replaces m -> ft, N -> lbf, N_m -> ft_lbf, Pa -> lbf_ft2):
//   time_s, x_m y_m z_m (G&C inertial, from the release CG), yaw_deg pitch_deg roll_deg (roll unwrapped),
//   u_m_s v_m_s w_m_s (relative to the air, body axes), vx_m_s vy_m_s vz_m_s (relative to the inertial
//   frame, G&C inertial axes), p_deg_s q_deg_s r_deg_s, mach, altitude_m, qbar_Pa, alpha_deg beta_deg
//   alpha_total_deg, Fx_N Fy_N Fz_N, Mx_N_m My_N_m Mz_N_m (about the CG, body axes), CX CY CZ Cl Cm Cn
//   (body axes), then hinge_<name>_deg for each component, then for each ejector ejector_<name>_force_N
//   (its push along its direction; 0 before release and once ended), ejector_<name>_stroke_m (the
//   distance its point has moved along its direction since release) and ejector_<name>_phase (0 held,
//   1 pushing, 2 ended: motion::EjectorPhase).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "io/csv_table.hpp"
#include "motion/ejector.hpp"
#include "motion/telemetry_frame.hpp"

namespace freeflight::coupling {

enum class TelemetryUnits { si, imperial };
inline constexpr EnumName<TelemetryUnits> telemetry_units_names[] = {{TelemetryUnits::si, "si"},
                                                                     {TelemetryUnits::imperial, "imperial"}};
constexpr std::span<const EnumName<TelemetryUnits>> enum_names(TelemetryUnits) {
  return telemetry_units_names;
}

// The file of body `body_name` in `dir`: dir/telemetry_<body_name>.csv.
std::filesystem::path telemetry_file(const std::filesystem::path& dir, const std::string& body_name);

// The telemetry's names of a store's ejectors: each one's name when it is a plain word not used by an
// earlier ejector, else its 1-based number.
std::vector<std::string> ejector_column_names(const std::vector<motion::Ejector>& ejectors);

// One ejector's columns: SI values (N, m).
struct EjectorTelemetry {
  double force = 0.0;
  double stroke = 0.0;
  motion::EjectorPhase phase = motion::EjectorPhase::held;
};

// The header for these units, components and ejectors. Throws std::invalid_argument for a hinge or
// ejector name that is empty or holds a character other than letters, digits, '_', '-' or '.'.
std::vector<std::string> telemetry_columns(TelemetryUnits units, const std::vector<std::string>& hinge_names,
                                           const std::vector<std::string>& ejector_names = {});

// One row in the units of the header; `hinge_angles` in rad, one per hinge name; one `ejectors` entry per
// ejector name.
std::vector<double> telemetry_row(const motion::TelemetrySample& s, TelemetryUnits units,
                                  std::span<const double> hinge_angles,
                                  std::span<const EjectorTelemetry> ejectors = {});

class TelemetryWriter {
 public:
  TelemetryWriter() = default;
  // A fresh file (truncated), header written.
  TelemetryWriter(const std::filesystem::path& file, TelemetryUnits units,
                  std::vector<std::string> hinge_names, const std::vector<std::string>& ejector_names = {});
  // A restart from a checkpoint taken at `restart_time`: the existing file keeps its rows up to and
  // including that time (later ones, written after the checkpoint, are dropped) and new rows are appended,
  // so the file ends as if the run had never stopped; a torn last row (a kill in mid-write) is dropped.
  // The file is rewritten atomically. Throws RunError when the file is missing or its header differs from
  // these units and components, or when rows up to `restart_time` are missing.
  static TelemetryWriter resume(const std::filesystem::path& file, TelemetryUnits units,
                                std::vector<std::string> hinge_names, double restart_time,
                                const std::vector<std::string>& ejector_names = {});

  bool is_open() const { return m_table.is_open(); }
  TelemetryUnits units() const { return m_units; }
  std::size_t hinge_count() const { return m_hinges; }
  // Throws std::invalid_argument when hinge_angles.size() or ejectors.size() differs from the number of
  // hinge or ejector names.
  void write(const motion::TelemetrySample& s, std::span<const double> hinge_angles = {},
             std::span<const EjectorTelemetry> ejectors = {});
  void flush() { m_table.flush(); }
  void sync() { m_table.sync(); }  // flush, and to the disk (before a checkpoint)

 private:
  io::CsvTable m_table;
  TelemetryUnits m_units = TelemetryUnits::si;
  std::size_t m_hinges = 0;
  std::size_t m_ejectors = 0;
  std::vector<double> m_row;  // reused, so a step allocates nothing
};

}  // namespace freeflight::coupling
