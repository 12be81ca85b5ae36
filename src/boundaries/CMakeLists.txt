add_library(swfBoundaries STATIC bodyMotion.C wavemaker.C flapWavemaker.C pistonWavemaker.C wavemakers.C)
target_include_directories(swfBoundaries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swfBoundaries PUBLIC swfParticles swfWaves OpenMP::OpenMP_CXX)
