# One static library per concept folder; dependencies flow downwards:
#   caseIO <- particles <- sph <- boundaries <- functionObjects
# waves and analysis are plain numerics that know nothing of particles.
foreach(dir caseIO waves analysis particles boundaries sph functionObjects)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
