# Layers, lowest first; dependencies point downward only (DESIGN.md "Layers").
freeflight_layer(core DEPS fmt::fmt)
# The instruction set the build was configured for, named in --version and refused on a CPU without it.
set_property(SOURCE core/cpu_features.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             FREEFLIGHT_ARCH_NAME="${FREEFLIGHT_ARCH}")
freeflight_layer(parallel DEPS freeflight::core MPI::MPI_CXX)
freeflight_layer(io DEPS freeflight::core CGNS::CGNS)
freeflight_layer(grid DEPS freeflight::core CGNS::CGNS)
freeflight_layer(motion DEPS freeflight::core)
freeflight_layer(flow DEPS freeflight::grid freeflight::parallel OpenMP::OpenMP_CXX)
freeflight_layer(overset DEPS freeflight::grid)
freeflight_layer(coupling DEPS freeflight::flow freeflight::overset freeflight::motion freeflight::io freeflight::parallel)
freeflight_layer(case DEPS freeflight::coupling tomlplusplus::tomlplusplus)
freeflight_layer(app DEPS freeflight::case freeflight::coupling CLI11::CLI11)
target_compile_definitions(ff_app PUBLIC FREEFLIGHT_VERSION="${PROJECT_VERSION}")

# The freeflight command-line program: a thin main over the app layer.
add_executable(freeflight freeflight_main.cpp)
target_link_libraries(freeflight PRIVATE freeflight::app)
set_target_properties(freeflight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(ff_app PRIVATE FREEFLIGHT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/freeflight_plot.py")
target_compile_definitions(ff_app PRIVATE FREEFLIGHT_COMPARE_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/freeflight_compare.py")
