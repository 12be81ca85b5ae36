add_library(swfCaseIO STATIC error.C
  dictionary.C dictionaryToken.C dictionaryLexer.C dictionaryParser.C dictionaryExpansion.C
  dictionaryConverter.C dictionaryWriter.C
  timeFolders.C argList.C threading.C adaptiveThreads.C atomicFile.C runTime.C)
target_include_directories(swfCaseIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swfCaseIO PUBLIC Boost::program_options PRIVATE OpenMP::OpenMP_CXX)
