# The libFuzzer harness of the deck reader and validator (deck_fuzzer.cpp), a CMake project of
# its own because libFuzzer needs clang while the main build uses GCC. fuzz/run_fuzz.sh
# configures it into build/fuzz/obj. Like the Serial flavour it uses Debian's binary Trilinos.
# pbxshock's sources are compiled again here with ASan + UBSan; only src/ (the readers and
# validators) also gets libFuzzer's coverage instrumentation, so that the search is guided by
# the input code and not by the kernels the readers happen to pull in.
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
file(GLOB PBX_KERNEL_SOURCES CONFIGURE_DEPENDS ${PBX_ROOT}/kernels/*/*.cpp)
file(GLOB PBX_HOST_SOURCES CONFIGURE_DEPENDS ${PBX_ROOT}/src/*/*.cpp)

# As in the top-level CMakeLists.txt: where io/run_plots.cpp finds the plotting scripts.
set_source_files_properties(${PBX_ROOT}/src/io/run_plots.cpp PROPERTIES
  COMPILE_DEFINITIONS "PBX_SCRIPTS_DIR=\"${PBX_ROOT}/scripts\"")

add_library(pbx_fuzz_deps INTERFACE)
target_include_directories(pbx_fuzz_deps INTERFACE ${PBX_ROOT}/kernels ${PBX_ROOT}/src)
target_include_directories(pbx_fuzz_deps SYSTEM INTERFACE ${Tpetra_INCLUDE_DIRS} ${Tpetra_TPL_INCLUDE_DIRS})
target_link_libraries(pbx_fuzz_deps INTERFACE ${Tpetra_LIBRARIES} ${Tpetra_TPL_LIBRARIES} MPI::MPI_CXX HDF5::HDF5)
target_compile_options(pbx_fuzz_deps INTERFACE ${PBX_FUZZ_SANITIZERS})

add_library(pbx_fuzz_kernels OBJECT ${PBX_KERNEL_SOURCES})
target_link_libraries(pbx_fuzz_kernels PRIVATE pbx_fuzz_deps)
add_library(pbx_fuzz_host OBJECT ${PBX_HOST_SOURCES})
target_link_libraries(pbx_fuzz_host PRIVATE pbx_fuzz_deps)
target_compile_options(pbx_fuzz_host PRIVATE -fsanitize=fuzzer-no-link)

add_executable(deck_fuzzer deck_fuzzer.cpp $<TARGET_OBJECTS:pbx_fuzz_kernels> $<TARGET_OBJECTS:pbx_fuzz_host>)
target_link_libraries(deck_fuzzer PRIVATE pbx_fuzz_deps)
target_compile_options(deck_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
