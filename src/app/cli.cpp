#include "app/cli.hpp"

namespace freeflight::app {
int main(int, char**) { return 0; }
}  // namespace freeflight::app
