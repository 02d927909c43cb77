# Surface tessellation against OpenCASCADE's BRepMesh_IncrementalMesh on the same patches sewn
# into a shell. OCCT is linked into this program only.
find_package(OpenCASCADE REQUIRED CONFIG
  COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
  HINTS /usr/lib/x86_64-linux-gnu/cmake/opencascade)
add_executable(bench_tessellate bench_tessellate.cpp)
target_include_directories(bench_tessellate SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(bench_tessellate PRIVATE coons_options coons_tessellate coons_io
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKTopAlgo TKMesh)
target_compile_definitions(bench_tessellate PRIVATE
  COONS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Delaunay triangulation against CGAL's Delaunay_triangulation_2 (spatial sort, Epick).
add_executable(bench_delaunay bench_delaunay.cpp)
target_link_libraries(bench_delaunay PRIVATE coons_options coons_tessellate CGAL::CGAL)
target_compile_definitions(bench_delaunay PRIVATE CGAL_HAS_NO_THREADS)
