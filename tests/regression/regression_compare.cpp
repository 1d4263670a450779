// regression_compare: a run's final fields (and residual history) against a stored reference of the
// regression tier (tests/regression/README.md).
//
//   regression_compare --run RUN_DIR --reference REF_DIR --case NAME
//   regression_compare --run RUN_DIR --reference REF_DIR --rtol R --atol A
//                      [--residual-factor F] [--steps-fraction S]
//
// --case takes the case's tolerances from case_tolerances.hpp (what the tests use); the explicit form is
// for measuring (--rtol 0 --atol 0 prints each variable's largest difference).
// RUN_DIR: a results folder; its solution file of the highest step (`<stem>_<step>.q` from freeflight run,
// `<stem>_<step>.f` from the vortex driver) is compared with REF_DIR/final.q (or final.f). When REF_DIR
// holds final_cells.xyz (an overset case: the cell centres with their iblank), the run's cells file must
// have the same iblank (the hole cut is geometry: no change of round-off in the flow may move it) and
// reference holes are not compared (their values are never used). With --residual-factor, the final
// normalised residual (residuals.csv, l2_norm) of run and reference must agree within that factor, and
// with --steps-fraction the step counts within that fraction (steady runs that stop at a residual drop).
// Exit status: 0 pass, 1 a comparison failed (the worst point is printed), 2 bad arguments or files.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "case_tolerances.hpp"
#include "core/error.hpp"
#include "field_compare.hpp"
#include "grid/plot3d.hpp"
#include "io/csv_table.hpp"
#include "solution_file.hpp"

namespace fs = std::filesystem;
using namespace freeflight;
using namespace freeflight::regression;

namespace {

struct Options {
  fs::path run, reference;
  Tolerance tol;
  std::optional<double> residual_factor, steps_fraction;
};

double number(const std::string& flag, const char* text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != std::string(text).size() || !std::isfinite(v) || v < 0.0)
    throw InputError(fmt::format("{}: '{}' is not a number >= 0", flag, text));
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  bool have_rtol = false, have_atol = false;
  for (int a = 1; a < argc; ++a) {
    const std::string flag = argv[a];
    if (a + 1 >= argc) throw InputError(fmt::format("{} needs a value", flag));
    const char* value = argv[++a];
    if (flag == "--run")
      o.run = value;
    else if (flag == "--reference")
      o.reference = value;
    else if (flag == "--case") {
      const std::optional<CaseTolerance> c = case_tolerance(value);
      if (!c) throw InputError(fmt::format("--case: no case '{}' in case_tolerances.hpp", value));
      o.tol = c->field;
      have_rtol = have_atol = true;
      if (c->residual_factor > 0.0) o.residual_factor = c->residual_factor;
      if (c->steps_fraction > 0.0) o.steps_fraction = c->steps_fraction;
    } else if (flag == "--rtol")
      o.tol.rtol = number(flag, value), have_rtol = true;
    else if (flag == "--atol")
      o.tol.atol = number(flag, value), have_atol = true;
    else if (flag == "--residual-factor")
      o.residual_factor = number(flag, value);
    else if (flag == "--steps-fraction")
      o.steps_fraction = number(flag, value);
    else
      throw InputError(fmt::format("unknown option {}", flag));
  }
  if (o.run.empty() || o.reference.empty() || !have_rtol || !have_atol)
    throw InputError(
        "usage: regression_compare --run RUN_DIR --reference REF_DIR (--case NAME | --rtol R --atol A "
        "[--residual-factor F] [--steps-fraction S])");
  return o;
}

// The solution file of the highest step in a results folder, and its stem and step.
struct Latest {
  fs::path file;
  std::string stem, step;
};
Latest latest_solution(const fs::path& dir) {
  const std::regex name(R"((.+)_(\d{6,})\.(q|f))");  // the step at least 6 digits wide, as written
  std::optional<Latest> best;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string s = e.path().filename().string();
    if (!std::regex_match(s, m, name)) continue;
    if (!best || std::stoll(m[2].str()) > std::stoll(best->step))
      best = Latest{e.path(), m[1].str(), m[2].str()};
  }
  if (!best) throw InputError(fmt::format("{}: no <stem>_<step>.q or .f solution file", dir.string()));
  return *best;
}

fs::path reference_solution(const fs::path& dir) {
  for (const char* n : {"final.q", "final.f"})
    if (fs::exists(dir / n)) return dir / n;
  throw InputError(fmt::format("{}: no final.q or final.f (make regression-refs writes them)", dir.string()));
}

