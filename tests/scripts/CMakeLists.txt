# The set-up script's checks: every file the build and the tests read from the system comes from
# a Debian package scripts/setup.sh installs (scripts/check-dependencies.sh on this build), and
# that check fails, naming the package, when one is taken off the list (check_dependencies_test.sh).
add_test(NAME dependencies_installed_by_setup
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-dependencies.sh --build ${CMAKE_BINARY_DIR})
add_test(NAME dependency_check_catches_missing_packages
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dependencies_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(dependencies_installed_by_setup dependency_check_catches_missing_packages
  PROPERTIES LABELS setup TIMEOUT 600)

# The hostile corpus (tests/inputs/hostile/, docs/errors.md) through every command of `pipette`.
add_test(NAME hostile_corpus
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_corpus_test.sh $<TARGET_FILE:pipette> ${CMAKE_SOURCE_DIR})
set_tests_properties(hostile_corpus PROPERTIES LABELS robustness TIMEOUT 1200)
