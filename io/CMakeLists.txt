# text(): FreeType, HarfBuzz and fontconfig (io/src/text's .cpp files only). GLOBAL: coons_io's
# link interface names them in the folders that link it.
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET GLOBAL freetype2)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET GLOBAL harfbuzz)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET GLOBAL fontconfig)
coons_module(io PUBLIC_DEPS coons_csg coons_kernel
  PRIVATE_DEPS PNG::PNG PkgConfig::LIB3MF TBB::tbb
  PkgConfig::FREETYPE PkgConfig::HARFBUZZ PkgConfig::FONTCONFIG)
# asset.generator of glTF export names the version.
target_compile_definitions(coons_io PRIVATE COONS_VERSION="${PROJECT_VERSION}")
