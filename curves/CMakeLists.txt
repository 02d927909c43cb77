coons_module(curves PUBLIC_DEPS coons_kernel)
