# coons_module(NAME PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Declares the library coons_<NAME> from every src/*.cpp of the calling folder, with public
# headers in include/coons/<NAME>/. Sources are globbed (CONFIGURE_DEPENDS) so that adding a
# file needs no CMake edit.
function(coons_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    # A module with no sources yet is header-only.
    add_library(coons_${name} INTERFACE)
    add_library(Coons::${name} ALIAS coons_${name})
    target_include_directories(coons_${name} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(coons_${name} INTERFACE ${ARG_PUBLIC_DEPS})
    set_target_properties(coons_${name} PROPERTIES EXPORT_NAME ${name})
    install(TARGETS coons_${name} EXPORT CoonsTargets)
    install(DIRECTORY include/ DESTINATION include)
    return()
  endif()
  add_library(coons_${name} STATIC ${sources})
  add_library(Coons::${name} ALIAS coons_${name})
  target_include_directories(coons_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(coons_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE coons_options ${ARG_PRIVATE_DEPS})
  set_target_properties(coons_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON
    LINKER_LANGUAGE CXX)
  install(TARGETS coons_${name} EXPORT CoonsTargets ARCHIVE DESTINATION lib)
  install(DIRECTORY include/ DESTINATION include)
endfunction()
