# Subdivision refinement against CGAL's Subdivision_method_3 and OpenMesh's uniform subdividers
# in the same session, and the limit tessellation's triangles, time and measured deviation at
# chordal tolerances. CGAL and OpenMesh are linked into this program only.
find_package(OpenMesh REQUIRED CONFIG)
get_filename_component(COONS_SHARED_DIR_SUBDIV ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
add_executable(bench_subdivision bench_subdivision.cpp)
target_link_libraries(bench_subdivision PRIVATE coons_options coons_surfaces CGAL::CGAL
  OpenMeshCore OpenMeshTools)
target_compile_definitions(bench_subdivision PRIVATE CGAL_HAS_NO_THREADS
  COONS_SHARED_DIR="${COONS_SHARED_DIR_SUBDIV}")
