find_package(SUNDIALS 6 REQUIRED)
tbeam_add_test(test_fem unit SOURCES test_element.cpp test_modal.cpp test_integrators.cpp LIBS tbeam_fem)
tbeam_add_test(test_fem_moving_load verification SOURCES test_moving_load.cpp test_moving_domain.cpp test_steady_stop.cpp test_train_fem.cpp test_buffer_probe.cpp LIBS tbeam_fem tbeam_analytic)
# test_buffer_probe.cpp reads the probe's constants (fem/src/plan/buffer_probe.hpp, private).
target_include_directories(test_fem_moving_load PRIVATE ${PROJECT_SOURCE_DIR}/fem/src)
tbeam_add_test(test_fem_nvector unit SOURCES test_nvector_kernels.cpp
  LIBS tbeam_fem SUNDIALS::nvecserial_shared)
# The kernels are private to fem (their header includes SUNDIALS, which fem links privately).
target_include_directories(test_fem_nvector PRIVATE ${PROJECT_SOURCE_DIR}/fem/src)
# The planner: its rules one at a time (fem/src/plan/, private headers) and
# its stated properties on random valid cases.
tbeam_add_test(test_fem_plan unit SOURCES test_plan_rules.cpp test_plan_properties.cpp
  test_steady_monitor.cpp test_cost.cpp
  LIBS tbeam_fem)
target_include_directories(test_fem_plan PRIVATE ${PROJECT_SOURCE_DIR}/fem/src)
