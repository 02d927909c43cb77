# CGAL (exact booleans) stays inside csg/src. Its headers are a build-time dependency only;
# what the compiled code links (GMP, MPFR, TBB) is in the installed link interface, as is
# Clipper (libpolyclipping), the 2D booleans' engine.
coons_module(csg PUBLIC_DEPS coons_tessellate coons_kernel
  PRIVATE_DEPS $<BUILD_INTERFACE:CGAL::CGAL> PkgConfig::MPFR PkgConfig::GMP TBB::tbb
  PkgConfig::POLYCLIPPING)
# One thread at a time uses the exact engine (boolean_engine.h): without CGAL's thread support
# its lazy exact numbers skip a std::call_once (a futex system call in glibc) per exact
# evaluation, which was a quarter of the coplanar-heavy booleans' time. Same definition in
# every target that compiles CGAL (the csg tests), so that CGAL's inline code agrees across them.
target_compile_definitions(coons_csg PRIVATE CGAL_HAS_NO_THREADS)
