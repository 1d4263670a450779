#pragma once
// The Cartesian grids around a store (issue 10; thesis §3.3.1): a uniform interface mesh that moves with
// the store and bridges its fine near-body grids and the coarse background, and a stretched background box
// with far-field boundaries, small for a pinned run, tall for a translating one.
//
// Overlap rules (DESIGN.md "Overset assembly"): the store grids' outer boundary lies at least
// `margin_cells` (5) interface cells inside the interface mesh, and the interface mesh lies at least 5
// background cells inside the background's uniform core (under any rotation about the centre for a pinned
// store, along the whole fall for a translating one), so every fringe finds donors that are solving cells.

#include <cstdint>
#include <string>

#include "core/enum_names.hpp"
#include "core/vec3.hpp"
#include "grid/generated_block.hpp"

namespace freeflight::grid {

// A uniform Cartesian block lo..hi with cubic cells of `spacing` (hi - lo a whole number of cells in every
// direction), every face overset, component interface_mesh.
struct InterfaceMeshParams {
  Vec3 lo{-1.0, -1.0, -1.0};
  Vec3 hi{1.0, 1.0, 1.0};
  double spacing = 0.1;
  std::string name = "interface";
  int index = 0;
};
GeneratedBlock make_interface_mesh(const InterfaceMeshParams& params);

// The interface mesh around store grids whose bounding box (in the store's frame) is inner_lo..inner_hi:
// `spacing` (> 0), the box grown by max(margin_cells * spacing, margin_cells * background_spacing) on every
// side and rounded out to whole cells, centred on the inner box.
InterfaceMeshParams size_interface_mesh(const Vec3& inner_lo, const Vec3& inner_hi, double spacing,
                                        double background_spacing, int margin_cells = 5);

enum class BackgroundKind { pinned, translating };
inline constexpr EnumName<BackgroundKind> background_kind_names[] = {
    {BackgroundKind::pinned, "pinned"}, {BackgroundKind::translating, "translating"}};
constexpr std::span<const EnumName<BackgroundKind>> enum_names(BackgroundKind) {
  return background_kind_names;
}

// A box lo..hi whose cells are uniform (core_spacing) over core_lo..core_hi and grow geometrically by at
// most `stretch` per cell from the core to the box's faces, every face farfield, component background.
// Axis-aligned in C.
struct BackgroundParams {
  Vec3 core_lo{-1.0, -1.0, -1.0};
  Vec3 core_hi{1.0, 1.0, 1.0};
  double core_spacing = 0.2;
  Vec3 lo{-10.0, -10.0, -10.0};
  Vec3 hi{10.0, 10.0, 10.0};
  double stretch = 1.15;
  std::string name = "background";
  int index = 0;
};
GeneratedBlock make_background(const BackgroundParams& params);

// Sizes the background from the store and a cell budget: the core holds the interface mesh's bounding
// sphere about `centre` (radius interface_radius) grown by margin_cells core cells, and for a translating
// store the whole path (the sphere swept `fall_distance` in -y, the CFD frame's down, and `drift_distance`
// in +x, downstream: a translating store's drag carries it aft of where it was released); the box reaches
// far_field_lengths store lengths beyond the core on every side; core_spacing is the largest that keeps
// the cell count at or below target_cells (with the stretch given), and never below min_core_spacing (the
// interface spacing: the background is never finer than the interface mesh).
struct BackgroundSizing {
  BackgroundKind kind = BackgroundKind::pinned;
  Vec3 centre{};                  // the store's CG in C at t = 0
  double interface_radius = 1.0;  // the interface mesh's farthest corner from the centre
  double store_length = 1.0;
  double fall_distance = 0.0;   // translating only (> 0)
  double drift_distance = 0.0;  // translating only (>= 0)
  double far_field_lengths = 3.0;
  std::int64_t target_cells = 200'000;
  double stretch = 1.15;
  double min_core_spacing = 0.0;
  int margin_cells = 5;
};
BackgroundParams size_background(const BackgroundSizing& sizing);

}  // namespace freeflight::grid
