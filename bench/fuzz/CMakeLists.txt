# The long CSG fuzz run (the short one is in ctest).
add_executable(bench_csg_fuzz bench_csg_fuzz.cpp)
target_include_directories(bench_csg_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_csg_fuzz PRIVATE coons_options coons_csg)
