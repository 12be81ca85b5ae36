# Whole-case tests: each script builds a small case from a tutorial, runs the
# applications and checks the physics with VTK's own reader (python3-vtk9).
set(caseTests hydrostaticTank flapFrequency restart signal blowUp switches damBreak steepWaves)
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
