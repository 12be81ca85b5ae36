swf_add_test(testWaves
  SOURCES testDispersion.C testTransfer.C testStokes.C testWaveLimits.C
  LIBS swfWaves)
