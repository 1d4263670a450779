#pragma once
// CGNS solution files (docs/output-files.md "CGNS"): one base "Base" (cell and physical dimension 3),
// one structured zone per block with its vertex coordinates (GridCoordinates: CoordinateX/Y/Z, double),
// one FlowSolution_t "FlowSolution" at CellCenter holding the given fields (double) and the cell iblank
// as the Integer field "Iblank", and the time: BaseIterativeData "TimeIterValues" (one step: TimeValues
// and IterationValues) with a ZoneIterativeData per zone pointing at "FlowSolution", which is how
// ParaView's CGNS reader finds the time of a file.
//
// SIDS has no iblank array of its own (its OversetHoles_t lists hole points, which post-processors do not
// show); a FlowSolution field "Iblank" is the convention overset codes and their post-processors share,
// and at CellCenter it is the solver's own cell iblank (1 active, 0 hole, -1 fringe), not a vertex guess.
//
// The writer takes plain arrays, no grid or flow types. The file is written under a temporary name
// (<file>.tmp) and renamed over <file> once the CGNS library has closed it without error, so a reader
// never sees a half-written file. Every CGNS call is checked: a failure is a WriteError naming the file
// and the library's reason.

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace freeflight::io {

// SIDS DimensionalExponents of a quantity: the powers of mass, length, time, temperature and angle
// (density {1, -3, 0, 0, 0}, velocity {0, 1, -1, 0, 0}). The values themselves are non-dimensional (the
// base's DataClass NormalizedByUnknownDimensional), the exponents say what they were made from. All zero:
// a pure number (Mach), written as DataClass NondimensionalParameter. None: nothing written, the field
// inherits the base's class (for user-defined names, whose exponents cgnscheck cannot check).
using CgnsExponents = std::array<double, 5>;

struct CgnsCellField {
  std::string name;                // a CGNS data name (<= 32 characters), e.g. "Density", "VelocityX"
  std::span<const double> values;  // one per interior cell, i fastest
  std::optional<CgnsExponents> exponents;
};

struct CgnsZoneSolution {
  std::string name;                      // the zone name: unique in the file, 1..32 characters, no '/'
  std::array<int, 3> vertices{0, 0, 0};  // vertex counts (cells + 1), each >= 2
  std::span<const double> x, y, z;       // one per interior vertex, i fastest
  std::span<const int> iblank;           // one per interior cell, i fastest; empty: no "Iblank" field
  std::vector<CgnsCellField> fields;
};

// Writes zones one at a time, so that a caller gathering blocks from other ranks holds one at once.
class CgnsSolutionWriter {
 public:
  // Opens <file>.tmp and writes the base and its time (one step: `time`, iteration `step`).
  CgnsSolutionWriter(const std::filesystem::path& file, double time, long step);
  CgnsSolutionWriter(const CgnsSolutionWriter&) = delete;
  CgnsSolutionWriter& operator=(const CgnsSolutionWriter&) = delete;
  ~CgnsSolutionWriter();  // unclosed (after another error): closes and removes the temporary

  // Throws RunError when the arrays do not fit the vertex counts or the name is unusable.
  void add_zone(const CgnsZoneSolution& zone);
  // Closes the file and renames it to `file`.
  void close();

 private:
  void write_base(double time, long step);

  std::filesystem::path m_file, m_tmp;
  int m_fn = -1;
  int m_base = 0;
  std::vector<std::string> m_zone_names;
};

// All zones at once.
void write_cgns_solution(const std::filesystem::path& file, std::span<const CgnsZoneSolution> zones,
                         double time, long step);

}  // namespace freeflight::io
