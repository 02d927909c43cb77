# Small C++ programs using the public API, compiled in-tree (so the README stays true).
# examples/cpp is also a standalone project against the installed package
# (tests/consumer builds it that way).
add_executable(coons_api_example cpp/api_example.cpp)
target_link_libraries(coons_api_example PRIVATE coons_options coons_csg coons_io)
