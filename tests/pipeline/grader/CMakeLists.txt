# The grader's unit tests: metrics, assignment files, scoring, platform outputs, batches.
pipette_add_test(grader_metrics_test SOURCES metrics_test.cpp LIBS pipette_grader)
