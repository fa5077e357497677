# pbxshock build. Two flavours, chosen at configure time with PBX_BACKEND:
#   OpenMP (default): the OpenMP+Serial Trilinos built by scripts/setup_deps.sh (PBX_TRILINOS_PREFIX)
#   Serial:           Debian's binary Trilinos packages (Serial-only Kokkos)
cmake_minimum_required(VERSION 3.20)
project(pbxshock VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_DEBUG "-O0 -g -DPBX_DEBUG")

set(PBX_BACKEND "OpenMP" CACHE STRING "Kokkos execution space flavour: OpenMP or Serial")
set_property(CACHE PBX_BACKEND PROPERTY STRINGS OpenMP Serial)
set(PBX_TRILINOS_PREFIX "/opt/pbxshock-deps/trilinos-openmp" CACHE PATH "Prefix of the OpenMP Trilinos build")
# AVX2 (every x86-64 server CPU since 2015; AMD EPYC since Zen 1) is worth ~15 % on the RK3
# step (perf/RESULTS.md). Used only when the build machine has it; override with
# -DPBX_ARCH_FLAGS= (empty) for a portable binary. -ffp-contract=off keeps results bit for bit
# independent of the rank count: with FMA contraction, vectorised loop bodies and their scalar
# remainders round differently, and where a remainder falls depends on patches per rank.
if(NOT DEFINED PBX_ARCH_FLAGS)
  set(_arch "")
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo _cpuinfo)
    if(_cpuinfo MATCHES " avx2" AND _cpuinfo MATCHES " fma" AND _cpuinfo MATCHES " bmi2")
      set(_arch "-march=x86-64-v3 -ffp-contract=off")
    endif()
  endif()
  set(PBX_ARCH_FLAGS "${_arch}" CACHE STRING "Target-architecture flags for pbxshock's own code")
endif()
option(PBX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PBX_BUILD_PERF "Build the Google Benchmark suite" ON)
option(PBX_SANITIZE "Instrument pbxshock, its tests and tools with ASan + UBSan (the sanitize flavour)" OFF)
if(PBX_SANITIZE)
  # Every target of this project (the library copies, executables, tests, tools) is
  # instrumented; third-party libraries are not, so reports point into pbxshock. -O1 keeps ASan
  # fast enough for the whole suite while leaving stack traces readable; it comes after the
  # build type's -O3, so it wins. A UBSan report aborts (no recover), so it fails its test.
  add_compile_options(-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "pbxshock needs a parallel (MPI) HDF5: install libhdf5-openmpi-dev")
endif()

# Trilinos: point CMake at exactly one stack, so that the other's KokkosCore_config.h can
# never enter the compile line and silently switch the execution space.
add_library(pbx_trilinos INTERFACE)
if(PBX_BACKEND STREQUAL "OpenMP")
  find_package(Kokkos REQUIRED PATHS "${PBX_TRILINOS_PREFIX}" NO_DEFAULT_PATH)
  find_package(Tpetra REQUIRED PATHS "${PBX_TRILINOS_PREFIX}" NO_DEFAULT_PATH)
  set(PBX_KOKKOS_CONFIG "${PBX_TRILINOS_PREFIX}/include/KokkosCore_config.h")
  target_link_libraries(pbx_trilinos INTERFACE Kokkos::kokkos ${Tpetra_LIBRARIES})
elseif(PBX_BACKEND STREQUAL "Serial")
  # Debian's Kokkos::kokkos target names a missing include directory; use the variables.
  find_package(Tpetra REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Tpetra NO_DEFAULT_PATH)
  set(PBX_KOKKOS_CONFIG "/usr/include/trilinos/KokkosCore_config.h")
  target_include_directories(pbx_trilinos SYSTEM INTERFACE ${Tpetra_INCLUDE_DIRS} ${Tpetra_TPL_INCLUDE_DIRS})
  target_link_libraries(pbx_trilinos INTERFACE ${Tpetra_LIBRARIES} ${Tpetra_TPL_LIBRARIES})
else()
  message(FATAL_ERROR "PBX_BACKEND must be OpenMP or Serial, not '${PBX_BACKEND}'")
endif()
file(READ "${PBX_KOKKOS_CONFIG}" _kokkos_config)
if(PBX_BACKEND STREQUAL "OpenMP" AND NOT _kokkos_config MATCHES "#define KOKKOS_ENABLE_OPENMP")
  message(FATAL_ERROR "${PBX_KOKKOS_CONFIG} has no OpenMP backend: run scripts/setup_deps.sh")
endif()
message(STATUS "pbxshock: ${PBX_BACKEND} flavour, Kokkos config ${PBX_KOKKOS_CONFIG}, arch flags '${PBX_ARCH_FLAGS}'")

