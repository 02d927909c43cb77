# OpenCASCADE cross-checks of the curves and surfaces libraries (COONS_CROSSCHECK, on in
# `make test`). OCCT is linked here only; the libraries never depend on it.
if(COONS_CROSSCHECK)
  find_package(OpenCASCADE REQUIRED CONFIG
    COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
    HINTS /usr/lib/x86_64-linux-gnu/cmake/opencascade)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(coons_crosscheck_tests ${sources})
  target_include_directories(coons_crosscheck_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_include_directories(coons_crosscheck_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(coons_crosscheck_tests PRIVATE coons_options coons_curves coons_surfaces
    TKernel TKMath TKG3d TKGeomBase TKGeomAlgo GTest::gtest GTest::gtest_main)
  gtest_discover_tests(coons_crosscheck_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS crosscheck)
endif()
