# The GoogleTest suite. One binary; the session main owns MPI and Kokkos.
find_package(GTest REQUIRED)
file(GLOB PBX_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(pbxshock_tests ${PBX_TEST_SOURCES})
target_link_libraries(pbxshock_tests PRIVATE pbxshock_lib GTest::gtest)
target_compile_definitions(pbxshock_tests PRIVATE
  PBX_EXECUTABLE="$<TARGET_FILE:pbxshock>"
  PBX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PBX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  # Everything a test writes goes under here (test_paths.hpp), never into the source tree.
  PBX_TEST_OUTPUT_ROOT="${CMAKE_CURRENT_BINARY_DIR}/test_output")
set(PBX_TEST_ENV "OMP_NUM_THREADS=2;OMP_PROC_BIND=spread;OMP_PLACES=threads")
include(GoogleTest)
gtest_discover_tests(pbxshock_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "${PBX_TEST_ENV}" FIXTURES_REQUIRED pbx_source_tree
  DISCOVERY_TIMEOUT 60)
# The check that a ctest run leaves the source tree as it found it, run after every test.
include(${CMAKE_CURRENT_SOURCE_DIR}/source_tree_check.cmake)

# --- Whole-run cross-checks through the executables (ctest fixtures) ---------------------
add_executable(pbx_compare_patch_files compare_patch_files.cpp)
target_link_libraries(pbx_compare_patch_files PRIVATE HDF5::HDF5 MPI::MPI_C)
find_program(PBX_MPIEXEC NAMES mpirun mpiexec REQUIRED)
set(PBX_MPI_FLAGS --allow-run-as-root --oversubscribe -np 2)
# Three runs of one deck compared bit for bit: the default flavour's executable on 1 rank (2
# OpenMP threads in the OpenMP flavour), the same on 2 ranks, and the Serial-space twin. Two
# ranks hold different patches but compute every cell from the same ghost values; the kernels
# are pointwise and the only reductions are a max and integer counts, so OpenMP must match
# Serial bit for bit, a stronger check than "to round-off". Tests cross.<tag>run_reference,
# cross.<tag>mpi2_equals_one_rank, cross.<tag>openmp2_equals_serial.
function(pbx_add_cross_checks tag deck checkpoint)
  foreach(variant reference serial_space mpi2)
    set(OUTDIR ${CMAKE_CURRENT_BINARY_DIR}/cross_${tag}${variant})
    configure_file(${deck} ${CMAKE_CURRENT_BINARY_DIR}/cross_${tag}${variant}.xml @ONLY)
  endforeach()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/cross_${tag})
  add_test(NAME cross.${tag}run_reference COMMAND pbxshock ${dir}reference.xml)
  set_tests_properties(cross.${tag}run_reference PROPERTIES FIXTURES_SETUP cross_${tag}reference ENVIRONMENT "${PBX_TEST_ENV}")
  add_test(NAME cross.${tag}run_mpi2 COMMAND ${PBX_MPIEXEC} ${PBX_MPI_FLAGS} $<TARGET_FILE:pbxshock> ${dir}mpi2.xml)
  set_tests_properties(cross.${tag}run_mpi2 PROPERTIES FIXTURES_SETUP cross_${tag}mpi2 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false"
                       PROCESSORS 2)
  add_test(NAME cross.${tag}mpi2_equals_one_rank COMMAND pbx_compare_patch_files
           ${dir}reference/${checkpoint} ${dir}mpi2/${checkpoint} 0)
  set_tests_properties(cross.${tag}mpi2_equals_one_rank PROPERTIES FIXTURES_REQUIRED "cross_${tag}reference;cross_${tag}mpi2")
  if(TARGET pbxshock_serial_space)
    add_test(NAME cross.${tag}run_serial_space COMMAND pbxshock_serial_space ${dir}serial_space.xml)
    set_tests_properties(cross.${tag}run_serial_space PROPERTIES FIXTURES_SETUP cross_${tag}serial_space)
    add_test(NAME cross.${tag}openmp2_equals_serial COMMAND pbx_compare_patch_files
             ${dir}reference/${checkpoint} ${dir}serial_space/${checkpoint} 0)
    set_tests_properties(cross.${tag}openmp2_equals_serial PROPERTIES FIXTURES_REQUIRED "cross_${tag}reference;cross_${tag}serial_space")
  endif()
