# Finds the CGNS mid-level library (Debian: libcgns-dev, cgnslib.h and libcgns.so) and defines the
# imported target CGNS::CGNS. Debian's libcgns.so is built on HDF5 and carries its own dependency on
# libhdf5_serial, so nothing else is linked; a static libcgns.a would also need HDF5 (CGNS_HDF5_LIBRARIES).
find_path(CGNS_INCLUDE_DIR cgnslib.h PATH_SUFFIXES cgns)
find_library(CGNS_LIBRARY NAMES cgns)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CGNS REQUIRED_VARS CGNS_LIBRARY CGNS_INCLUDE_DIR)
if(CGNS_FOUND AND NOT TARGET CGNS::CGNS)
  add_library(CGNS::CGNS UNKNOWN IMPORTED)
  set_target_properties(CGNS::CGNS PROPERTIES IMPORTED_LOCATION "${CGNS_LIBRARY}"
                                              INTERFACE_INCLUDE_DIRECTORIES "${CGNS_INCLUDE_DIR}")
  if(CGNS_LIBRARY MATCHES "\\.a$")
    find_package(HDF5 REQUIRED COMPONENTS C)
    set_property(TARGET CGNS::CGNS APPEND PROPERTY INTERFACE_LINK_LIBRARIES ${HDF5_C_LIBRARIES})
  endif()
endif()
mark_as_advanced(CGNS_INCLUDE_DIR CGNS_LIBRARY)
