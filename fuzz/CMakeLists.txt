# The libFuzzer harness of the deck reader and validator (deck_fuzzer.cpp), a CMake project of
# its own because libFuzzer needs clang while the main build uses GCC. fuzz/run_fuzz.sh
# configures it into build/fuzz/obj. Like the Serial flavour it uses Debian's binary Trilinos.
# The reader's sources are compiled again here with ASan + UBSan and libFuzzer's coverage
# instrumentation; the kernels and the solver are not part of the harness.
cmake_minimum_required(VERSION 3.20)
project(pbxshock_fuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz harness needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(PBX_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
# Debian's Kokkos::kokkos target names a missing include directory; use the variables (as the
# top-level CMakeLists.txt does for the Serial flavour).
find_package(Tpetra REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Tpetra NO_DEFAULT_PATH)

set(PBX_FUZZ_SANITIZERS -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined)
# Only the reader and validator's own sources are compiled: the deck reader (src/input), the
# parameter readers of every section (src/*/*_parameters.cpp) and the few files they call.
# Compiling all of src/ and kernels/ again took about 12 of CI's 90 minutes (2026-12-21), and
# the harness links 17 of those 71 objects. A new reader file that is not named here fails the
# link with an undefined symbol: add it to this list.
file(GLOB PBX_READER_SOURCES CONFIGURE_DEPENDS ${PBX_ROOT}/src/input/*.cpp ${PBX_ROOT}/src/*/*_parameters.cpp)
list(APPEND PBX_READER_SOURCES
  ${PBX_ROOT}/src/run/run_config.cpp
  ${PBX_ROOT}/src/run/piston_inflow.cpp
  ${PBX_ROOT}/src/geometry/shape_set.cpp
  ${PBX_ROOT}/src/solver/hmx_thermal_table.cpp
  ${PBX_ROOT}/src/solver/maxwell_spectrum.cpp)

add_library(pbx_fuzz_deps INTERFACE)
target_include_directories(pbx_fuzz_deps INTERFACE ${PBX_ROOT}/kernels ${PBX_ROOT}/src)
target_include_directories(pbx_fuzz_deps SYSTEM INTERFACE ${Tpetra_INCLUDE_DIRS} ${Tpetra_TPL_INCLUDE_DIRS})
target_link_libraries(pbx_fuzz_deps INTERFACE ${Tpetra_LIBRARIES} ${Tpetra_TPL_LIBRARIES} MPI::MPI_CXX HDF5::HDF5)
target_compile_options(pbx_fuzz_deps INTERFACE ${PBX_FUZZ_SANITIZERS})

# A static library, so that the link takes only the members the harness needs.
add_library(pbx_fuzz_reader STATIC ${PBX_READER_SOURCES})
target_link_libraries(pbx_fuzz_reader PRIVATE pbx_fuzz_deps)
target_compile_options(pbx_fuzz_reader PRIVATE -fsanitize=fuzzer-no-link)

add_executable(deck_fuzzer deck_fuzzer.cpp)
target_link_libraries(deck_fuzzer PRIVATE pbx_fuzz_reader pbx_fuzz_deps)
target_compile_options(deck_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
