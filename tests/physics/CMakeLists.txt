# Physics validation: analytic and published references (slower than unit
# tests; run by scripts/test, under the sanitizers by scripts/test --sanitize --all
# and, a few, --tsan).
# COST: ctest -j starts the costliest first; a fresh build dir (CI) has no
# measured times, and these tests, started last, left one core idle for a
# minute while the longest ran alone. Costs are rough seconds on 2 cores.
# TIMEOUT guards against a hang, with room for a loaded machine. The
# sanitized builds (-O1, every access checked) run these 8 to 16 times as
# long as Release (docs/testing.md): there the limit is ten times longer.
function(hydra_physics_test name timeout cost)
  if(HYDRA_SANITIZE OR HYDRA_TSAN)
    math(EXPR timeout "${timeout} * 10")
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hydra::core_internal hydra::testing GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${hydra_test_definitions})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(${name} ${hydra_plugins})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS physics TIMEOUT ${timeout} COST ${cost})
endfunction()

hydra_physics_test(test_first_order 900 10 test_hulme.cpp test_identities.cpp test_velocities.cpp)
hydra_physics_test(test_drift 1200 15 test_drift.cpp)
hydra_physics_test(test_finite_depth_solver 900 20 test_finite_depth_solver.cpp)
hydra_physics_test(test_symmetry 300 5 test_symmetry.cpp)
hydra_physics_test(test_irregular 300 10 test_irregular.cpp)
hydra_physics_test(test_linear_solvers 600 5 test_linear_solvers.cpp)
# Against real WAMIT and HAMS runs (configs/validation, docs/validation.md):
# runs the hydra executable on a few frequencies of each case.
hydra_physics_test(test_validation 900 40 test_validation.cpp)
add_dependencies(test_validation hydra)
