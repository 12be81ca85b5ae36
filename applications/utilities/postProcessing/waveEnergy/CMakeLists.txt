# The analysis steps as a library, so tests/applications can call them directly.
add_library(swfWaveEnergy STATIC elevationTable.C waveTank.C waveAnalysis.C particleEnergy.C optionChecks.C
            irregularAnalysis.C)
target_include_directories(swfWaveEnergy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swfWaveEnergy PUBLIC swfAnalysis swfWaves swfParticles swfFunctionObjects)
target_compile_definitions(swfWaveEnergy PRIVATE SWF_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plotWaves.py")

add_executable(waveEnergy waveEnergy.C)
target_link_libraries(waveEnergy PRIVATE swfWaveEnergy swfAnalysis swfWaves swfParticles swfFunctionObjects)
