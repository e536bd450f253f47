tbeam_add_test(test_compare unit SOURCES test_metrics.cpp test_convergence_math.cpp test_external.cpp LIBS tbeam_compare)
tbeam_add_test(test_compare_studies verification SOURCES test_studies.cpp LIBS tbeam_compare)
