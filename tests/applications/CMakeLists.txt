# Tests of the post-processing applications (probeWaves, waveEnergy). The gtest binary
# runs the built applications from ${PROJECT_BINARY_DIR}/bin, so it depends on them.
swf_add_test(testPostProcessing
  SOURCES testWaveEnergy.C testProbeWaves.C testParticleEnergy.C testPipelineCase.C
  LIBS swfWaveEnergy swfAnalysis swfWaves swfParticles swfFunctionObjects)
target_include_directories(testPostProcessing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(testPostProcessing probeWaves waveEnergy)

# probeWaves -stdout | waveEnergy - against the two-step route, on a linear-wave case that
# the fixture writes.
add_test(NAME applications_writePipelineCase
         COMMAND testPostProcessing --gtest_filter=PipelineCase.writesALinearWaveCase)
set_tests_properties(applications_writePipelineCase PROPERTIES
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} FIXTURES_SETUP postProcessingPipelineCase
  ENVIRONMENT SWF_PIPELINE_CASE=${PROJECT_BINARY_DIR}/tests/applications/pipelineCase)
add_test(NAME applications_pipeline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_BINARY_DIR}/tests/applications/pipelineCase)
set_tests_properties(applications_pipeline PROPERTIES FIXTURES_REQUIRED postProcessingPipelineCase)
