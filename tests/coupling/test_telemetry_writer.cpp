#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "coupling/telemetry_writer.hpp"
#include "io/csv_table.hpp"
#include "test_files.hpp"

using namespace freeflight;
using namespace freeflight::coupling;
namespace fs = std::filesystem;

namespace {

using test::slurp;

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ff_test_telemetry_writer_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

motion::TelemetrySample sample_at(double t) {
  motion::TelemetrySample s;
  s.time = t;
  s.position = {1.0 * t, -0.5 * t, 4.9 * t * t};
  s.yaw = 0.01 * t;
  s.pitch = -0.02 * t;
  s.roll = 0.7 * t;
  s.velocity_air_body = {250.0, 1.0, 9.8 * t};
  s.velocity_inertial = {0.0, 0.0, 9.8 * t};
  s.rates = {0.7, -0.02, 0.01};
  s.mach = 0.75;
  s.altitude = 6000.0 - 4.9 * t * t;
  s.dynamic_pressure = 20000.0;
  s.alpha = 0.03 * t;
  s.beta = 0.001;
  s.alpha_total = 0.03 * t;
  s.force = {-500.0, 20.0, -3000.0 * t};
  s.moment = {1.0, -200.0 * t, 3.0};
  s.force_coefficient = s.force / 2000.0;
  s.moment_coefficient = s.moment / 1000.0;
  return s;
}

int col(const std::vector<std::string>& cols, const std::string& name) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

TEST(TelemetryWriter, ColumnNamesCarryUnits) {
  const auto si = telemetry_columns(TelemetryUnits::si, {});
  const auto imp = telemetry_columns(TelemetryUnits::imperial, {"fin1", "fin_2"});
  EXPECT_EQ(si.front(), "time_s");
  EXPECT_EQ(si.size() + 2, imp.size());
  for (const char* name : {"x_m", "z_m", "yaw_deg", "roll_deg", "u_m_s", "vz_m_s", "p_deg_s", "mach",
                           "altitude_m", "qbar_Pa", "alpha_deg", "beta_deg", "Fx_N", "Mz_N_m", "CX", "Cn"})
    col(si, name);
  for (const char* name : {"x_ft", "u_ft_s", "altitude_ft", "qbar_lbf_ft2", "Fx_lbf", "My_ft_lbf",
                           "hinge_fin1_deg", "hinge_fin_2_deg"})
    col(imp, name);
  EXPECT_EQ(imp.back(), "hinge_fin_2_deg");
  EXPECT_THROW(telemetry_columns(TelemetryUnits::si, {"fin 1"}), std::invalid_argument);
  EXPECT_THROW(telemetry_columns(TelemetryUnits::si, {"a,b"}), std::invalid_argument);
  EXPECT_THROW(telemetry_columns(TelemetryUnits::si, {""}), std::invalid_argument);
}

TEST(TelemetryWriter, ImperialConversionUsesExactFactors) {
  motion::TelemetrySample s;
  s.position = {constants::foot, 2 * constants::foot, -3 * constants::foot};
  s.velocity_air_body = {100 * constants::foot, 0, 0};
  s.altitude = 20000 * constants::foot;
  s.dynamic_pressure = constants::pound_force / (constants::foot * constants::foot);  // 1 lbf/ft^2
  s.force = {constants::pound_force, 0, 0};
  s.moment = {0, constants::pound_force * constants::foot, 0};
  s.pitch = -10 * constants::deg;
  s.rates = {constants::pi, 0, 0};
  s.force_coefficient = {0.25, 0, 0};
  const std::vector<double> hinge = {5 * constants::deg};
  const auto cols = telemetry_columns(TelemetryUnits::imperial, {"fin"});
  const auto row = telemetry_row(s, TelemetryUnits::imperial, hinge);
  ASSERT_EQ(row.size(), cols.size());
  // One multiplication by an exact unit factor each: agreement to a couple of ulps (1e-14 relative).
  EXPECT_NEAR(row[col(cols, "x_ft")], 1.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "y_ft")], 2.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "z_ft")], -3.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "u_ft_s")], 100.0, 1e-12);
  EXPECT_NEAR(row[col(cols, "altitude_ft")], 20000.0, 1e-10);
  EXPECT_NEAR(row[col(cols, "qbar_lbf_ft2")], 1.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "Fx_lbf")], 1.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "My_ft_lbf")], 1.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "pitch_deg")], -10.0, 1e-13);
  EXPECT_NEAR(row[col(cols, "p_deg_s")], 180.0, 1e-12);
  EXPECT_EQ(row[col(cols, "CX")], 0.25);  // coefficients are non-dimensional: unchanged
  EXPECT_NEAR(row[col(cols, "hinge_fin_deg")], 5.0, 1e-13);
  // SI leaves lengths and forces alone.
  const auto si_cols = telemetry_columns(TelemetryUnits::si, {"fin"});
  const auto si = telemetry_row(s, TelemetryUnits::si, hinge);
  EXPECT_EQ(si[col(si_cols, "x_m")], constants::foot);
  EXPECT_EQ(si[col(si_cols, "Fx_N")], constants::pound_force);
  EXPECT_NEAR(si[col(si_cols, "pitch_deg")], -10.0, 1e-13);
}

