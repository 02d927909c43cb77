# The API example as a project of its own, built against an installed Coons as a user's
# project would be:
#   cmake --install build --prefix /opt/coons
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/opt/coons
#   cmake --build build-example && build-example/api_example part.obj
# (The main build compiles the same source in-tree as coons_api_example.)
cmake_minimum_required(VERSION 3.20)
project(CoonsApiExample LANGUAGES CXX)

find_package(Coons REQUIRED)  # all components; COMPONENTS csg io would do here

add_executable(api_example api_example.cpp)
target_link_libraries(api_example PRIVATE Coons::csg Coons::io)