std::vector<std::vector<int>> iblanks(const fs::path& cells_file) {
  std::vector<std::vector<int>> out;
  for (const grid::Plot3dGridBlock& b : grid::read_plot3d(cells_file).blocks) out.push_back(b.iblank);
  return out;
}

// The final row of residuals.csv: its step and normalised residual.
std::pair<double, double> final_residual(const fs::path& file) {
  const io::CsvData d = io::read_csv(file);
  const int step = d.column("step"), norm = d.column("l2_norm");
  if (step < 0 || norm < 0 || d.rows.empty())
    throw InputError(fmt::format("{}: no rows with step and l2_norm", file.string()));
  return {d.rows.back()[std::size_t(step)], d.rows.back()[std::size_t(norm)]};
}

bool compare_residuals(const Options& o) {
  bool pass = true;
  const auto [run_step, run_l2] = final_residual(o.run / "residuals.csv");
  const auto [ref_step, ref_l2] = final_residual(o.reference / "residuals.csv");
  if (o.residual_factor) {
    const double ratio = std::max(run_l2, ref_l2) / std::min(run_l2, ref_l2);
    const bool ok = run_l2 > 0.0 && ref_l2 > 0.0 && ratio <= *o.residual_factor;
    std::printf("%s residual: final l2_norm run %.6g, reference %.6g (ratio %.3g, allowed %.3g)\n",
                ok ? "PASS" : "FAIL", run_l2, ref_l2, ratio, *o.residual_factor);
    pass = pass && ok;
  }
  if (o.steps_fraction) {
    const bool ok = std::abs(run_step - ref_step) <= *o.steps_fraction * ref_step;
    std::printf("%s steps: run %.0f, reference %.0f (allowed difference %.3g of the reference's)\n",
                ok ? "PASS" : "FAIL", run_step, ref_step, *o.steps_fraction);
    pass = pass && ok;
  }
  return pass;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const Latest run = latest_solution(o.run);
    const fs::path ref = reference_solution(o.reference);
    std::printf("regression_compare: %s against %s (rtol %g, atol %g of each variable's scale)\n",
                run.file.string().c_str(), ref.string().c_str(), o.tol.rtol, o.tol.atol);
    const SolutionFile a = read_solution_file(run.file);
    const SolutionFile b = read_solution_file(ref);
    bool pass = true;

    std::vector<std::vector<bool>> skip;
    if (fs::exists(o.reference / "final_cells.xyz")) {
      fs::path cells = o.run / fmt::format("{}_{}_cells.xyz", run.stem, run.step);
      if (!fs::exists(cells)) cells = o.run / fmt::format("{}_cells.xyz", run.stem);
      const auto ib_run = iblanks(cells), ib_ref = iblanks(o.reference / "final_cells.xyz");
      std::size_t differ = 0, holes = 0;
      for (std::size_t blk = 0; blk < ib_ref.size(); ++blk) {
        skip.emplace_back(ib_ref[blk].size(), false);
        for (std::size_t m = 0; m < ib_ref[blk].size(); ++m) {
          skip[blk][m] = ib_ref[blk][m] == 0;
          holes += skip[blk][m];
          if (blk >= ib_run.size() || m >= ib_run[blk].size() || ib_run[blk][m] != ib_ref[blk][m]) ++differ;
        }
      }
      std::printf("%s iblank: %zu of the reference's cells differ in the run (%zu reference holes skipped)\n",
                  differ == 0 ? "PASS" : "FAIL", differ, holes);
      pass = pass && differ == 0;
    }

    const FieldComparison c = compare_fields(a, b, o.tol, skip);
    std::vector<std::string> names =
        b.q_file
            ? std::vector<std::string>{"rho", "rho (u - u_C)", "rho (v - v_C)", "rho (w - w_C)", "E_relative"}
            : std::vector<std::string>{"rho", "rho u", "rho v", "rho w", "E"};
    names.resize(c.reference_max.size());
    for (std::size_t v = 0; v < names.size(); ++v)
      if (names[v].empty()) names[v] = fmt::format("variable {}", v + 1);
    std::printf("%s\n", describe(c, names).c_str());
    for (std::size_t v = 0; v < c.reference_max.size(); ++v)
      std::printf("  %-14s scale %.6g, max |run - reference| %.3g = %.3g of the scale\n", names[v].c_str(),
                  c.scale[v], c.largest_error[v],
                  c.scale[v] > 0.0 ? c.largest_error[v] / c.scale[v] : c.largest_error[v]);
    pass = pass && c.pass;
    if (o.residual_factor || o.steps_fraction) pass = compare_residuals(o) && pass;
    std::printf("regression_compare: %s\n", pass ? "PASS" : "FAIL");
    return pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regression_compare: error: %s\n", e.what());
    return 2;
  }
}
