# A consumer of Coons::render alone (tests/consumer): configured with CGAL, nlohmann_json and
# PNG disabled, it proves that the render component needs none of them.
cmake_minimum_required(VERSION 3.20)
project(CoonsRenderOnly LANGUAGES CXX)

find_package(Coons REQUIRED COMPONENTS render)

# Only render and what it depends on are loaded, and nothing of CGAL's reaches the link.
foreach(t csg io tessellate)
  if(TARGET Coons::${t})
    message(FATAL_ERROR "find_package(Coons COMPONENTS render) loaded Coons::${t}")
  endif()
endforeach()
foreach(t CGAL::CGAL PkgConfig::GMP PkgConfig::MPFR nlohmann_json::nlohmann_json)
  if(TARGET ${t})
    message(FATAL_ERROR "find_package(Coons COMPONENTS render) brought in ${t}")
  endif()
endforeach()
foreach(t Coons::render Coons::kernel)
  get_target_property(libs ${t} INTERFACE_LINK_LIBRARIES)
  if(libs MATCHES "CGAL|gmp|GMP|mpfr|MPFR")
    message(FATAL_ERROR "${t} links ${libs}")
  endif()
endforeach()

add_executable(render_only main.cpp)
target_link_libraries(render_only PRIVATE Coons::render)
