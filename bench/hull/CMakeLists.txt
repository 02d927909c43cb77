# Convex hulls of 1M points against Debian's qhull (libqhull_r) and CGAL's convex_hull_3, run
# in the same session. qhull and CGAL are linked into this program only.
find_library(QHULL_R_LIBRARY qhull_r)
find_path(QHULL_R_INCLUDE libqhull_r/libqhull_r.h)
if(QHULL_R_LIBRARY AND QHULL_R_INCLUDE)
  add_executable(bench_hull bench_hull.cpp)
  target_include_directories(bench_hull PRIVATE ${QHULL_R_INCLUDE})
  target_link_libraries(bench_hull PRIVATE coons_options coons_kernel CGAL::CGAL ${QHULL_R_LIBRARY})
  target_compile_definitions(bench_hull PRIVATE CGAL_HAS_NO_THREADS)
else()
  message(STATUS "bench_hull: libqhull_r not found (apt-get install libqhull-dev), not built")
endif()
