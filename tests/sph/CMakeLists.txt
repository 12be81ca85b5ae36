swf_add_test(testSph
  SOURCES testKernel.C testEquationOfState.C testGradientCorrection.C testDensityFilter.C
          testFreeSurface.C testShifting.C testSphSchemes.C testFlapWavemaker.C
          testGradientFactors.C testForces.C testTimeIntegration.C testStages.C
          testAdamiWall.C testArtificialViscosity.C testWallDensityClamp.C testMassRule.C
          testWendlandForces.C testDensityDiffusion.C testMdbcWall.C testWallsAndBodies.C
  LIBS swfSph)

# tests/CMakeLists.txt does not list blockParticles among its folders (yet): add the
# blockParticles tests from here. The guard at the top of tests/blockParticles/CMakeLists.txt
# makes this harmless once tests/CMakeLists.txt adds that folder itself.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../blockParticles/CMakeLists.txt AND NOT TARGET testBlockParticles)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../blockParticles ${CMAKE_CURRENT_BINARY_DIR}/blockParticlesTests)
endif()
