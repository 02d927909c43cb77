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
# teapot() (io/src/scad/curve_scene_modules.cpp): the patches of surfaces/data/teapot.bpt,
# compiled in as a string so that scenes need no data file at run time.
set(COONS_TEAPOT_FILE ${PROJECT_SOURCE_DIR}/surfaces/data/teapot.bpt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${COONS_TEAPOT_FILE})
file(READ ${COONS_TEAPOT_FILE} COONS_TEAPOT_BPT)
configure_file(src/scad/teapot_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp @ONLY)
target_sources(coons_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp)
target_include_directories(coons_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/scad)
