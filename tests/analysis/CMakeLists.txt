swf_add_test(testAnalysis
  SOURCES testSpectrum.C testResample.C testZeroCrossing.C testReflection.C testWindow.C testWaveSpectrum.C
  LIBS swfAnalysis swfWaves)
