# Function objects' own definitions, on particle sets built by hand.
swf_add_test(testFunctionObjects SOURCES testWaveBreaking.C LIBS swfFunctionObjects)
# Measurements of the waves and the wavemaker: bodyGap on known gaps, the gauge on Airy particles.
swf_add_test(testMeasurements SOURCES testBodyGap.C testAiryGauge.C LIBS swfFunctionObjects)
