# Static external potentials (physics/potentials, engine/modules/external_potential;
# docs/external-potentials.md), label external_potential: the formulas against closed
# forms and a = -grad phi; a dark-matter particle on a circular orbit in each potential
# through the engine, and 1 vs 2 threads bitwise.
add_executable(test_external_potential test_potential_formulas.cpp test_potential_engine.cpp)
target_link_libraries(test_external_potential PRIVATE sphs_engine_instances GTest::gtest_main)
gtest_discover_tests(test_external_potential DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS external_potential)
