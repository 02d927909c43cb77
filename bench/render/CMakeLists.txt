# Renderer benchmarks: Coons against Mesa's llvmpipe through OSMesa (Debian libosmesa6-dev).
find_library(COONS_OSMESA_LIBRARY OSMesa)
find_path(COONS_OSMESA_INCLUDE GL/osmesa.h)
if(NOT COONS_OSMESA_LIBRARY OR NOT COONS_OSMESA_INCLUDE)
  message(WARNING "OSMesa not found (libosmesa6-dev): bench_render_llvmpipe is not built")
  return()
endif()
add_executable(bench_render_llvmpipe bench_render_llvmpipe.cpp bench_meshes.cpp osmesa_peer.cpp)
target_include_directories(bench_render_llvmpipe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${COONS_OSMESA_INCLUDE})
target_compile_definitions(bench_render_llvmpipe PRIVATE
  COONS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(bench_render_llvmpipe PRIVATE coons_options coons_render coons_io
  ${COONS_OSMESA_LIBRARY})
