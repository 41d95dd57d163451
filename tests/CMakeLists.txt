include(GoogleTest)

# Unit tests mirror the source tree: tests/unit/<component>/test_*.cpp, one binary.
file(GLOB_RECURSE UROSIM_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(urosim_unit_tests ${UROSIM_UNIT_TESTS})
target_include_directories(urosim_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(urosim_unit_tests PRIVATE urosim_solid_lib urosim_coupler GTest::gtest
                                                GTest::gtest_main)
target_compile_definitions(urosim_unit_tests PRIVATE
  UROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" UROSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(urosim_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_subdirectory(integration)

# Test-support tools (independent reference solutions, calibration).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/support/calibrate_ureter_fung.cpp)
  add_executable(calibrate_ureter_fung support/calibrate_ureter_fung.cpp)
  target_include_directories(calibrate_ureter_fung PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(calibrate_ureter_fung PRIVATE urosim_solid_lib)
endif()

# Python tools (sweeps, refinement studies), under Debian's python with PyYAML and matplotlib.
foreach(t study_math sweep_fake)
  add_test(NAME tools_${t} COMMAND /usr/bin/python3 -m unittest discover
           -s ${CMAKE_CURRENT_SOURCE_DIR}/unit/tools -p test_${t}.py)
  set_tests_properties(tools_${t} PROPERTIES LABELS unit)
endforeach()

add_test(NAME clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(clang_format PROPERTIES LABELS unit)

# The fluid's MPI tests: one binary with its own main (MPI and hypre start-up), run on 1-4 ranks
# (Open MPI: --oversubscribe beyond the 2 cores, --allow-run-as-root for CI's root).
file(GLOB UROSIM_FLUID_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fluid_mpi/*.cpp)
add_executable(urosim_fluid_mpi_tests ${UROSIM_FLUID_MPI_TESTS})
target_include_directories(urosim_fluid_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(urosim_fluid_mpi_tests PRIVATE urosim_fluid_lib GTest::gtest)
foreach(np 1 2 3 4)
  add_test(NAME fluid_mpi_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   --allow-run-as-root $<TARGET_FILE:urosim_fluid_mpi_tests>)
  set_tests_properties(fluid_mpi_np${np} PROPERTIES LABELS unit TIMEOUT 300 PROCESSORS ${np})
endforeach()

# The coupler over MPMD: probe programs launched as two programs of one job (start-up, routing).
foreach(probe partner router)
  add_executable(coupler_${probe}_probe coupler_mpmd/${probe}_probe.cpp)
  target_link_libraries(coupler_${probe}_probe PRIVATE urosim_coupler)
endforeach()
add_test(NAME coupler_mpmd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupler_mpmd/check_mpmd.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:coupler_partner_probe> $<TARGET_FILE:coupler_router_probe>)
set_tests_properties(coupler_mpmd PROPERTIES LABELS unit TIMEOUT 300 PROCESSORS 2)
# The coupled run itself (issue 6, tests 2, 3, 4 and 6): run's launch lines, conservation,
# repeatability, the light wall under both schemes, SIGKILL of either side.
add_test(NAME coupled_mpmd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupled/check_coupled.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${MPIEXEC_EXECUTABLE})
set_tests_properties(coupled_mpmd PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)
# The coupled demo: a healthy ureter segment's first 50 ms, its outputs, plots and chapter 6 keys.
add_test(NAME coupled_demo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupled/run_demo.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(coupled_demo PROPERTIES LABELS integration TIMEOUT 900 PROCESSORS 2)
# Test 1: the coupled elastic tube settles as its solid alone, the volume balances, the
# settling time is R_hyd C's (issue 6); about 7 min on 2 cores.
add_test(NAME coupled_elastic_tube
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupled/run_elastic_tube.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(coupled_elastic_tube PROPERTIES LABELS long TIMEOUT 3600 PROCESSORS 2)
# Test 7's first step: the coupled ureter segment stays stable and converged over its 10 ms under
# contraction A (issue 6); about 2 min on 2 cores.
add_test(NAME coupled_ureter_segment
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupled/run_ureter_segment.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(coupled_ureter_segment PROPERTIES LABELS long TIMEOUT 1800 PROCESSORS 2)
