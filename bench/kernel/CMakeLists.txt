# The kernel's exact predicates and self-intersection test against CGAL (Epick predicates and
# Polygon_mesh_processing::does_self_intersect), run in the same session. CGAL is linked into
# this program only; the kernel does not use it.
add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE coons_options coons_kernel coons_tessellate
  CGAL::CGAL)
target_compile_definitions(bench_predicates PRIVATE CGAL_HAS_NO_THREADS)
