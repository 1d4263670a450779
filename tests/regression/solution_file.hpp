#pragma once
// Reading back the Plot3D solution files freeflight writes: the flow run's q files (coupling/flow_output:
// per block a header record of Mach, alpha, Re, time and a record of the 5 relative conserved variables
// at the cell centres) and the io layer's function files (io/plot3d_solution.hpp: any number of
// cell-centred variables per block; the vortex driver writes one). The io layer has writers for both but
// no reader (its tests read the files with local helpers), so the regression tier carries this one:
// binary, Fortran records, multi-grid, double precision - exactly the layout both writers produce, in
// either byte order. Anything else is refused with an InputError naming the file.

#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>

namespace freeflight::regression {

struct SolutionBlock {
  std::array<int, 3> dims{0, 0, 0};  // points per direction (cells for freeflight's files)
  int variables = 0;
  std::array<double, 4> header{0, 0, 0, 0};  // q files: Mach, alpha (deg), Re, time; function files: 0
  std::vector<double> values;                // variable-major, then i fastest, j, k
  std::size_t points() const { return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]); }
  double at(int variable, std::size_t point) const {
    return values[std::size_t(variable) * points() + point];
  }
};

struct SolutionFile {
  bool q_file = false;  // q layout (5 variables, a header per block) or a function file
  std::vector<SolutionBlock> blocks;
};

SolutionFile read_solution_file(const std::filesystem::path& file);

}  // namespace freeflight::regression
