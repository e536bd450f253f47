tbeam_add_test(test_cli unit SOURCES test_cli.cpp LIBS tbeam_core)
add_dependencies(test_cli tbeam)
tbeam_add_test(test_gate_integrity unit SOURCES test_gate_integrity.cpp test_gate_integrity_io.cpp
  test_gate_integrity_input.cpp LIBS tbeam_core)
add_dependencies(test_gate_integrity tbeam)
tbeam_add_test(test_sweep unit SOURCES test_sweep.cpp LIBS tbeam_core)
add_dependencies(test_sweep tbeam)
tbeam_add_test(test_sweep_integrity unit SOURCES test_sweep_integrity.cpp LIBS tbeam_core)
add_dependencies(test_sweep_integrity tbeam)
tbeam_add_test(test_verify_reports unit SOURCES test_verify_reports.cpp LIBS tbeam_core)
add_dependencies(test_verify_reports tbeam)

# The Slurm path against a real single-node Slurm started by the test's own
# script (root; Debian slurm-wlm + munge): label `slurm`.
add_test(NAME sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm.sh $<TARGET_FILE:tbeam>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm PROPERTIES LABELS slurm TIMEOUT 300 RUN_SERIAL TRUE
                                             SKIP_RETURN_CODE 77)
tbeam_add_test(test_external_results unit SOURCES test_external_results.cpp LIBS tbeam_verify)
add_dependencies(test_external_results tbeam)

# CalculiX end to end (Debian calculix-ccx): export, ccx, verify; label
# `external`, in the default run (~70 s); skipped (77) without ccx.
add_test(NAME calculix_external COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calculix_external.sh
         $<TARGET_FILE:tbeam> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(calculix_external PROPERTIES LABELS external TIMEOUT 600 SKIP_RETURN_CODE 77
                                                  PROCESSORS 2)
# A train in CalculiX: a bogie's deck passes, with an axle dropped it fails
# (~25 s); label `external`, in the default run; skipped (77) without ccx.
add_test(NAME calculix_train COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calculix_train.sh
         $<TARGET_FILE:tbeam> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(calculix_train PROPERTIES LABELS external TIMEOUT 600 SKIP_RETURN_CODE 77
                                              PROCESSORS 2)
# ccx's B31: a k' = 1 Timoshenko beam, and the section-force signs the export
# uses (a static cantilever, ~1 s); label `external`, skipped (77) without ccx.
add_test(NAME calculix_b31 COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_b31.py)
set_tests_properties(calculix_b31 PROPERTIES LABELS external TIMEOUT 120 SKIP_RETURN_CODE 77)
# Another code's order of accuracy from its files (tbeam's own exported
# histories and a manufactured first-order defect of them; ~15 s).
tbeam_add_test(test_order_study verification SOURCES test_order_study.cpp LIBS tbeam_core)
add_dependencies(test_order_study tbeam)
# CalculiX's observed order in h from a deck family (~30 min of ccx): labels
# `external;long`, outside the default run; skipped (77) without ccx.
add_test(NAME calculix_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calculix_order.sh
         $<TARGET_FILE:tbeam> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(calculix_order PROPERTIES LABELS "external;long" TIMEOUT 5400
                                               SKIP_RETURN_CODE 77)
# The CI set (cases/ci_*.toml) detects what its sensitivity says: tbeam's FE
# with each detectable input 3 % wrong fails `verify` (~4 min): labels
# `verification;long`, outside the default run.
add_test(NAME ci_set_detects COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci_set_detects.sh
         $<TARGET_FILE:tbeam> ${PROJECT_SOURCE_DIR}/cases WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(ci_set_detects PROPERTIES LABELS "verification;long" TIMEOUT 1800
                                               ENVIRONMENT "CI=1")
# The CalculiX walk-through of docs/external-codes.md, run as written (~6 min
# of ccx): labels `external;long`; skipped (77) without ccx.
add_test(NAME calculix_walkthrough COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calculix_walkthrough.sh
         $<TARGET_FILE:tbeam> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(calculix_walkthrough PROPERTIES LABELS "external;long" TIMEOUT 1800
                                                     SKIP_RETURN_CODE 77)
# A deck defect (the load one increment late) that passes verify run by run and
# fails the order study: labels `external;long`; skipped (77) without ccx.
add_test(NAME calculix_order_defect COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calculix_order_defect.sh
         $<TARGET_FILE:tbeam> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(calculix_order_defect PROPERTIES LABELS "external;long" TIMEOUT 5400
                                                      SKIP_RETURN_CODE 77)
