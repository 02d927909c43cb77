# CGAL is used privately (self-intersection test) and never appears in a public header.
coons_module(kernel PUBLIC_DEPS glm::glm PRIVATE_DEPS CGAL::CGAL)
