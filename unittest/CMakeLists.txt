# SPDX-License-Identifier: GPL-2.0-only
find_package(GTest REQUIRED)
include(GoogleTest)

# layer 1: pure physics, no LAMMPS
# (every physics/test_*.cpp: a law's test is its own file, CMake needs no line for it)
file(GLOB physics_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/physics/test_*.cpp")
add_executable(test_physics ${physics_tests})
target_compile_definitions(test_physics PRIVATE SSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(test_physics PRIVATE ssph_physics GTest::gtest_main)
gtest_discover_tests(test_physics PROPERTIES LABELS physics FIXTURES_REQUIRED tree)

# layer 2: in-process LAMMPS with the plugin loaded
add_library(ssph_lammps_test_main STATIC lammps/main.cpp)
target_link_libraries(ssph_lammps_test_main PUBLIC lammps GTest::gtest)
add_executable(test_lammps lammps/test_elastic.cpp lammps/test_errors.cpp lammps/test_porous.cpp
  lammps/test_collision.cpp
  lammps/test_validation.cpp
  lammps/test_extremes.cpp
  lammps/test_bad_input.cpp
  lammps/test_pairs.cpp
  lammps/test_energy_order.cpp
  lammps/test_fracture.cpp
  lammps/test_internal_energy.cpp
  golden/test_golden.cpp)
# (compiled as the plugin is: test_pairs.cpp tests the plugin's gathers, the vector path it runs)
target_compile_options(test_lammps PRIVATE -ffp-contract=off)
if(SSPH_ARCH)
  target_compile_options(test_lammps PRIVATE -march=${SSPH_ARCH} -Wno-maybe-uninitialized)
endif()
target_include_directories(test_lammps PRIVATE "${CMAKE_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}/lammps")
target_compile_definitions(test_lammps PRIVATE
  SSPH_PLUGIN="$<TARGET_FILE:ssphplugin>" SSPH_POTENTIALS="${CMAKE_SOURCE_DIR}/potentials"
  SSPH_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  SSPH_EXAMPLES="${CMAKE_SOURCE_DIR}/examples" SSPH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SSPH_DOC_DIR="${CMAKE_SOURCE_DIR}/doc" SSPH_VERSION="${PROJECT_VERSION}"
  SSPH_VERSION_NUMBER=${SSPH_VERSION_NUMBER})
target_link_libraries(test_lammps PRIVATE ssph_lammps_test_main "${LAMMPS_LIBRARY}" Eigen3::Eigen)
set_target_properties(test_lammps PROPERTIES BUILD_RPATH "${LAMMPS_LIBRARY_DIR}")
add_dependencies(test_lammps ssphplugin)
gtest_discover_tests(test_lammps PROPERTIES LABELS lammps FIXTURES_REQUIRED tree DISCOVERY_TIMEOUT 60)

# package omp 2 under a runtime limited to one thread: an ERROR (read at process start)
add_test(NAME lammps.ThreadLimit COMMAND $<TARGET_FILE:test_lammps> --gtest_filter=Errors.ThreadTeamSmallerThanAsked)
set_tests_properties(lammps.ThreadLimit PROPERTIES LABELS lammps TIMEOUT 60 ENVIRONMENT "OMP_THREAD_LIMIT=1"
  FAIL_REGULAR_EXPRESSION "SKIPPED")

# layer 3: MPI runs (2 ranks)
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(test_mpi mpi/test_mpi.cpp golden/test_golden.cpp)
target_include_directories(test_mpi PRIVATE "${CMAKE_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}/lammps")
target_compile_definitions(test_mpi PRIVATE
  SSPH_PLUGIN="$<TARGET_FILE:ssphplugin>" SSPH_POTENTIALS="${CMAKE_SOURCE_DIR}/potentials"
  SSPH_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  SSPH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_link_libraries(test_mpi PRIVATE ssph_lammps_test_main Eigen3::Eigen "${LAMMPS_LIBRARY}")
set_target_properties(test_mpi PROPERTIES BUILD_RPATH "${LAMMPS_LIBRARY_DIR}")
add_dependencies(test_mpi ssphplugin)
add_test(NAME mpi.OneVsTwoRanks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:test_mpi> --gtest_filter=MPI.*)
# Open MPI refuses to run as root (CI runs as root) unless told it may.
set_tests_properties(mpi.OneVsTwoRanks PROPERTIES LABELS mpi TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
# results independent of the rank count, restarts across rank counts: 4 ranks
# (oversubscribed on a 2-core machine)
add_test(NAME mpi.FourRanks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 --oversubscribe
          $<TARGET_FILE:test_mpi> --gtest_filter=MPI4.*)
set_tests_properties(mpi.FourRanks PROPERTIES LABELS mpi TIMEOUT 600
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
# the tiled decomposition, rebalanced, on 8 ranks (oversubscribed here) against 1 rank
add_test(NAME mpi.EightRanks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 8 --oversubscribe
          $<TARGET_FILE:test_mpi> --gtest_filter=MPI8.*)
set_tests_properties(mpi.EightRanks PROPERTIES LABELS mpi TIMEOUT 600
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
# the golden regression scenes on 2 ranks (golden/golden.h)
add_test(NAME mpi.Golden
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:test_mpi> --gtest_filter=Scenes/Golden.*)
set_tests_properties(mpi.Golden PROPERTIES LABELS mpi TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
# and on 2 ranks of 2 OpenMP threads each (package omp 2 in the scene)
add_test(NAME mpi.GoldenThreads
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:test_mpi> --gtest_filter=Scenes/GoldenThreads.*)
set_tests_properties(mpi.GoldenThreads PROPERTIES LABELS mpi TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# a test of unittest/scripts/: scripts.NAME runs FILE with Debian's python3 (numpy, matplotlib),
# label scripts, within TIMEOUT seconds, with the environment ARGN
function(ssph_script_test name file timeout)
  add_test(NAME scripts.${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/${file})
  set_tests_properties(scripts.${name} PROPERTIES LABELS scripts TIMEOUT ${timeout} ENVIRONMENT "${ARGN}")
endfunction()
# (most of them run LAMMPS through the build's wrapper, one thread a rank)
set(SSPH_LMP_ONE_THREAD "SSPH_LMP=${CMAKE_BINARY_DIR}/lmp-ssph;OMP_NUM_THREADS=1")

# the collision campaign on a tiny scene (Debian's python3 with numpy and matplotlib)
ssph_script_test(Campaign test_campaign.py 300 "${SSPH_LMP_ONE_THREAD}")

# nothing lost: SIGKILL and resume, dumps and logs after an ERROR (2 ranks)
ssph_script_test(NothingLost test_nothing_lost.py 600
  "${SSPH_LMP_ONE_THREAD};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# the one LAMMPS runner of the scripts
ssph_script_test(Runner test_runner.py 120 "${SSPH_LMP_ONE_THREAD}")

# error bars from three resolutions and the statements judged with them
ssph_script_test(Convergence test_convergence.py 60)

# the speed/accuracy trade on its reduced grid
ssph_script_test(Trade test_trade.py 300 "${SSPH_LMP_ONE_THREAD}")

# the energy order study (scripts/energy_order.py) on the fluid scene
ssph_script_test(EnergyOrder test_energy_order.py 300 "${SSPH_LMP_ONE_THREAD}")

# the validation campaign on five of its cases (ours and SMD)
ssph_script_test(Validation test_validation.py 300 "${SSPH_LMP_ONE_THREAD}")

# the jump conditions of a steady compaction front in every correction mode (examples/compaction_front)
ssph_script_test(CompactionFront test_compaction_front.py 600 "${SSPH_LMP_ONE_THREAD}")

# the Hugoniot and the release of Tillotson's basalt at three speeds (examples/shock_tillotson)
ssph_script_test(ShockTillotson test_shock_tillotson.py 600 "${SSPH_LMP_ONE_THREAD}")

# the plugin driven from Python through LAMMPS's module (examples/python, build/python-ssph)
ssph_script_test(PythonExample test_python_example.py 300
  "SSPH_PYTHON_SSPH=${CMAKE_BINARY_DIR}/python-ssph;OMP_NUM_THREADS=1")

# nothing an example writes is a tracked file (its outputs, scanned from the inputs)
ssph_script_test(ExampleOutputs test_examples.py 60)

# every report regenerates from data/, every marked number of a hand-written page is its data
ssph_script_test(Reports test_reports.py 300)

# the plugin built against an installed LAMMPS (the cached build installed into a prefix under
# this build folder), loaded by the installed lmp and run; another version's tree refused
ssph_script_test(InstalledLammps test_installed_lammps.py 600
  "SSPH_TEST_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR};LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR};LAMMPS_BUILD_DIR=${LAMMPS_BUILD_DIR};LAMMPS_INSTALL_DIR=${LAMMPS_INSTALL_DIR};SSPH_ARCH=${SSPH_ARCH}")

# a first scene of one's own as doc/howto.md builds it (examples/ball_wall): the gap, the wall, the rebound
ssph_script_test(FirstScene test_first_scene.py 300 "${SSPH_LMP_ONE_THREAD}")

# the source tree unchanged by the suite (tests write only under the build folder or a temporary
# one): its state recorded before every other test and compared after the last
add_test(NAME tree.Before COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tree_state.py save
  ${CMAKE_CURRENT_BINARY_DIR}/tree_state.before ${CMAKE_BINARY_DIR})
add_test(NAME tree.Unchanged COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tree_state.py compare
  ${CMAKE_CURRENT_BINARY_DIR}/tree_state.before ${CMAKE_BINARY_DIR})
set_tests_properties(tree.Before PROPERTIES FIXTURES_SETUP tree SKIP_RETURN_CODE 77 LABELS scripts)
set_tests_properties(tree.Unchanged PROPERTIES FIXTURES_CLEANUP tree SKIP_RETURN_CODE 77 LABELS scripts)
get_property(_ssph_tests DIRECTORY PROPERTY TESTS)
foreach(_t IN LISTS _ssph_tests)
  if(NOT _t MATCHES "^tree\\.")
    # (Python writes no __pycache__ into scripts/: the scripts and their imports run from the tree)
    set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
    set_property(TEST ${_t} APPEND PROPERTY FIXTURES_REQUIRED tree)
  endif()
endforeach()
