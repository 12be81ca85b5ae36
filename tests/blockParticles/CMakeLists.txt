# Added from tests/sph/CMakeLists.txt until tests/CMakeLists.txt lists this folder:
# whichever comes second returns here.
if(TARGET testBlockParticles)
  return()
endif()

# The tests run the real executable on small cases in temporary folders.
swf_add_test(testBlockParticles SOURCES testBlockParticles.C LIBS swfParticles)
target_compile_definitions(testBlockParticles PRIVATE
  SWF_BLOCKPARTICLES_EXE="$<TARGET_FILE:blockParticles>"
  SWF_MAKECASE_FLAPTANK="${PROJECT_SOURCE_DIR}/tutorials/flapWaveTank/makeCase")
add_dependencies(testBlockParticles blockParticles)
