# The grader's unit tests: metrics, assignment files, scoring, traces, the sandbox, and the
# example assignment graded end to end in every format.
pipette_add_test(grader_metrics_test SOURCES metrics_test.cpp LIBS pipette_grader)
pipette_add_test(grader_assignment_file_test SOURCES assignment_file_test.cpp LIBS pipette_grader)
pipette_add_test(grader_scoring_test SOURCES scoring_test.cpp trace_analysis_test.cpp LIBS pipette_grader)
pipette_add_test(grader_sandbox_test SOURCES sandbox_test.cpp LIBS pipette_grader)
pipette_add_test(grader_samples_test SOURCES grade_samples_test.cpp LIBS pipette_grader)
pipette_add_test(grader_batch_test SOURCES batch_test.cpp LIBS pipette_grader)
