find_package(benchmark REQUIRED)
# Each bench/<area>/CMakeLists.txt declares its own programs.
file(GLOB bench_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${bench_dirs})
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()
