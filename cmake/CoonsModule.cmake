# coons_module(NAME PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Declares the library coons_<NAME> from every src/*.cpp of the calling folder, with public
# headers in include/coons/<NAME>/. Sources are globbed (CONFIGURE_DEPENDS) so that adding a
# file needs no CMake edit.
#
# Installation: each module has its own export set, Coons<NAME>Targets.cmake, which
# CoonsConfig.cmake loads for the components a consumer asks for. A static library's PRIVATE
# dependencies stay in its installed link interface as $<LINK_ONLY:...>: pass header-only
# ones as $<BUILD_INTERFACE:...> so that consumers need not find them, and the libraries they
# link as real targets, which CoonsConfig.cmake finds. coons_options (warning flags) is used
# at build time only; a COONS_SANITIZE build's libraries carry the sanitizer link flag in
# their installed interface, since they cannot be linked without the sanitizer runtimes.
function(coons_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    # A module with no sources yet is header-only.
    add_library(coons_${name} INTERFACE)
    add_library(Coons::${name} ALIAS coons_${name})
    target_include_directories(coons_${name} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(coons_${name} INTERFACE ${ARG_PUBLIC_DEPS})
    target_compile_features(coons_${name} INTERFACE cxx_std_20)
  else()
    add_library(coons_${name} STATIC ${sources})
    add_library(Coons::${name} ALIAS coons_${name})
    target_include_directories(coons_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:include>)
    target_link_libraries(coons_${name} PUBLIC ${ARG_PUBLIC_DEPS}
      PRIVATE $<BUILD_INTERFACE:coons_options> ${ARG_PRIVATE_DEPS})
    # The public headers are C++20: consumers compile with it too.
    target_compile_features(coons_${name} PUBLIC cxx_std_20)
    set_target_properties(coons_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
      LINKER_LANGUAGE CXX)
    if(COONS_SANITIZE)
      target_link_options(coons_${name} INTERFACE
        $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
    endif()
  endif()
  set_target_properties(coons_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS coons_${name} EXPORT Coons${name}Targets ARCHIVE DESTINATION lib)
  install(EXPORT Coons${name}Targets NAMESPACE Coons:: FILE Coons${name}Targets.cmake
    DESTINATION lib/cmake/Coons)
  install(DIRECTORY include/ DESTINATION include)
endfunction()
