# CGAL is used privately (self-intersection test) and never appears in a public header.
coons_module(kernel PUBLIC_DEPS glm::glm PRIVATE_DEPS CGAL::CGAL)
# As in csg/CMakeLists.txt: CGAL's inline code must be compiled alike in every target.
target_compile_definitions(coons_kernel PRIVATE CGAL_HAS_NO_THREADS)
