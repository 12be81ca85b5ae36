add_executable(blockParticles blockParticles.C regions.C)
target_link_libraries(blockParticles PRIVATE swfParticles)
