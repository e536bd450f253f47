tbeam_add_test(test_fem unit SOURCES test_element.cpp test_modal.cpp test_integrators.cpp LIBS tbeam_fem)
tbeam_add_test(test_fem_moving_load verification SOURCES test_moving_load.cpp LIBS tbeam_fem tbeam_analytic)