TEST(TelemetryWriter, WritesRowsThatReadBackExactly) {
  const fs::path file = telemetry_file(scratch_dir("roundtrip"), "store");
  EXPECT_EQ(file.filename(), "telemetry_store.csv");
  {
    TelemetryWriter w(file, TelemetryUnits::si, {"fin1", "fin2"});
    for (int k = 0; k < 5; ++k) {
      const std::vector<double> hinge = {0.01 * k, -0.02 * k};
      w.write(sample_at(0.1 * k), hinge);
    }
    const std::vector<double> too_few = {0.0};
    EXPECT_THROW(w.write(sample_at(1.0), too_few), std::invalid_argument);
  }
  const io::CsvData d = io::read_csv(file);
  ASSERT_EQ(d.rows.size(), 5u);
  EXPECT_EQ(d.columns, telemetry_columns(TelemetryUnits::si, {"fin1", "fin2"}));
  const std::vector<double> hinge = {0.03, -0.06};
  const auto expected = telemetry_row(sample_at(0.1 * 3), TelemetryUnits::si, hinge);
  // 17 significant digits: each double reads back bit for bit.
  for (std::size_t c = 0; c < expected.size(); ++c) EXPECT_EQ(d.rows[3][c], expected[c]) << d.columns[c];
  EXPECT_NEAR(d.rows[4][d.column("hinge_fin2_deg")], -0.08 / constants::deg, 1e-12);
}

TEST(TelemetryWriter, ResumeDropsRowsAfterTheCheckpointAndAppends) {
  const fs::path dir = scratch_dir("resume");
  const fs::path straight = dir / "telemetry_a.csv", restarted = dir / "telemetry_b.csv";
  {
    TelemetryWriter w(straight, TelemetryUnits::imperial, {});
    for (int k = 0; k <= 8; ++k) w.write(sample_at(0.25 * k));
  }
  {
    // The first run got to step 7 but its last checkpoint was at step 5 (t = 1.25).
    TelemetryWriter w(restarted, TelemetryUnits::imperial, {});
    for (int k = 0; k <= 7; ++k) w.write(sample_at(0.25 * k));
  }
  {
    TelemetryWriter w = TelemetryWriter::resume(restarted, TelemetryUnits::imperial, {}, 1.25);
    for (int k = 6; k <= 8; ++k) w.write(sample_at(0.25 * k));
  }
  EXPECT_EQ(slurp(restarted), slurp(straight));
  // A different header (units changed) is refused rather than mixed.
  EXPECT_THROW(TelemetryWriter::resume(restarted, TelemetryUnits::si, {}, 1.0), RunError);
  EXPECT_THROW(TelemetryWriter::resume(dir / "missing.csv", TelemetryUnits::si, {}, 1.0), RunError);
}

