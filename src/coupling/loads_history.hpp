#pragma once
// The loads history of one body, `loads_<body>.csv` (issue 8 item 3), one row per step. Column names
// carry their units: N and N m (LoadUnits::si) or lbf and ft lbf (imperial) when the case is
// dimensional, none when it is not (then forces are in rho_inf a_inf^2 L_ref^2, moments in that times
// L_ref, time in L_ref / a_inf).
//
// Columns, in order (SI names; imperial replaces N -> lbf, N_m -> ft_lbf; non-dimensional drops them):
//   step, time (non-dimensional), time_s (dimensional cases only),
//   Fx_C_N Fy_C_N Fz_C_N, Mx_C_N_m My_C_N_m Mz_C_N_m (frame C axes, moments about the body's moment
//   point), Fx_body_N Fy_body_N Fz_body_N, Mx_body_N_m My_body_N_m Mz_body_N_m (body axes),
//   CX CY CZ Cl Cm Cn (body axes, coupling/body_loads.hpp load_coefficients), area (the wetted wall
//   area, non-dimensional).

#include <filesystem>
#include <string>
#include <vector>

#include "core/mat3.hpp"
#include "core/reference_scales.hpp"
#include "coupling/flow_bodies.hpp"
#include "flow/surface_loads.hpp"
#include "io/csv_table.hpp"

namespace freeflight::coupling {

// How one body's loads are written.
struct LoadsFormat {
  ReferenceScales scales;
  LoadUnits units = LoadUnits::si;
  double mach_ref = 1.0;          // the Mach number of q = M^2 / 2 in the coefficients
  double reference_area = 1.0;    // non-dimensional (L_ref^2)
  double reference_length = 1.0;  // non-dimensional
};

// dir/loads_<body_name>.csv.
std::filesystem::path loads_file(const std::filesystem::path& dir, const std::string& body_name);

std::vector<std::string> loads_columns(const ReferenceScales& scales, LoadUnits units);

// One row: `loads` non-dimensional in C axes (reduce_body_loads), `body_to_c` the body's attitude in C.
std::vector<double> loads_row(long step, double time, const flow::WallLoads& loads, const Mat3& body_to_c,
                              const LoadsFormat& format);

class LoadsHistory {
 public:
  LoadsHistory() = default;
  // A fresh file (truncated), header written. Throws WriteError when it cannot be created.
  LoadsHistory(const std::filesystem::path& file, const LoadsFormat& format);
  // A restart from a checkpoint of step `restart_step`: the rows of later steps are dropped
  // (io/cut_csv_back), new rows are appended. Throws RunError when the file is missing, its columns
  // differ, or it has no row up to restart_step (a run restarted from step 0 may have written none:
  // restart_step 0 accepts a file with a header only).
  static LoadsHistory resume(const std::filesystem::path& file, const LoadsFormat& format, long restart_step);

  bool is_open() const { return m_table.is_open(); }
  void write(long step, double time, const flow::WallLoads& loads, const Mat3& body_to_c);
  void flush() { m_table.flush(); }
  void sync() { m_table.sync(); }  // flush, and to the disk (before a checkpoint)
  void close() { m_table.close(); }

 private:
  io::CsvTable m_table;
  LoadsFormat m_format;
};

}  // namespace freeflight::coupling
