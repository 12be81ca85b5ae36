swf_add_test(testDictionary SOURCES testDictionary.C LIBS swfCaseIO)
swf_add_test(testTimeFolders SOURCES testTimeFolders.C LIBS swfCaseIO)
