# GoogleTest suite, run by ctest. Tests labelled "slow" are full-procedure scenarios.
include(GoogleTest)

add_executable(engine_tests
  test_collision.cpp
  test_energy.cpp
  test_friction_rolling.cpp
  test_van_der_waals.cpp
  test_world.cpp)
target_link_libraries(engine_tests PRIVATE repose_engine GTest::gtest_main repose_warnings)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)
