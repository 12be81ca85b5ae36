swf_add_test(testDictionary SOURCES testDictionary.C LIBS swfCaseIO)
swf_add_test(testTimeFolders SOURCES testTimeFolders.C LIBS swfCaseIO)
add_test(NAME foamDictionaryCompat COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foamDictionaryCompat.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(foamDictionaryCompat PROPERTIES SKIP_RETURN_CODE 77)
swf_add_test(testThreading SOURCES testThreading.C LIBS swfCaseIO OpenMP::OpenMP_CXX)
add_test(NAME caseIO_threadDefaults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threadDefaults.sh ${PROJECT_BINARY_DIR}/bin)
swf_add_test(testDictionaryLimits SOURCES testDictionaryLimits.C LIBS swfCaseIO)
# The particle-file reader's robustness (src/particles/particleIO.C) against damaged files.
swf_add_test(testParticleReader SOURCES testParticleReader.C LIBS swfParticles)
