# The GoogleTest suite. One binary; the session main owns MPI and Kokkos.
find_package(GTest REQUIRED)
file(GLOB PBX_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(pbxshock_tests ${PBX_TEST_SOURCES})
target_link_libraries(pbxshock_tests PRIVATE pbxshock_lib GTest::gtest)
target_compile_definitions(pbxshock_tests PRIVATE
  PBX_EXECUTABLE="$<TARGET_FILE:pbxshock>"
  PBX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PBX_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
set(PBX_TEST_ENV "OMP_NUM_THREADS=2;OMP_PROC_BIND=spread;OMP_PLACES=threads")
include(GoogleTest)
gtest_discover_tests(pbxshock_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "${PBX_TEST_ENV}"
  DISCOVERY_TIMEOUT 60)
