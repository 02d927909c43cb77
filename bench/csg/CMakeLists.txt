# CSG boolean benchmark: the cases of ../shared/peers/cases.mjs evaluated with the Coons C++ API,
# printed in the JSON-lines schema of manifold-bench.mjs so that bench/compare_manifold.sh can
# set them beside manifold-3d's figures from the same session.
find_package(nlohmann_json REQUIRED)
add_executable(bench_csg bench_csg.cpp csg_cases.cpp)
target_include_directories(bench_csg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_csg PRIVATE coons_options coons_csg coons_io nlohmann_json::nlohmann_json)
target_compile_definitions(bench_csg PRIVATE
  COONS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
