# CGAL (exact booleans) stays inside csg/src.
coons_module(csg PUBLIC_DEPS coons_tessellate coons_kernel PRIVATE_DEPS CGAL::CGAL TBB::tbb)
