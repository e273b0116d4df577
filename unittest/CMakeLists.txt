find_package(GTest REQUIRED)
include(GoogleTest)

# layer 1: pure physics, no LAMMPS
add_executable(test_physics
  physics/test_kernel.cpp
  physics/test_correction.cpp
  physics/test_hooke.cpp
  physics/test_eos_material.cpp)
target_link_libraries(test_physics PRIVATE ssph_physics GTest::gtest_main)
gtest_discover_tests(test_physics PROPERTIES LABELS physics)
