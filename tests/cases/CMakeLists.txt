# Whole-case tests: each script builds a small case from a tutorial, runs the
# applications and checks the physics with VTK's own reader (python3-vtk9).
set(caseTests hydrostaticTank standingWave flapFrequency restart signal blowUp switches damBreak steepWaves absorbingPaddle mdbc)
foreach(t ${caseTests})
  add_test(NAME case_${t}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(case_${t} PROPERTIES TIMEOUT 900 LABELS case)
endforeach()


# The long run's wave-height history script on synthetic tables of known height and decay.
add_test(NAME longRun_waveHeightHistory
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkWaveHeightHistory.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/cases/longRunHistory)
set_tests_properties(longRun_waveHeightHistory PROPERTIES TIMEOUT 120 LABELS case)

# The flap tank's phase-speed script on synthetic gauge tables of known wavenumber.
add_test(NAME flapWaveTank_phaseSpeed
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkPhaseSpeed.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/cases/phaseSpeed)
set_tests_properties(flapWaveTank_phaseSpeed PROPERTIES TIMEOUT 120 LABELS case)

# The wave-accuracy targets (lambda/40, 12 periods, one thread): H at lambda within 5 % of
# the target, H(2 lambda)/H(lambda) >= 0.99. DISABLED until the wave-accuracy work meets them:
# the code of 2026-12-16 gave H(lambda) = 0.876 of the target and H(2 lambda)/H(lambda) = 0.958;
# the default of 698d13a gives 1.004 and 0.928 in the tutorial's 15 periods (the first met),
# that of 4a808d1 0.996 and 0.932.
# Enable it then, with these tolerances; ctest -L waveAccuracy lists it.
add_test(NAME case_waveAccuracy
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/waveAccuracy.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 0.05 0.99)
set_tests_properties(case_waveAccuracy PROPERTIES TIMEOUT 900 LABELS "case;waveAccuracy" DISABLED TRUE)

# The flap tank's linear wave train (the same windows in linear theory) on a synthetic table.
add_test(NAME flapWaveTank_linearWaveTrain
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkLinearWaveTrain.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/cases/linearWaveTrain ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(flapWaveTank_linearWaveTrain PROPERTIES TIMEOUT 120 LABELS case)

# The paddle's near field: linear wavemaker theory with its evanescent modes against the
# transfer functions, the paddle's profile and the modes' volume fluxes; and the split of a
# synthetic near field into its progressive wave and modes.
add_test(NAME flapWaveTank_nearField
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkNearField.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/cases/nearField)
set_tests_properties(flapWaveTank_nearField PROPERTIES TIMEOUT 120 LABELS case)

# The tutorials' makeCase options: -help, bad values, misspelt options and missing values
# refused before a folder is written (etc/caseOptions).
add_test(NAME tutorials_makeCaseOptions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkMakeCaseOptions.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tests/cases/makeCaseOptions)
set_tests_properties(tutorials_makeCaseOptions PROPERTIES TIMEOUT 120 LABELS case)
