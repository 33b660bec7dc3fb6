# The output layer: ParaView files, CSV tables and Cairo snapshots, each written atomically.
# Included by the top-level CMakeLists.txt after orehold_core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo) # the SVG surface is in the same library

add_library(orehold_output STATIC
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/snapshot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_writer.cpp
)
target_include_directories(orehold_output PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(orehold_output PUBLIC orehold_core PRIVATE PkgConfig::CAIRO fmt::fmt)
