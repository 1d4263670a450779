#pragma once
// The regression tier's field comparison (tests/regression/README.md): a run's final solution against a
// stored reference, per variable v and at every point,
//     |a - b| <= atol * max|b_v| + rtol * |b|
// (a the run, b the reference, max|b_v| over every block's points of that variable; for the conserved
// state's three momentum components the largest of the three): the absolute part scales with the
// variable, so a quantity that is near zero somewhere (a momentum component, behind a stagnation point)
// is not held to a relative error of its round-off there. The worst point is the one with the largest ratio
// of the error to what is allowed there (> 1: the comparison fails).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "solution_file.hpp"

namespace freeflight::regression {

struct Tolerance {
  double rtol = 0.0;
  double atol = 0.0;  // a fraction of max|b| of each variable
};

struct WorstPoint {
  int block = -1;  // 0-based; -1 when nothing was compared
  std::array<int, 3> ijk{0, 0, 0};
  int variable = 0;
  double run = 0.0, reference = 0.0;
  double ratio = 0.0;  // |a - b| / allowed; infinite for a NaN or an error where nothing is allowed
};

struct FieldComparison {
  bool pass = true;
  std::size_t compared = 0;  // point-variable pairs
  std::size_t failed = 0;
  WorstPoint worst;
  std::vector<double> reference_max;  // max|b| per variable
  std::vector<double> scale;          // what atol multiplies, per variable (see above)
  std::vector<double> largest_error;  // max|a - b| per variable (NaN when some point has a NaN)
};

// `skip[b][m]` true: point m of block b is not compared (an overset hole in the reference); empty: every
// point. Throws InputError when the two files do not have the same blocks, dimensions and variables.
FieldComparison compare_fields(const SolutionFile& run, const SolutionFile& reference, const Tolerance& tol,
                               const std::vector<std::vector<bool>>& skip = {});

// One line per outcome: "PASS ..." or "FAIL ...", with the worst point (block and i j k 1-based, as
// Plot3D numbers them) and the variable's name.
std::string describe(const FieldComparison& c, const std::vector<std::string>& variable_names);

}  // namespace freeflight::regression
