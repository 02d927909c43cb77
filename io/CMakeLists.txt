coons_module(io PUBLIC_DEPS coons_csg coons_kernel PRIVATE_DEPS PNG::PNG PkgConfig::LIB3MF PkgConfig::LIBXML2
                 PkgConfig::POLYCLIPPING TBB::tbb)
# asset.generator of glTF export names the version.
target_compile_definitions(coons_io PRIVATE COONS_VERSION="${PROJECT_VERSION}")
