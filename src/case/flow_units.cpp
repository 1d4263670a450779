#include "case/flow_units.hpp"

namespace freeflight::deck {

// Non-dimensional decks only so far: every value a bare number in flow units (the dimensional helper
// replaces this file).
double FlowUnits::length(const Table& t, std::string_view key) const {
  return t.quantity(key, Dimension::none);
}
double FlowUnits::length_or(const Table& t, std::string_view key, double fallback) const {
  return t.quantity_or(key, Dimension::none, fallback);
}
Vec3 FlowUnits::point(const Table& t, std::string_view key) const { return t.vec3(key, Dimension::none); }
Vec3 FlowUnits::point_or(const Table& t, std::string_view key, const Vec3& fallback) const {
  return t.vec3_or(key, Dimension::none, fallback);
}
double FlowUnits::area_or(const Table& t, std::string_view key, double fallback) const {
  return t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::time(const Table& t, std::string_view key) const {
  return t.quantity(key, Dimension::none);
}
double FlowUnits::time_or(const Table& t, std::string_view key, double fallback) const {
  return t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::speed_or(const Table& t, std::string_view key, double fallback) const {
  return t.quantity_or(key, Dimension::none, fallback);
}
Vec3 FlowUnits::velocity_or(const Table& t, std::string_view key, const Vec3& fallback) const {
  return t.vec3_or(key, Dimension::none, fallback);
}
double FlowUnits::rate(const Table& t, std::string_view key) const {
  return t.quantity(key, Dimension::none);
}
double FlowUnits::rate_or(const Table& t, std::string_view key, double fallback) const {
  return t.quantity_or(key, Dimension::none, fallback);
}
double FlowUnits::frequency(const Table& t, std::string_view key) const {
  return t.quantity(key, Dimension::none);
}

FlowUnits parse_flow_units(const Table&) { return {}; }

}  // namespace freeflight::deck
