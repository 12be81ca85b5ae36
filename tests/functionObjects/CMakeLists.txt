# Function objects' own definitions, on particle sets built by hand.
swf_add_test(testFunctionObjects SOURCES testWaveBreaking.C LIBS swfFunctionObjects)
