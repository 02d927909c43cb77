coons_module(io PUBLIC_DEPS coons_csg coons_kernel PRIVATE_DEPS PNG::PNG TBB::tbb)
