foreach(dir
    utilities/preProcessing/blockParticles
    solvers/sphWaveFoam
    utilities/postProcessing/probeWaves
    utilities/postProcessing/waveEnergy)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
