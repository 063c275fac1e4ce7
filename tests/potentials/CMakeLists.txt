# Static external potentials (physics/potentials, engine/modules/external_potential;
# docs/external-potentials.md), label external_potential: the formulas against closed
# forms and a = -grad phi; a dark-matter particle on a circular orbit in each potential
# through the engine, and 1 vs 2 threads bitwise.
add_executable(test_external_potential test_potential_formulas.cpp test_potential_engine.cpp
                                       test_hydrostatic_halo.cpp)
target_link_libraries(test_external_potential PRIVATE sphs_engine_instances sphs_scene PkgConfig::GSL
                      GTest::gtest_main)
gtest_discover_tests(test_external_potential DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS external_potential)

# The sections through sphs check and sphs run: the plan, the refusals, E_tot of
# statistics.txt for test particles in a Hernquist halo.
add_test(NAME cli.external_potential
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_external_potential.py
                 $<TARGET_FILE:sphs> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_external_potential)
set_tests_properties(cli.external_potential PROPERTIES LABELS "cli;external_potential" TIMEOUT 120)
