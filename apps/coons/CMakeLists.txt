file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(coons ${app_sources})
target_link_libraries(coons PRIVATE coons_options coons_io coons_render coons_csg coons_kernel CLI11::CLI11)
install(TARGETS coons RUNTIME DESTINATION bin)
