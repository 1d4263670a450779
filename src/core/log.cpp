#include "core/log.hpp"

namespace freeflight::log {

Settings& settings() {
  static Settings s;
  return s;
}

}  // namespace freeflight::log