endfunction()
# An ideal gas with every boundary kind, and a solid, reacting HMX deck (stress, melt,
# conduction, chemistry, a reflecting wall that flips shear stresses).
pbx_add_cross_checks("" decks/compare_2d.xml.in checkpoint_000060.h5)
pbx_add_cross_checks(hmx_ decks/compare_hmx_2d.xml.in checkpoint_000040.h5)
# The same gas on 3 levels, regridded every 4 steps (patches refine, coarsen and move between ranks).
pbx_add_cross_checks(refined_ decks/compare_refined_2d.xml.in checkpoint_000060.h5)
# Reacting HMX on 2 levels: on 2 ranks the patches are partitioned by their measured cost.
pbx_add_cross_checks(reacting_refined_ decks/compare_reacting_refined_2d.xml.in checkpoint_000008.h5)
# The 1-rank run's checkpoint of step 20 (a regrid step) restarted on 2 ranks: its tree is read
# from the file, partitioned over 2 ranks, and the run ends bit for bit at the 1-rank end.
add_test(NAME cross.refined_restart_on_2_ranks COMMAND ${PBX_MPIEXEC} ${PBX_MPI_FLAGS} $<TARGET_FILE:pbxshock>
         ${CMAKE_CURRENT_BINARY_DIR}/cross_refined_mpi2.xml
         -s Output/restart_from=${CMAKE_CURRENT_BINARY_DIR}/cross_refined_reference/checkpoint_000020.h5
         -s Output/directory=${CMAKE_CURRENT_BINARY_DIR}/cross_refined_restart2)
