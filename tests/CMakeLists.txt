find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the repository and the read-only ../shared material (may be absent:
# tests that need it skip).
get_filename_component(COONS_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

# coons_test_suite(MODULE DEPS ...): one executable per module from tests/<module>/*_test.cpp.
function(coons_test_suite module)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(coons_${module}_tests ${sources})
  if(TARGET coons_${module})
    target_link_libraries(coons_${module}_tests PRIVATE coons_${module})
  endif()
  target_link_libraries(coons_${module}_tests PRIVATE coons_options ${ARG_DEPS}
    GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(coons_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(coons_${module}_tests PRIVATE
    COONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COONS_SHARED_DIR="${COONS_SHARED_DIR}"
    COONS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(coons_${module}_tests DISCOVERY_TIMEOUT 120
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS ${module})
endfunction()

coons_test_suite(kernel)
coons_test_suite(curves)
coons_test_suite(surfaces)
coons_test_suite(tessellate DEPS coons_io)
if(TARGET coons_tessellate_tests)
  # The tessellator's private evaluator is tested directly.
  target_include_directories(coons_tessellate_tests PRIVATE ${PROJECT_SOURCE_DIR}/tessellate/src)
endif()
coons_test_suite(csg)
coons_test_suite(render DEPS coons_io)
coons_test_suite(io DEPS coons_render PkgConfig::LIB3MF)
if(TARGET coons_io_tests)
  # The scene language's parts (values, parser, evaluator) are private to io and tested
  # directly.
  target_include_directories(coons_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
endif()
coons_test_suite(apps DEPS coons_io coons_render)
if(TARGET coons_apps_tests)
  # The CLI tests run the real `coons` binary.
  add_dependencies(coons_apps_tests coons)
  target_compile_definitions(coons_apps_tests PRIVATE COONS_CLI="$<TARGET_FILE:coons>")
  # Writes docs/compatibility.md and the corpus test's list of passing files from a run of
  # OpenSCAD's corpus (bench/scad_corpus/update_compatibility.sh). Not registered in ctest.
  add_executable(coons_corpus_report apps/corpus_report.cpp)
  target_link_libraries(coons_corpus_report PRIVATE coons_options)
  target_include_directories(coons_corpus_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(coons_corpus_report coons)
  target_compile_definitions(coons_corpus_report PRIVATE COONS_CLI="$<TARGET_FILE:coons>"
    COONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COONS_SHARED_DIR="${COONS_SHARED_DIR}")
endif()

# Golden images are rewritten by this tool (`make golden`), never by a test mode. Built with
# the tests, not registered in ctest.
if(TARGET coons_render_tests)
  add_executable(coons_update_golden render/update_golden.cpp)
  target_link_libraries(coons_update_golden PRIVATE coons_render coons_io coons_options)
  target_include_directories(coons_update_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)
  target_compile_definitions(coons_update_golden PRIVATE COONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Optional suites with their own CMakeLists (e.g. the OpenCASCADE cross-checks).
file(GLOB extra_suites CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${extra_suites})
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()

# The csg module's private pieces (the exact engine's sliver removal, the BSP boolean, the
# rounding repairs, ...) are tested directly: the tests see csg/src and CGAL, with CGAL
# configured as in coons_csg.
if(TARGET coons_csg_tests)
  target_include_directories(coons_csg_tests PRIVATE ${PROJECT_SOURCE_DIR}/csg/src)
  target_link_libraries(coons_csg_tests PRIVATE CGAL::CGAL)
  target_compile_definitions(coons_csg_tests PRIVATE CGAL_HAS_NO_THREADS)
endif()

# The Delaunay tests compare with CGAL's Delaunay_triangulation_2.
if(TARGET coons_tessellate_tests)
  target_link_libraries(coons_tessellate_tests PRIVATE CGAL::CGAL)
  target_compile_definitions(coons_tessellate_tests PRIVATE CGAL_HAS_NO_THREADS)
endif()
