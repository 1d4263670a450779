# A deliberately broken tree for tests/CMakeLists.txt's repo.layers_catch: check-layers must refuse it.
freeflight_layer(core)
freeflight_layer(grid DEPS freeflight::core)
freeflight_layer(motion DEPS freeflight::core freeflight::grid)
freeflight_layer(flow DEPS freeflight::grid)
