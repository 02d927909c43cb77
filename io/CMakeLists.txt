# nlohmann_json is header-only: a build-time dependency, not part of the installed interface.
coons_module(io PUBLIC_DEPS coons_csg coons_kernel
  PRIVATE_DEPS PNG::PNG $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
