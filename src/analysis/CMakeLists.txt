# Signal analysis of gauge series: spectra, zero crossings, reflection, windows.
# Pure numerics, no particles.
add_library(swfAnalysis STATIC windowedDtft.C spectrum.C resample.C zeroCrossing.C reflection.C window.C
            waveSpectrum.C bandPass.C)
target_include_directories(swfAnalysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swfAnalysis PUBLIC PkgConfig::FFTW3)
