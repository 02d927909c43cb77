# OpenSubdiv (Far refinement, Bfr limit surfaces) stays inside surfaces/src. Debian's
# OpenSubdivConfig.cmake names static libraries that libosd-dev does not ship, so find_package
# fails; the headers and the CPU library are found directly, and the library is linked by its
# path, so the installed link interface needs no OpenSubdiv package either.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
coons_module(surfaces PUBLIC_DEPS coons_curves coons_kernel
  PRIVATE_DEPS ${OPENSUBDIV_CPU_LIBRARY})
target_include_directories(coons_surfaces PRIVATE ${OPENSUBDIV_INCLUDE_DIR})
