# Curve and surface evaluation benchmark against OpenCASCADE (Geom_* and cached GeomAdaptor_*)
# and SISL. The peers are linked into this program only; SISL is AGPL and never reaches the
# libraries.
find_package(OpenCASCADE REQUIRED CONFIG
  COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
  HINTS /usr/lib/x86_64-linux-gnu/cmake/opencascade)
find_path(SISL_INCLUDE_DIR sisl.h REQUIRED)
find_library(SISL_LIBRARY NAMES sisl libsisl.a PATHS /usr/lib REQUIRED)
get_filename_component(COONS_SHARED_DIR_BENCH ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

add_executable(bench_splines bench_splines.cpp)
target_include_directories(bench_splines SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR} ${SISL_INCLUDE_DIR})
target_link_libraries(bench_splines PRIVATE coons_options coons_curves coons_surfaces
  TKernel TKMath TKG3d TKGeomBase ${SISL_LIBRARY})
target_compile_definitions(bench_splines PRIVATE COONS_SHARED_DIR="${COONS_SHARED_DIR_BENCH}")
