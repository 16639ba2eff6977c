# Superellipse tests (thesis chapter 7): geometry, exact common-normal solver, Fourier tables, Table 7-2 forces.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(sievelab_superellipse_tests
  test_geometry.cpp
  test_common_normal.cpp
  test_fourier_table.cpp
  test_table_file.cpp
  test_contact_force.cpp
  test_validated_range.cpp
  test_kernels_on_device.cpp
)
target_link_libraries(sievelab_superellipse_tests PRIVATE sievelab_superellipse GTest::gtest_main sievelab_warnings)
gtest_discover_tests(sievelab_superellipse_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES LABELS superellipse)

# The 2D DEM and the packing driver (Kokkos initialised once by tests/kokkos_test_main.cpp).
add_executable(sievelab_superellipse_dem_tests
  ${PROJECT_SOURCE_DIR}/tests/kokkos_test_main.cpp
  test_dem2d.cpp
  test_packing.cpp
)
target_link_libraries(sievelab_superellipse_dem_tests PRIVATE sievelab_superellipse GTest::gtest sievelab_warnings)
target_include_directories(sievelab_superellipse_dem_tests PRIVATE ${SIEVELAB_TEST_GENERATED_INCLUDE})
gtest_discover_tests(sievelab_superellipse_dem_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS superellipse)

# The CLI as users (and these tests) inspect a table: the exact column must print the ORACLES.md number
# (a = 1, b = 0.5, eta = 2, theta = phi = 45 deg: h_max = 1.667928, n0 at 70.664 deg), and bad input must fail
# with a message naming the option.
if(TARGET sievelab)
  add_test(NAME superellipse_cli_contact_oracle
           COMMAND sievelab superellipse contact --eta 2 --alpha 2 --theta 45 --phi 45 --grid 36 --json)
  set_tests_properties(superellipse_cli_contact_oracle PROPERTIES LABELS superellipse
                       PASS_REGULAR_EXPRESSION "\"h_max\": 1\\.66792[78][0-9]*,[^}]*\"angle_deg\": 70\\.664")
  add_test(NAME superellipse_cli_rejects_eta_le_1
           COMMAND sievelab superellipse contact --eta 1 --alpha 2 --theta 45 --phi 45)
  set_tests_properties(superellipse_cli_rejects_eta_le_1 PROPERTIES LABELS superellipse WILL_FAIL TRUE)
  add_test(NAME superellipse_cli_pack_rejects_unknown_key
           COMMAND sievelab superellipse pack ${CMAKE_CURRENT_SOURCE_DIR}/data/pack_unknown_key.toml
                   --out superellipse_cli_pack_bad)
  set_tests_properties(superellipse_cli_pack_rejects_unknown_key PROPERTIES LABELS superellipse
                       PASS_REGULAR_EXPRESSION "pack_unknown_key.toml:4: unknown key 'box.heigth'")
  # A tiny packing through the command line: it settles, analyses and reports (about 60 particles, 0.3 s).
  add_test(NAME superellipse_cli_pack_small
           COMMAND sievelab superellipse pack ${PROJECT_SOURCE_DIR}/scenarios/superellipse/packing_reduced.toml
                   --width 5 --target-height 8 --fill-height 20 --max-time 0.3 --out superellipse_cli_pack_small)
  set_tests_properties(superellipse_cli_pack_small PROPERTIES LABELS superellipse
                       PASS_REGULAR_EXPRESSION "packing fraction 0\\.[6-9][0-9]*, coordination number [2-6]\\.")
  add_test(NAME superellipse_cli_rejects_bad_lambda
           COMMAND sievelab superellipse table --eta 2 --alpha 2 --lambda 1.5 --out superellipse_cli_bad.json)
  set_tests_properties(superellipse_cli_rejects_bad_lambda PROPERTIES LABELS superellipse WILL_FAIL TRUE)
endif()
