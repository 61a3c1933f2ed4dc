find_package(nlohmann_json 3 REQUIRED)
coulomb_test(experiments_tests SOURCES explain_test.cpp LIBS coulomb_experiments nlohmann_json::nlohmann_json)

# The command line itself: exit codes and the one-line error for bad input.
set(coulomb_cli $<TARGET_FILE:coulomb>)
set(configs ${PROJECT_SOURCE_DIR}/configs)
add_test(NAME cli_explain_text COMMAND ${coulomb_cli} explain --team ${configs}/teams/baseline.xml
  --snapshot ${configs}/snapshots/free-ball-attack.xml)
set_tests_properties(cli_explain_text PROPERTIES PASS_REGULAR_EXPRESSION "local GotoBall")
add_test(NAME cli_tree_dot COMMAND ${coulomb_cli} tree --team ${configs}/teams/baseline.xml)
set_tests_properties(cli_tree_dot PROPERTIES PASS_REGULAR_EXPRESSION "digraph \"baseline\"")
add_test(NAME cli_bad_snapshot_fails_with_file_and_line
  COMMAND sh -c "printf '<coulomb-snapshot format=\"1\" name=\"x\">\\n<game referee=\"Start\" strategy=\"Attack\"/>\\n<vision><object id=\"Ball\" distance=\"NaN\" angle=\"0\"/></vision></coulomb-snapshot>' > bad-snapshot.xml; ${coulomb_cli} explain --team ${configs}/teams/baseline.xml --snapshot bad-snapshot.xml; echo exit=$?")
set_tests_properties(cli_bad_snapshot_fails_with_file_and_line PROPERTIES
  PASS_REGULAR_EXPRESSION "coulomb: error: bad-snapshot.xml:3: 'distance' must be finite.*exit=2")
