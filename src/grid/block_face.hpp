#pragma once
// A face of a structured block: direction d = 0, 1, 2 (i, j, k), low (index 0) or high (index n_d) side.
// Boundary conditions (flow/boundary.hpp), block-to-block interfaces (grid/block_interface.hpp) and the
// coverage check of a deck all name faces by it.

#include <span>
#include <string_view>

#include "core/enum_names.hpp"

namespace freeflight::grid {

enum class Side { imin, imax, jmin, jmax, kmin, kmax };
constexpr int side_dir(Side s) { return static_cast<int>(s) / 2; }
constexpr bool side_is_high(Side s) { return static_cast<int>(s) % 2 == 1; }
constexpr Side side_of(int dir, bool high) { return static_cast<Side>(2 * dir + (high ? 1 : 0)); }
inline constexpr EnumName<Side> side_names[] = {{Side::imin, "imin"}, {Side::imax, "imax"},
                                                {Side::jmin, "jmin"}, {Side::jmax, "jmax"},
                                                {Side::kmin, "kmin"}, {Side::kmax, "kmax"}};
constexpr std::span<const EnumName<Side>> enum_names(Side) { return side_names; }

}  // namespace freeflight::grid