set_tests_properties(cross.refined_restart_on_2_ranks PROPERTIES FIXTURES_REQUIRED cross_refined_reference
                     FIXTURES_SETUP cross_refined_restart2 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" PROCESSORS 2)
add_test(NAME cross.refined_restart_on_2_ranks_equals_one_rank COMMAND pbx_compare_patch_files
         ${CMAKE_CURRENT_BINARY_DIR}/cross_refined_reference/checkpoint_000060.h5
         ${CMAKE_CURRENT_BINARY_DIR}/cross_refined_restart2/checkpoint_000060.h5 0)
set_tests_properties(cross.refined_restart_on_2_ranks_equals_one_rank PROPERTIES
                     FIXTURES_REQUIRED "cross_refined_reference;cross_refined_restart2")
# HMX, Estane and void on one mesh: the ghost-fluid path (every pack and levelset compared).
pbx_add_cross_checks(three_phase_ decks/compare_three_phase_2d.xml.in checkpoint_000040.h5)
# The same three phases on 2 levels, regridded every 4 steps (the ghost-fluid method on a
# refined mesh: every material's pack, the levelsets and the bond state regridded and moved),
# and its checkpoint of step 20 restarted on 2 ranks.
pbx_add_cross_checks(three_phase_refined_ decks/compare_three_phase_refined_2d.xml.in checkpoint_000040.h5)
add_test(NAME cross.three_phase_refined_restart_on_2_ranks COMMAND ${PBX_MPIEXEC} ${PBX_MPI_FLAGS} $<TARGET_FILE:pbxshock>
         ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_mpi2.xml
         -s Output/restart_from=${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_reference/checkpoint_000020.h5
         -s Output/directory=${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_restart2)
set_tests_properties(cross.three_phase_refined_restart_on_2_ranks PROPERTIES
                     FIXTURES_REQUIRED cross_three_phase_refined_reference FIXTURES_SETUP cross_three_phase_refined_restart2
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" PROCESSORS 2)
add_test(NAME cross.three_phase_refined_restart_on_2_ranks_equals_one_rank COMMAND pbx_compare_patch_files
         ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_reference/checkpoint_000040.h5
         ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_restart2/checkpoint_000040.h5 0)
set_tests_properties(cross.three_phase_refined_restart_on_2_ranks_equals_one_rank PROPERTIES
                     FIXTURES_REQUIRED "cross_three_phase_refined_reference;cross_three_phase_refined_restart2")
# The end-of-run plots of a three-phase run (Output/plots runs this script): two dumps times
# three maps (interfaces drawn) and the history plot, each a PNG that exists and is not empty.
add_test(NAME plots.three_phase_run COMMAND bash -c
  "out=$(/usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_reference --maps pressure,speed,schlieren) || exit 1; echo \"$out\"; n=0; for f in $out; do [ -s \"$f\" ] && n=$((n+1)); done; [ $n -eq 7 ]")
set_tests_properties(plots.three_phase_run PROPERTIES FIXTURES_REQUIRED cross_three_phase_reference TIMEOUT 120
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# The three-phase deck refined everywhere to level 1 (a static box over the whole domain)
# against the same deck uniform at level 1's spacing: every field bit for bit after 40 steps
# (scripts/compare_fields.py, both resampled onto the finest grid). It carries what the
# gas-only RefinedGhostFluid.RefinedEverywhereGivesTheUniformFineRunBitForBit does not:
# strength, Maxwell stresses, Tarver, bond state and void on a refined mesh. About 5 s; not
# under ASan (CI time; the cross.three_phase_refined_* runs take the same paths there).
if(NOT PBX_SANITIZE)
  set(PBX_TP_DECK ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_reference.xml)
  set(PBX_TP_OUT ${CMAKE_CURRENT_BINARY_DIR}/test_output/three_phase_everywhere)
  add_test(NAME cross.three_phase_refined_everywhere_equals_uniform COMMAND bash -c
    "$<TARGET_FILE:pbxshock> ${PBX_TP_DECK} -s Mesh/cells_x=128 -s Mesh/cells_y=96 -s Output/directory=${PBX_TP_OUT}_uniform && \
     $<TARGET_FILE:pbxshock> ${PBX_TP_DECK} -s Mesh/max_level=1 -s Refinement/box_x_min=0 -s Refinement/box_x_max=64e-6 \
       -s Refinement/box_y_min=0 -s Refinement/box_y_max=48e-6 -s Output/directory=${PBX_TP_OUT}_refined && \
     /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/compare_fields.py ${PBX_TP_OUT}_uniform/fields_000001.h5 ${PBX_TP_OUT}_refined/fields_000001.h5")
  set_tests_properties(cross.three_phase_refined_everywhere_equals_uniform PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${PBX_TEST_ENV};PYTHONDONTWRITEBYTECODE=1")
endif()
# scripts/pbx_fields.py's resampling of refined dumps onto the finest grid, cell by cell
# against the patches it read (scripts/check_pbx_fields.py): a single gas on levels 1 and 2,
# and three phases (per-material fields, NaN outside their material) on levels 0 and 1.
add_test(NAME scripts.pbx_fields_resamples_refined_dumps COMMAND /usr/bin/python3
         ${PROJECT_SOURCE_DIR}/scripts/check_pbx_fields.py
         ${CMAKE_CURRENT_BINARY_DIR}/cross_refined_reference/fields_000001.h5
         ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_reference/fields_000001.h5)
set_tests_properties(scripts.pbx_fields_resamples_refined_dumps PROPERTIES
                     FIXTURES_REQUIRED "cross_refined_reference;cross_three_phase_refined_reference"
                     TIMEOUT 120 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
# A bad deck on 2 ranks: exit code 2, the message once, no hang.
string(REPLACE ";" " " PBX_MPI_FLAGS_TEXT "${PBX_MPI_FLAGS}")
add_test(NAME mpi2.bad_deck_exits_2 COMMAND bash -c
  "out=$(${PBX_MPIEXEC} ${PBX_MPI_FLAGS_TEXT} $<TARGET_FILE:pbxshock> ${CMAKE_CURRENT_SOURCE_DIR}/decks/bad_cfl.xml 2>&1); code=$?; echo \"$out\"; [ $code -eq 2 ] && [ $(echo \"$out\" | grep -c 'Time/cfl: 2 is out of range') -eq 1 ]")
set_tests_properties(mpi2.bad_deck_exits_2 PROPERTIES TIMEOUT 60 ENVIRONMENT "OMP_NUM_THREADS=1" PROCESSORS 2)
add_test(NAME mpi2.too_few_patches_exits_2 COMMAND bash -c
  "out=$(${PBX_MPIEXEC} ${PBX_MPI_FLAGS_TEXT} $<TARGET_FILE:pbxshock> ${CMAKE_CURRENT_SOURCE_DIR}/decks/one_patch.xml 2>&1); code=$?; echo \"$out\"; [ $code -eq 2 ] && [ $(echo \"$out\" | grep -c 'Mesh: 1 patches for 2 ranks') -eq 1 ]")
set_tests_properties(mpi2.too_few_patches_exits_2 PROPERTIES TIMEOUT 60 ENVIRONMENT "OMP_NUM_THREADS=1" PROCESSORS 2)
# The physics tests again on 2 ranks: patches split across ranks, halos over MPI.
set(_mpi2_physics_filter PatchMigration.*:InterfaceTravel.*:AdaptiveRun.*:CoarseFineGhosts.*:FluxCorrection.*:RefinedSod.*:Regrid.*:Redistribution.*:Conservation.*:Restart.*:GhostFluid.RankAndPatch*:MultiMaterialRun.*:IsentropicVortex.*:ShockTube.*:Boundaries.*:EulerFlux.Uniform*:Outputs.*:Materials/Hugoniot.*Up1500:ElasticPlastic.PistonMatchesExactPack:Tarver.*Solver:Conduction.*:RefinedGhostFluid.*)
if(PBX_SANITIZE)
  # Under ASan this test took 725 s on a slow 2-core VM (2026-12-21), against ~30 s with
  # OpenMP, and CI came within 7 minutes of its 90. Its four heaviest cases (520 of those
  # 725 s) are left out here: they run on 2 ranks in the OpenMP and Serial flavours and on one
  # rank under ASan, and the cases kept here still cross every MPI path under ASan (halo
  # exchange of several packs and levelsets, the reductions, checkpoints of split patches).
  # The reinitialization schedule's three tube runs take no MPI path that
  # InterfaceTravel.AContactCarried... does not.
  string(APPEND _mpi2_physics_filter -GhostFluid.RankAndPatchCountsDoNotChangeTheResult:Boundaries.SodAlongZIn3D:ElasticPlastic.PistonMatchesExactPack:MultiMaterialRun.ShippedCornerDeckRunsOnACoarseMesh:InterfaceTravel.TheScheduleCountsFromTheLastReinitializationWhateverCausedIt)
  set(_mpi2_physics_timeout 900)
else()
  set(_mpi2_physics_timeout 300)
endif()
add_test(NAME mpi2.physics_tests COMMAND ${PBX_MPIEXEC} ${PBX_MPI_FLAGS} $<TARGET_FILE:pbxshock_tests>
         --gtest_filter=${_mpi2_physics_filter})
set_tests_properties(mpi2.physics_tests PROPERTIES TIMEOUT ${_mpi2_physics_timeout} ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" PROCESSORS 2)
# ParaView opens the XDMF sidecars. scripts/setup_deps.sh installs Debian's python3-paraview;
# a build without it (it is not needed to compile) registers none of these tests.
execute_process(COMMAND /usr/bin/python3 -c "import paraview.simple" RESULT_VARIABLE PBX_NO_PARAVIEW OUTPUT_QUIET ERROR_QUIET)
if(PBX_NO_PARAVIEW EQUAL 0)
  add_test(NAME cross.paraview_reads_xdmf COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_xdmf_paraview.py
           ${CMAKE_CURRENT_BINARY_DIR}/cross_reference/fields_000001.xmf)
  set_tests_properties(cross.paraview_reads_xdmf PROPERTIES FIXTURES_REQUIRED cross_reference TIMEOUT 300)
  # A multi-level dump (3 levels, every patch with its own origin and spacing, and `level`).
  add_test(NAME cross.paraview_reads_refined_xdmf COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_xdmf_paraview.py
           ${CMAKE_CURRENT_BINARY_DIR}/cross_refined_reference/fields_000001.xmf)
  set_tests_properties(cross.paraview_reads_refined_xdmf PROPERTIES FIXTURES_REQUIRED cross_refined_reference TIMEOUT 300)
  # Three phases on 2 levels: per-material fields (NaN outside their material), the composite
  # fields, `material`, `debonded`, both levelsets and `level`.
  add_test(NAME cross.paraview_reads_three_phase_refined_xdmf COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_xdmf_paraview.py
           ${CMAKE_CURRENT_BINARY_DIR}/cross_three_phase_refined_reference/fields_000001.xmf)
  set_tests_properties(cross.paraview_reads_three_phase_refined_xdmf PROPERTIES FIXTURES_REQUIRED cross_three_phase_refined_reference TIMEOUT 300)
else()
  message(STATUS "pbxshock: python3-paraview not found; the ParaView XDMF test is not registered")
endif()
# A run that leaves the EOS's domain stops with exit code 3 and one message naming the cell,
# on 1 rank and on 2 (no MPI_Abort race, no hang).
foreach(variant 1 2)
  set(OUTDIR ${CMAKE_CURRENT_BINARY_DIR}/vacuum_${variant})
  configure_file(decks/vacuum.xml.in ${CMAKE_CURRENT_BINARY_DIR}/vacuum_${variant}.xml @ONLY)
endforeach()
add_test(NAME run.bad_state_exits_3 COMMAND bash -c
  "out=$($<TARGET_FILE:pbxshock> ${CMAKE_CURRENT_BINARY_DIR}/vacuum_1.xml 2>&1); code=$?; echo \"$out\" | tail -3; [ $code -eq 3 ] && [ $(echo \"$out\" | grep -c 'run failed: non-physical state in patch .* cell (.*) at x=.*that state is in') -eq 1 ] && [ -f ${CMAKE_CURRENT_BINARY_DIR}/vacuum_1/fields_000001.h5 ]")
set_tests_properties(run.bad_state_exits_3 PROPERTIES TIMEOUT 60 ENVIRONMENT "${PBX_TEST_ENV}")
add_test(NAME mpi2.bad_state_exits_3 COMMAND bash -c
  "out=$(${PBX_MPIEXEC} ${PBX_MPI_FLAGS_TEXT} $<TARGET_FILE:pbxshock> ${CMAKE_CURRENT_BINARY_DIR}/vacuum_2.xml 2>&1); code=$?; echo \"exit code $code\"; echo \"$out\" | grep -E 'pbxshock|Process name|Exit code'; [ $code -eq 3 ] && [ $(echo \"$out\" | grep -c 'run failed: non-physical state in patch .* (found on rank') -eq 1 ] && [ -f ${CMAKE_CURRENT_BINARY_DIR}/vacuum_2/fields_000001.h5 ]")
set_tests_properties(mpi2.bad_state_exits_3 PROPERTIES TIMEOUT 60 ENVIRONMENT "OMP_NUM_THREADS=1" PROCESSORS 2)
# The same vacuum-forming deck with the positivity limiter switched back on (a command-line
# override): it finishes, with positive density and pressure everywhere.
add_test(NAME run.vacuum_finishes_with_the_limiter COMMAND bash -c
  "$<TARGET_FILE:pbxshock> ${CMAKE_CURRENT_BINARY_DIR}/vacuum_1.xml -s Numerics/positivity_limiter=true -s Output/directory=${CMAKE_CURRENT_BINARY_DIR}/vacuum_limited 2>&1 | tail -2; test \${PIPESTATUS[0]} -eq 0")
set_tests_properties(run.vacuum_finishes_with_the_limiter PROPERTIES TIMEOUT 120 ENVIRONMENT "${PBX_TEST_ENV}")
# Runs that fail cleanly (issue 8): I/O failures mid-run (a file-size limit, a vanished output
# directory, a full disk) stop with exit code 3 and a message naming the file, leaving checkpoints that
# restart bit for bit; random SIGKILLs never cost the run its last checkpoint; a failed
# allocation during setup gives exit code 2; the same on 2 ranks. Scripts: unit_tests/scripts/,
# each writing only under its folder of the build tree.
set(PBX_ROBUST_SCRIPTS io_file_size_limit io_vanished_directory io_disk_full kill_restart setup_out_of_memory mpi2_failures)
if(PBX_SANITIZE)
  # AddressSanitizer reserves terabytes of address space for its shadow memory at start-up, so
  # a run under `ulimit -v` cannot start at all: the failed-allocation test runs in the Serial
  # and OpenMP flavours only.
  list(REMOVE_ITEM PBX_ROBUST_SCRIPTS setup_out_of_memory)
  # Random SIGKILLs and restarts, 128 s alone under ASan (it runs at PROCESSORS 2): the restart
  # path's memory use is checked there by Restart.* and MultiMaterialRun.RestartContinuesBitForBit,
  # and the kill-and-restart behaviour by the Serial and OpenMP flavours.
  list(REMOVE_ITEM PBX_ROBUST_SCRIPTS kill_restart)
endif()
foreach(script IN LISTS PBX_ROBUST_SCRIPTS)
  add_test(NAME robust.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${script}.sh
           $<TARGET_FILE:pbxshock> $<TARGET_FILE:pbx_compare_patch_files>
           ${CMAKE_CURRENT_BINARY_DIR}/test_output/robust_${script} ${PBX_MPIEXEC})
  set_tests_properties(robust.${script} PROPERTIES TIMEOUT 300 ENVIRONMENT "${PBX_TEST_ENV}" SKIP_RETURN_CODE 77)
endforeach()
# These run 2 ranks (or kill and restart runs on a timer): under `ctest -j2` they run alone.
set_tests_properties(robust.mpi2_failures PROPERTIES PROCESSORS 2)
if(NOT PBX_SANITIZE)
  set_tests_properties(robust.kill_restart PROPERTIES PROCESSORS 2)
endif()
# The estimate against the allocations of a rank holding half the patches, and the rest of
# test_preflight/test_io_failure, on 2 ranks.
add_test(NAME mpi2.preflight_tests COMMAND ${PBX_MPIEXEC} ${PBX_MPI_FLAGS} $<TARGET_FILE:pbxshock_tests>
         --gtest_filter=MemoryEstimate.*:Preflight.*:IoFailure.*:DefaultedDeck.*)
set_tests_properties(mpi2.preflight_tests PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_PROC_BIND=false" PROCESSORS 2)
# Issue 10's Sedov blast on 4 levels (inputs/verification/sedov_adaptive.xml) from the
# executable: scripts/sedov_radius.py measures the shock radius in the last dump and checks
# it within 2 % of Sedov-Taylor, integrating the self-similar solution itself. About 5 s on 2
# threads, 15 s on one. Not in the sanitize flavour: 3 minutes under ASan (the in-process
# SedovTaylor.AdaptiveBlastShockRadiusWithinTwoPercent skips there too; AdaptiveRun's 3-level
# Sedov blast runs the same kernels).
if(NOT PBX_SANITIZE)
  set(PBX_SEDOV_OUT ${CMAKE_CURRENT_BINARY_DIR}/test_output/sedov_adaptive)
  add_test(NAME verification.sedov_adaptive COMMAND bash -c
    "$<TARGET_FILE:pbxshock> ${PROJECT_SOURCE_DIR}/inputs/verification/sedov_adaptive.xml -s Output/directory=${PBX_SEDOV_OUT} -s Output/plots=false -s Output/progress_every=100000 && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/sedov_radius.py ${PBX_SEDOV_OUT} --check 0.02")
  set_tests_properties(verification.sedov_adaptive PROPERTIES TIMEOUT 300 ENVIRONMENT "${PBX_TEST_ENV};PYTHONDONTWRITEBYTECODE=1")
endif()
# Issue 9's 2D air-helium shock-bubble (inputs/verification/shock_bubble.xml) to 300 us: the
# incident, refracted and transmitted shocks' and the upstream interface's first velocities
# along the axis within 10 % (the experiment's spread) of Quirk & Karni's. The late points
# (Vuf, Vdi) need the full 800 us run (docs/verification.md). OpenMP flavour only: the run
# takes about 40 s on 2 threads, several times that single-threaded or under ASan.
if(PBX_BACKEND STREQUAL "OpenMP" AND NOT PBX_SANITIZE)
  set(PBX_SB_OUT ${CMAKE_CURRENT_BINARY_DIR}/test_output/shock_bubble)
  add_test(NAME verification.shock_bubble COMMAND bash -c
    "$<TARGET_FILE:pbxshock> ${PROJECT_SOURCE_DIR}/inputs/verification/shock_bubble.xml -s Time/end_time=300e-6 -s Output/directory=${PBX_SB_OUT} -s Output/plots=false -s Output/progress_every=500 && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/shock_bubble_points.py ${PBX_SB_OUT} --no-plot --check Vs,VR,VT,Vui --tolerance 0.1")
  set_tests_properties(verification.shock_bubble PROPERTIES TIMEOUT 300 ENVIRONMENT "${PBX_TEST_ENV};PYTHONDONTWRITEBYTECODE=1")
endif()
