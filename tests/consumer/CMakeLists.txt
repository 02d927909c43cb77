# The package from the outside: install this build into a scratch prefix, then configure,
# build and run two consumer projects against it with find_package(Coons), as a user's
# project would (run_consumers.cmake). Labelled "consumer":
#   ctest --test-dir build -L consumer --output-on-failure
add_test(NAME consumer.InstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DCOONS_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCOONS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DBUILD_TYPE=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumers.cmake)
set_tests_properties(consumer.InstalledPackage PROPERTIES LABELS consumer TIMEOUT 900)
