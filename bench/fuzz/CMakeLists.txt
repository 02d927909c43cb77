# The long CSG fuzz run (the short one is in ctest).
add_executable(bench_csg_fuzz bench_csg_fuzz.cpp)
target_include_directories(bench_csg_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_csg_fuzz PRIVATE coons_options coons_csg)

# The long input fuzz run (readers and CLI; the short one is tests/apps/fuzz_test.cpp).
add_executable(bench_input_fuzz bench_input_fuzz.cpp)
target_include_directories(bench_input_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_input_fuzz PRIVATE coons_options coons_io)
add_dependencies(bench_input_fuzz coons)
target_compile_definitions(bench_input_fuzz PRIVATE COONS_CLI="$<TARGET_FILE:coons>"
  COONS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  COONS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
