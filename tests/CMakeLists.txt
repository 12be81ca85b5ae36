include(GoogleTest)

# swf_add_test(<name> SOURCES a.C b.C LIBS lib...)
# One GoogleTest binary per library concept; tests are discovered individually.
function(swf_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)    # testTools.H
  target_compile_definitions(${name} PRIVATE
    SWF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir caseIO waves analysis particles sph boundaries functionObjects blockParticles applications cases parallel fuzz badInput docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
