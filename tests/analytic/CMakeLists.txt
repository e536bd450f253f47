tbeam_add_test(test_analytic unit
  SOURCES test_quartic.cpp test_wave_numbers.cpp test_stiffness.cpp test_limits.cpp
          test_wavenumber_integral.cpp test_critical.cpp test_train_response.cpp
  LIBS tbeam_analytic)
tbeam_add_test(test_paper_numbers regression SOURCES test_paper_numbers.cpp LIBS tbeam_analytic)
