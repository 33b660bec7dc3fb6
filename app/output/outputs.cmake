# The output layer: ParaView files, CSV tables and Cairo snapshots, each written atomically.
# Included by the top-level CMakeLists.txt after orehold_core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo) # the SVG surface is in the same library

# The run page's template, embedded as a string so that the binary needs no data files.
set(OREHOLD_PAGE_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/run_page_html.h)
add_custom_command(OUTPUT ${OREHOLD_PAGE_HEADER}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_LIST_DIR}/page/index.html -DOUT=${OREHOLD_PAGE_HEADER}
          -DNAME=kRunPageHtml -P ${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_LIST_DIR}/page/index.html ${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake
  COMMENT "Embedding the run page")

add_library(orehold_output STATIC
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cairo_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/chart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_page.cpp
  ${OREHOLD_PAGE_HEADER}
  ${CMAKE_CURRENT_LIST_DIR}/snapshot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk_writer.cpp
)
target_include_directories(orehold_output PUBLIC ${CMAKE_CURRENT_LIST_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(orehold_output PUBLIC orehold_core PRIVATE PkgConfig::CAIRO fmt::fmt)
