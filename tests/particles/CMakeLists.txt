swf_add_test(testParticleIO SOURCES testParticleIO.C LIBS swfParticles)
