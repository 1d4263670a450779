#pragma once
// Reads the aerodynamic-coefficient tables of `[aero] model = "table"` from CSV files into a
// motion::AeroTable (format: docs/aero-table-format.md). Every error is an InputError
// "file:line: what was found, what was expected".
//
// Coefficient file: a header naming the columns, then one row per (Mach, total angle of attack) point of
// a full rectangular grid, grouped by Mach (increasing), with the same increasing angles in every group:
//   mach,alpha_deg,CA,CN,CY,Cl,Cm,Cn
// `alpha_rad` may replace `alpha_deg`; CY, Cl, Cn may be left out (0, as for a body of revolution);
// Clp, Cmq, Cnr may be added, then equal at every angle of one Mach (they depend on Mach only).
// Damping file (optional, instead of damping columns): `mach,Clp,Cmq,Cnr`, Mach increasing.
// Lines starting with '#' and blank lines are skipped; spaces around values are ignored.

#include <filesystem>

#include "motion/aero_model.hpp"

namespace freeflight::deck {

// The coefficients, and the damping when the file has damping columns (else none).
motion::AeroTable read_aero_table(const std::filesystem::path& coefficients_csv);
// The coefficients from one file and the damping from another. The coefficient file must then not have
// damping columns.
motion::AeroTable read_aero_table(const std::filesystem::path& coefficients_csv,
                                  const std::filesystem::path& damping_csv);
// Reads a damping file into `table` (replacing any damping it had).
void read_aero_damping(const std::filesystem::path& damping_csv, motion::AeroTable& table);

}  // namespace freeflight::deck
