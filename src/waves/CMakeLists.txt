# Linear and second-order wave theory: pure numerics, no dependencies.
add_library(swfWaves STATIC dispersion.C wavemakerTransfer.C stokes.C waveLimits.C)
target_include_directories(swfWaves PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
