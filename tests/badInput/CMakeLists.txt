# The bad-input catalogue (issue "every input checked"): one ctest test per case of
# catalogue.sh, each on a copy of one generated flap-tank case (the badInput_setup fixture).
set(badInputDir ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${badInputDir}/catalogue.sh)
file(STRINGS ${badInputDir}/catalogue.sh badInputLines REGEX "^bad_[A-Za-z0-9]+\\(\\)")

add_test(NAME badInput_setup COMMAND ${badInputDir}/badInput.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} setup)
set_tests_properties(badInput_setup PROPERTIES FIXTURES_SETUP badInputCase TIMEOUT 120 LABELS badInput)

foreach(line ${badInputLines})
  string(REGEX REPLACE "^bad_([A-Za-z0-9]+)\\(\\).*" "\\1" name "${line}")
  add_test(NAME badInput_${name} COMMAND ${badInputDir}/badInput.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${name})
  set_tests_properties(badInput_${name} PROPERTIES FIXTURES_REQUIRED badInputCase TIMEOUT 120 LABELS badInput)
endforeach()
