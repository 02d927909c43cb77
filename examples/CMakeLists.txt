# Small C++ programs using the public API (kept compiling, so the README stays true).
add_executable(coons_api_example cpp/api_example.cpp)
target_link_libraries(coons_api_example PRIVATE coons_options coons_csg coons_io)
