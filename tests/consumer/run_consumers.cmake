# cmake -P run_consumers.cmake with COONS_BUILD_DIR, COONS_SOURCE_DIR, WORK_DIR, GENERATOR,
# CXX_COMPILER, CXX_LAUNCHER (may be empty), BUILD_TYPE. Fails (FATAL_ERROR) at the first
# step that does not do what a user would expect.
#  1. cmake --install <build> --prefix <work>/prefix
#  2. examples/cpp (find_package(Coons REQUIRED), Coons::csg + Coons::io): configure, build,
#     run; it must exit 0, write its OBJ and print the analytic volume of the drilled block.
#  3. tests/consumer/render_only (find_package(Coons REQUIRED COMPONENTS render)) configured
#     with CGAL, nlohmann_json and PNG disabled: configure, build, run; its pixels must be
#     right (it checks them itself and exits 0).
cmake_minimum_required(VERSION 3.20)
foreach(v COONS_BUILD_DIR COONS_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "run_consumers.cmake: ${v} is not set")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run("install" ${CMAKE_COMMAND} --install "${COONS_BUILD_DIR}" --prefix "${prefix}"
  --config "${BUILD_TYPE}")

set(common -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=${BUILD_TYPE} "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
if(CXX_LAUNCHER)
  list(APPEND common "-DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER}")
endif()

# --- 2. The API example.
set(api "${WORK_DIR}/api_example")
run("configure examples/cpp" ${CMAKE_COMMAND} -S "${COONS_SOURCE_DIR}/examples/cpp" -B "${api}"
  ${common})
run("build examples/cpp" ${CMAKE_COMMAND} --build "${api}" --config "${BUILD_TYPE}")
find_program(api_exe api_example PATHS "${api}" "${api}/${BUILD_TYPE}" NO_DEFAULT_PATH REQUIRED)
set(obj "${WORK_DIR}/drilled_block.obj")
run("run api_example" "${api_exe}" "${obj}")
message(STATUS "api_example: ${run_output}")
# A 20^3 cube less a 64-gon prism of circumradius 5 and length 20 (the part of the cylinder
# inside the cube): 8000 - 20 * (64 / 2) * 5^2 * sin(2 pi / 64) = 6431.725754727...
if(NOT run_output MATCHES "volume 6431\\.72575[45]")
  message(FATAL_ERROR "api_example printed a wrong volume (expected 6431.725755): ${run_output}")
endif()
if(NOT EXISTS "${obj}")
  message(FATAL_ERROR "api_example did not write ${obj}")
endif()
file(STRINGS "${obj}" vertices REGEX "^v ")
file(STRINGS "${obj}" faces REGEX "^f ")
list(LENGTH vertices nv)
list(LENGTH faces nf)
# Euler: a closed genus-1 triangle mesh has V - E + F = 0 with E = 3F/2, so F = 2V.
math(EXPR twice_nv "2 * ${nv}")
if(nv EQUAL 0 OR NOT nf EQUAL twice_nv)
  message(FATAL_ERROR "${obj}: ${nv} vertices, ${nf} faces (a closed genus-1 mesh has 2V faces)")
endif()

# --- 3. A consumer of Coons::render alone, with CGAL and the io dependencies disabled.
set(rnd "${WORK_DIR}/render_only")
run("configure render_only" ${CMAKE_COMMAND} -S "${COONS_SOURCE_DIR}/tests/consumer/render_only"
  -B "${rnd}" ${common} -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON)
run("build render_only" ${CMAKE_COMMAND} --build "${rnd}" --config "${BUILD_TYPE}")
find_program(rnd_exe render_only PATHS "${rnd}" "${rnd}/${BUILD_TYPE}" NO_DEFAULT_PATH REQUIRED)
run("run render_only" "${rnd_exe}")
message(STATUS "render_only: ${run_output}")
