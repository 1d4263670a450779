#include <fmt/format.h>

#include <string>

#include "coupling/flow_run.hpp"

namespace freeflight::coupling {

std::string describe_overset(const FlowConfig& cfg) {
  const OversetConfig& o = cfg.overset;
  if (!o.enabled) return {};
  const overset::AssemblyOptions& a = o.assembly;
  std::string s = fmt::format(
      "overset: {} fringe layers, overlap minimisation {}, open wall surfaces {}, at most {} orphan(s) per "
      "step, on-surface tolerance {:.3g} of a body's size\n",
      a.fringe_layers, a.minimise_overlap ? "on" : "off", o.cap_open_surfaces ? "capped" : "left open",
      o.max_orphans, a.on_surface_tolerance);
  if (!o.priority.empty()) {
    std::string p;
    for (std::size_t k = 0; k < o.priority.size(); ++k)
      p += fmt::format("{}block {}: {}", p.empty() ? "" : ", ", k + 1, o.priority[k]);
    s += fmt::format("overset priorities (higher wins the overlap): {}\n", p);
  }
  for (const ClosingSurfaceConfig& c : o.closing_surfaces)
    s += fmt::format("overset closing surface: {} closes the body of block {}'s superblock ({})\n",
                     c.file.filename().string(), c.block + 1, c.origin);
  for (std::size_t g = 0; g < o.group_names.size(); ++g) {
    std::string bodies;
    for (std::size_t b = 0; b < o.body_group.size() && b < cfg.bodies.size(); ++b)
      if (o.body_group[b] == int(g))
        bodies += fmt::format("{}'{}'", bodies.empty() ? "" : ", ", cfg.bodies[b].name);
    s += fmt::format("overset group '{}': bodies {}\n", o.group_names[g], bodies);
  }
  return s;
}

}  // namespace freeflight::coupling
