whirl_test(pipeline_tests
  SOURCES cache_test.cpp strike_trace_test.cpp map_stage_test.cpp transient_stage_test.cpp work_estimate_test.cpp cache_schema_test.cpp
  LIBS whirl_report)