// The writer's columns and the plot script (scripts/freeflight_plot.py, run by `freeflight plot`) must
// agree: write real telemetry, plot it, and check the PNGs appear. Skipped where Debian's python3 with
// matplotlib is absent.
TEST(TelemetryWriter, PlotScriptDrawsWrittenTelemetry) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib and numpy is not available";
  const fs::path script = fs::path(FREEFLIGHT_SOURCE_DIR) / "scripts" / "freeflight_plot.py";
  ASSERT_TRUE(fs::exists(script));
  for (const TelemetryUnits units : {TelemetryUnits::si, TelemetryUnits::imperial}) {
    const fs::path dir = scratch_dir(units == TelemetryUnits::si ? "plot_si" : "plot_imperial");
    {
      TelemetryWriter w(telemetry_file(dir, "store"), units, {"fin1"});
      for (int k = 0; k < 40; ++k) {
        const std::vector<double> hinge = {0.01 * k};
        w.write(sample_at(0.05 * k), hinge);
      }
    }
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "' --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    for (const char* png : {"trajectory_side.png", "trajectory_top.png", "attitude.png", "rates.png",
                            "flight_conditions.png", "coefficients.png", "loads.png", "hinges.png"}) {
      const fs::path f = dir / "plots" / png;
      EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 1000) << f;
    }
    EXPECT_FALSE(fs::exists(dir / "plots" / "convergence.png"));  // no residuals.csv here
  }
  // Nothing to plot: exit status 2 (bad input), with a message on stderr.
  const fs::path empty = scratch_dir("plot_empty");
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + empty.string() + "' 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

// Each ejector adds its force, stroke and phase after the hinges, in the file's units.
TEST(TelemetryWriter, EjectorColumnsFollowTheHinges) {
  const auto cols = telemetry_columns(TelemetryUnits::imperial, {"fin"}, {"fwd", "aft"});
  const std::vector<std::string> tail(cols.end() - 6, cols.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"ejector_fwd_force_lbf", "ejector_fwd_stroke_ft",
                                            "ejector_fwd_phase", "ejector_aft_force_lbf",
                                            "ejector_aft_stroke_ft", "ejector_aft_phase"}));
  EXPECT_EQ(cols[cols.size() - 7], "hinge_fin_deg");
  const std::vector<EjectorTelemetry> ej = {
      {constants::pound_force, constants::foot, motion::EjectorPhase::pushing},
      {0.0, 2 * constants::foot, motion::EjectorPhase::ended}};
  const std::vector<double> hinge = {0.0};
  const auto row = telemetry_row(motion::TelemetrySample{}, TelemetryUnits::imperial, hinge, ej);
  ASSERT_EQ(row.size(), cols.size());
  EXPECT_NEAR(row[col(cols, "ejector_fwd_force_lbf")], 1.0, 1e-14);
  EXPECT_NEAR(row[col(cols, "ejector_fwd_stroke_ft")], 1.0, 1e-14);
  EXPECT_EQ(row[col(cols, "ejector_fwd_phase")], 1.0);
  EXPECT_EQ(row[col(cols, "ejector_aft_phase")], 2.0);
  EXPECT_THROW(telemetry_columns(TelemetryUnits::si, {}, {"a b"}), std::invalid_argument);
  TelemetryWriter w(telemetry_file(scratch_dir("ejectors"), "store"), TelemetryUnits::si, {"fin"},
                    {"fwd", "aft"});
  EXPECT_THROW(w.write(motion::TelemetrySample{}, hinge), std::invalid_argument);  // the ejectors missing
  w.write(motion::TelemetrySample{}, hinge, ej);
}
