add_executable(sphWaveFoam sphWaveFoam.C progressLog.C)
target_link_libraries(sphWaveFoam PRIVATE swfFunctionObjects)
