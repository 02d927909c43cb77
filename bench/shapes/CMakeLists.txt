# 2D operations (booleans, offset, minkowski, projection) timed through the scene reader and
# csg::EvaluateShape; compare_openscad.py sets them beside OpenSCAD 2021.01 in one session.
add_executable(bench_shapes bench_shapes.cpp)
target_link_libraries(bench_shapes PRIVATE coons_options coons_csg coons_io)
