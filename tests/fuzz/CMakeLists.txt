# libFuzzer targets: the dictionary parser (fuzzDictionary) and the particle-file
# reader (fuzzParticleReader), with AddressSanitizer and UndefinedBehaviorSanitizer.
#
# They need clang, so they are a project of their own (SWF_FUZZ), built apart from the
# g++ build:
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz
#   build/fuzz/fuzzDictionary -jobs=1 -max_total_time=600 CORPUS tutorials/*/system ...
# Inside the main build only the ctest entries are made: runFuzz.sh builds that project
# on demand into <build>/fuzz and runs each target for a fixed number of inputs; it skips
# (exit 77) when clang++ or libFuzzer is missing.

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(swfFuzz LANGUAGES CXX)
  option(SWF_FUZZ "Build the libFuzzer targets (clang++ only)" ON)
  if(NOT SWF_FUZZ)
    return()
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "the fuzz targets need clang++: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
  endif()
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)

  set(src ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
  # The library code gets coverage and sanitizers; the targets add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=fuzzer,address,undefined)

  add_library(fuzzCaseIO STATIC
    ${src}/caseIO/error.C ${src}/caseIO/dictionary.C ${src}/caseIO/dictionaryToken.C
    ${src}/caseIO/dictionaryLexer.C ${src}/caseIO/dictionaryParser.C ${src}/caseIO/dictionaryExpansion.C
    ${src}/caseIO/dictionaryConverter.C ${src}/caseIO/dictionaryWriter.C
    ${src}/caseIO/timeFolders.C ${src}/caseIO/atomicFile.C)
  target_include_directories(fuzzCaseIO PUBLIC ${src}/caseIO)

  add_executable(fuzzDictionary fuzzDictionary.C)
  target_link_libraries(fuzzDictionary PRIVATE fuzzCaseIO)

  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
  add_executable(fuzzParticleReader fuzzParticleReader.C ${src}/particles/particleIO.C ${src}/particles/particleSet.C)
  target_include_directories(fuzzParticleReader PRIVATE ${src}/particles)
  target_link_libraries(fuzzParticleReader PRIVATE fuzzCaseIO ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS fuzzParticleReader MODULES ${VTK_LIBRARIES})
  return()
endif()

# In the main build: ctest runs each target for a short fixed budget (about a minute in
# all, the first build of the fuzz project included).
foreach(target Dictionary ParticleReader)
  add_test(NAME fuzz${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runFuzz.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/fuzz fuzz${target})
  set_tests_properties(fuzz${target} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 RESOURCE_LOCK swfFuzzBuild)
endforeach()
