# Integration tests run the executables on shipped scenes (see each test's header). Tests named
# Long* form the `long` label (./run test --long).
file(GLOB UROSIM_INTEGRATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(urosim_integration_tests ${UROSIM_INTEGRATION_TESTS})
target_include_directories(urosim_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(urosim_integration_tests PRIVATE urosim_solid_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(urosim_integration_tests PRIVATE
  UROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" UROSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
  UROSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(urosim_integration_tests solid fluid)
# PROCESSORS: the cores a test keeps busy, so that `ctest -j 2` runs two one-process tests at once
# and a test of two ranks (or the solid's threads) alone. The suites below run one process.
set(UROSIM_ONE_PROCESS "IbVerification.*:FluidVerification.*")
gtest_discover_tests(urosim_integration_tests TEST_FILTER "${UROSIM_ONE_PROCESS}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 1)
gtest_discover_tests(urosim_integration_tests TEST_FILTER "-Long*:${UROSIM_ONE_PROCESS}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 600 PROCESSORS 2)
gtest_discover_tests(urosim_integration_tests TEST_FILTER "Long*" DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS long TIMEOUT 3600 PROCESSORS 2)

# Bad input: each scene under bad_input/ must fail with exit status 2, one clear line, and a
# summary.yaml that says failed.
add_test(NAME bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/check_bad_input.sh
                                $<TARGET_FILE:solid> ${CMAKE_CURRENT_SOURCE_DIR}/bad_input
                                ${PROJECT_BINARY_DIR}/test_out/bad_input)
set_tests_properties(bad_input PROPERTIES LABELS integration PROCESSORS 2)

# The fluid's bad input: the same check, the fluid under mpirun on 2 ranks.
add_test(NAME bad_input_fluid
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/check_bad_input.sh
                 "${MPIEXEC_EXECUTABLE} -q --oversubscribe --allow-run-as-root -np 2 $<TARGET_FILE:fluid>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_fluid ${PROJECT_BINARY_DIR}/test_out/bad_input_fluid)
set_tests_properties(bad_input_fluid PROPERTIES LABELS integration PROCESSORS 2)
