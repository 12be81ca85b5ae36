add_library(swfCaseIO STATIC error.C dictionary.C timeFolders.C argList.C threading.C atomicFile.C runTime.C)
target_include_directories(swfCaseIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swfCaseIO PUBLIC Boost::program_options PRIVATE OpenMP::OpenMP_CXX)