# The library is built from one source list; pbx_add_library makes a copy per execution space.
file(GLOB PBX_KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/kernels/*/*.cpp)
file(GLOB PBX_HOST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
# The units that include Tpetra (src/tpetra/) are host code that does not depend on the
# execution space: one library of their own, compiled once and linked into every copy of the
# library, since Tpetra's headers are slow to compile.
file(GLOB PBX_TPETRA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tpetra/*.cpp)
list(FILTER PBX_HOST_SOURCES EXCLUDE REGEX "/src/tpetra/")
add_library(pbx_tpetra STATIC ${PBX_TPETRA_SOURCES})
target_include_directories(pbx_tpetra PUBLIC ${PROJECT_SOURCE_DIR}/kernels ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pbx_tpetra PUBLIC pbx_trilinos MPI::MPI_CXX)
target_compile_options(pbx_tpetra PRIVATE -Wall -Wextra -Wno-unused-parameter)

# Where the executable finds the plotting scripts it runs for Output/plots (io/run_plots.cpp).
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/io/run_plots.cpp PROPERTIES
  COMPILE_DEFINITIONS "PBX_SCRIPTS_DIR=\"${PROJECT_SOURCE_DIR}/scripts\"")

function(pbx_add_library name)
  add_library(${name} STATIC ${PBX_KERNEL_SOURCES} ${PBX_HOST_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/kernels ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC pbx_tpetra pbx_trilinos MPI::MPI_CXX HDF5::HDF5)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  # FP operations never trap here (no FP exceptions are enabled), so the compiler may evaluate
  # both arms of a select: without it GCC keeps ENO3's stencil choice as branches and the
  # flux kernel's face loop stays scalar (perf/RESULTS.md). Results are unchanged (IEEE
  # arithmetic as before; unlike -ffast-math nothing is reordered).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PUBLIC -fno-trapping-math)
  endif()
  if(PBX_ARCH_FLAGS)
    separate_arguments(_flags UNIX_COMMAND "${PBX_ARCH_FLAGS}")
    target_compile_options(${name} PUBLIC ${_flags})
  endif()
endfunction()

pbx_add_library(pbxshock_lib)
# `pbxshock --version` names the built commit: the header is regenerated at every build.
set(PBX_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(pbx_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${PBX_GENERATED_DIR}/pbx_version.hpp
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/pbx_version.cmake
  BYPRODUCTS ${PBX_GENERATED_DIR}/pbx_version.hpp)
add_executable(pbxshock drivers/pbxshock.cpp)
target_link_libraries(pbxshock PRIVATE pbxshock_lib)
add_dependencies(pbxshock pbx_version_header)
target_include_directories(pbxshock PRIVATE ${PBX_GENERATED_DIR})

if(PBX_BACKEND STREQUAL "OpenMP")
  # A Serial-space twin of the OpenMP build, so one build can check OpenMP == Serial.
  pbx_add_library(pbxshock_lib_serial_space)
  target_compile_definitions(pbxshock_lib_serial_space PUBLIC PBX_FORCE_SERIAL)
  add_executable(pbxshock_serial_space drivers/pbxshock.cpp)
  target_link_libraries(pbxshock_serial_space PRIVATE pbxshock_lib_serial_space)
  add_dependencies(pbxshock_serial_space pbx_version_header)
  target_include_directories(pbxshock_serial_space PRIVATE ${PBX_GENERATED_DIR})
endif()

if(PBX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(unit_tests)
endif()
if(PBX_BUILD_PERF)
  add_subdirectory(perf)
endif()

if(PBX_SANITIZE)
  # Built-in sanitizer options (sanitize/sanitizer_defaults.cpp) go into every executable, so
  # that ctest, gtest's test discovery at build time and a hand-run binary all use the same
  # options and the LeakSanitizer suppressions for third-party libraries (sanitize/lsan.supp).
  add_library(pbx_sanitizer_defaults OBJECT sanitize/sanitizer_defaults.cpp)
  target_compile_definitions(pbx_sanitizer_defaults PRIVATE PBX_LSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/sanitize/lsan.supp")
  set(_dirs .)
  if(PBX_BUILD_TESTS)
    list(APPEND _dirs unit_tests)
  endif()
  if(PBX_BUILD_PERF)
    list(APPEND _dirs perf)
  endif()
  foreach(_dir IN LISTS _dirs)
    get_property(_targets DIRECTORY ${_dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(_t IN LISTS _targets)
      get_target_property(_type ${_t} TYPE)
      if(_type STREQUAL "EXECUTABLE")
        target_link_libraries(${_t} PRIVATE pbx_sanitizer_defaults)
      endif()
    endforeach()
  endforeach()
endif()
