# Mesh reading/writing speed against tinyobjloader and assimp (linked here only), and the
# long run of the mesh readers' mutation fuzzer.
find_package(tinyobjloader QUIET)
find_package(assimp QUIET)
if(tinyobjloader_FOUND AND assimp_FOUND)
  add_executable(bench_mesh_io mesh_io_bench.cpp)
  target_link_libraries(bench_mesh_io PRIVATE coons_options coons_io
    tinyobjloader::tinyobjloader_double assimp::assimp TBB::tbb)
else()
  message(STATUS "bench_mesh_io skipped: needs libtinyobjloader-dev and libassimp-dev")
endif()
add_executable(bench_mesh_fuzz mesh_fuzz_bench.cpp)
target_include_directories(bench_mesh_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_mesh_fuzz PRIVATE coons_options coons_io)
