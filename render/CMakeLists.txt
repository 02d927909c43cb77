# The renderer depends on the kernel only.
coons_module(render PUBLIC_DEPS coons_kernel PRIVATE_DEPS TBB::tbb)
