swf_add_test(testParticleIO SOURCES testParticleIO.C LIBS swfParticles)

# ParaView's side of the file format: VTK's own Python reader opens the case that
# ParticleIO.writesCaseForVtkReader writes (run here as a fixture, since the names
# gtest_discover_tests gives are only known at test time).
add_test(NAME particleIO_writeCase
         COMMAND testParticleIO --gtest_filter=ParticleIO.writesCaseForVtkReader)
set_tests_properties(particleIO_writeCase PROPERTIES
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} FIXTURES_SETUP particleIOcase)
add_test(NAME particleIO_vtkReader
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readWithVtk.py ${PROJECT_BINARY_DIR}/tests/particleIOcase)
set_tests_properties(particleIO_vtkReader PROPERTIES FIXTURES_REQUIRED particleIOcase)

swf_add_test(testCellList SOURCES testCellList.C LIBS swfParticles)
