find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE REQUIRED IMPORTED_TARGET sqlite3)  # the registry test reads the file as SQLite
coulomb_test(experiments_tests SOURCES explain_test.cpp replay_html_test.cpp train_test.cpp export_test.cpp run_registry_test.cpp sweep_test.cpp
  decision_audit_test.cpp worker_processes_test.cpp fault_schedule_test.cpp refbox_server_test.cpp served_stations_test.cpp LIBS coulomb_experiments nlohmann_json::nlohmann_json
  PkgConfig::SQLITE)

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
add_test(NAME replay_page_in_headless_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_in_chromium.sh ${coulomb_cli} ${configs})
add_test(NAME report_page_in_headless_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_in_chromium.sh ${coulomb_cli} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_report_of_a_folder_that_is_no_run
  COMMAND sh -c "mkdir -p not-a-run; ${coulomb_cli} report not-a-run --html never.html; echo exit=$?; test ! -e never.html && echo nothing-written")
set_tests_properties(cli_report_of_a_folder_that_is_no_run PROPERTIES
  PASS_REGULAR_EXPRESSION "coulomb: error: not-a-run/summary.json: [^\n]*\nexit=2\nnothing-written")
add_test(NAME render_replay_to_video COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_video.sh ${coulomb_cli} ${configs})
add_test(NAME cli_match_reports_score_and_writes_a_log
  COMMAND sh -c "${coulomb_cli} match --home ${configs}/teams/baseline.xml --away ${configs}/teams/keeper-only.xml --scene ${configs}/scenes/msl.xml --minutes 0.2 --log cli-match.jsonl && test -s cli-match.jsonl")
set_tests_properties(cli_match_reports_score_and_writes_a_log PROPERTIES PASS_REGULAR_EXPRESSION "baseline [0-9]+ : [0-9]+ keeper-only")
add_test(NAME cli_broken_scene_fails_with_file_and_line
  COMMAND sh -c "printf '<coulomb-scene format=\"1\" name=\"x\">\\n<robot mass=\"-2\"/>\\n</coulomb-scene>' > bad-scene.xml; ${coulomb_cli} match --home ${configs}/teams/baseline.xml --away ${configs}/teams/chaser.xml --scene bad-scene.xml --log never.jsonl; echo exit=$?; test ! -e never.jsonl && echo nothing-written")
set_tests_properties(cli_broken_scene_fails_with_file_and_line PROPERTIES
  PASS_REGULAR_EXPRESSION "bad-scene.xml:2: robot mass = -2.000000 is impossible.*exit=2.*nothing-written")
add_test(NAME cli_unknown_team_file_fails_with_its_name
  COMMAND sh -c "${coulomb_cli} match --home ${configs}/teams/nosuch.xml --away ${configs}/teams/chaser.xml; echo exit=$?")
set_tests_properties(cli_unknown_team_file_fails_with_its_name PROPERTIES
  PASS_REGULAR_EXPRESSION "nosuch.xml: cannot open: No such file or directory.*exit=2")
add_test(NAME cli_mdp_solve_json COMMAND ${coulomb_cli} mdp solve ${configs}/mdps/corridor.xml --json)
set_tests_properties(cli_mdp_solve_json PROPERTIES PASS_REGULAR_EXPRESSION "\"pi\": \\{[^}]*\"s0\": \"forward\"")
add_test(NAME cli_mdp_bad_probabilities_fail_with_file_and_line
  COMMAND sh -c "printf '<coulomb-mdp format=\"1\" name=\"x\">\\n<state name=\"a\"/><state name=\"b\" terminal=\"true\"/><action name=\"go\"/>\\n<transition from=\"a\" action=\"go\" to=\"b\" probability=\"0.4\"/>\\n</coulomb-mdp>' > bad-mdp.xml; ${coulomb_cli} mdp solve bad-mdp.xml; echo exit=$?")
set_tests_properties(cli_mdp_bad_probabilities_fail_with_file_and_line PROPERTIES
  PASS_REGULAR_EXPRESSION "bad-mdp.xml:3: probabilities of 'go' in state 'a' sum to 0.400000, not 1.*exit=2")
# The run registry: a logged match and an evaluation record themselves; coulomb runs lists,
# filters and shows them.
add_test(NAME cli_runs_list_what_ran
  COMMAND sh -c "rm -f runs-test.sqlite*; export COULOMB_REGISTRY=runs-test.sqlite; ${coulomb_cli} match --home ${configs}/teams/baseline.xml --away ${configs}/teams/keeper-only.xml --minutes 0.1 --seed 3 --log runs-match.jsonl --quiet && ${coulomb_cli} evaluate --candidate ${configs}/teams/baseline.xml --baseline ${configs}/teams/keeper-only.xml --matches 2 --minutes 0.1 > /dev/null && ${coulomb_cli} match --home ${configs}/teams/baseline.xml --away ${configs}/teams/keeper-only.xml --minutes 0.1 --quiet > /dev/null && ${coulomb_cli} runs && ${coulomb_cli} runs --kind match --json && ${coulomb_cli} runs show 2")
set_tests_properties(cli_runs_list_what_ran PROPERTIES
  PASS_REGULAR_EXPRESSION "1 +match +finished[^\n]*keeper-only.xml  ->  score [0-9]+:[0-9]+\n2 +evaluate +finished[^\n]*  ->  [0-9]+-[0-9]+-[0-9]+, mean [^\n]*\n\\[.*\"seeds\": \"3\".*run 2 \\(evaluate\\), finished")
add_test(NAME cli_runs_record_nothing_for_a_match_refused
  COMMAND sh -c "rm -f refused.sqlite*; COULOMB_REGISTRY=refused.sqlite ${coulomb_cli} match --home ${configs}/teams/baseline.xml --away ${configs}/teams/chaser.xml --minutes 0.1 --log no-such-folder/m.jsonl; echo exit=$?; test ! -e refused.sqlite && echo no-registry; ${coulomb_cli} runs --registry refused.sqlite; echo exit=$?")
set_tests_properties(cli_runs_record_nothing_for_a_match_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "exit=[12]\nno-registry\ncoulomb: error: refused.sqlite: no registry here[^\n]*\nexit=1")
add_test(NAME cli_evaluate_paired_seeds
  COMMAND ${coulomb_cli} evaluate --candidate ${configs}/teams/baseline.xml --baseline ${configs}/teams/keeper-only.xml
    --scene ${configs}/scenes/msl.xml --matches 2 --jobs 2 --minutes 0.2 --csv evaluate.csv)
set_tests_properties(cli_evaluate_paired_seeds PROPERTIES
  PASS_REGULAR_EXPRESSION "2 matches of 0.2 min.*wins [0-9]+  draws [0-9]+  losses [0-9]+.*95% bootstrap interval.*sign test over seeds: [0-9]+ won, [0-9]+ lost, p =")
add_test(NAME cli_evaluate_league
  COMMAND ${coulomb_cli} evaluate --league ${configs}/teams/baseline.xml ${configs}/teams/chaser.xml ${configs}/teams/keeper-only.xml
    --scene ${configs}/scenes/msl.xml --matches 2 --minutes 0.1)
set_tests_properties(cli_evaluate_league PROPERTIES PASS_REGULAR_EXPRESSION "league: 3 teams.*BT \\(Elo\\)")
add_test(NAME cli_evaluate_odd_matches_is_refused
  COMMAND sh -c "${coulomb_cli} evaluate --candidate ${configs}/teams/baseline.xml --baseline ${configs}/teams/chaser.xml --matches 3; echo exit=$?")
set_tests_properties(cli_evaluate_odd_matches_is_refused PROPERTIES PASS_REGULAR_EXPRESSION "must be even.*exit=2")

# Command-line errors: one line, exit 2, whatever the kind (CLI11's own codes are 100 and up).
add_test(NAME cli_version COMMAND ${coulomb_cli} --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^coulomb [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli_bad_arguments_exit_2 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh ${coulomb_cli} ${configs})
set_tests_properties(cli_bad_arguments_exit_2 PROPERTIES PASS_REGULAR_EXPRESSION "all 10 bad calls: exit 2, one line"
  FAIL_REGULAR_EXPRESSION "BAD:")
add_test(NAME cli_help_shows_defaults COMMAND ${coulomb_cli} evaluate --help)
set_tests_properties(cli_help_shows_defaults PROPERTIES PASS_REGULAR_EXPRESSION "--jobs[^\n]*=[0-9]|--jobs[^\n]*default")
add_test(NAME cli_default_paths_from_any_folder
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default_paths.sh ${CMAKE_BINARY_DIR} ${coulomb_cli} ${configs})
set_tests_properties(cli_default_paths_from_any_folder PROPERTIES RESOURCE_LOCK cmake_install)
# Every shipped file kind mutated ~15 ways (bad_input_campaign.py): exit 2, one error line
# naming the file, nothing on stdout, nothing written.
add_test(NAME bad_input_campaign
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_campaign.py ${coulomb_cli} ${configs})
# Every shipped and reference XML file validates against its schema (xmllint), and the
# schemas reject broken copies of them.
add_test(NAME schemas_validate_every_shipped_file
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/schemas.sh ${configs} ${PROJECT_SOURCE_DIR}/results/reference)
# coulomb check: every shipped file is ok; a bad one gets every schema problem, one line each.
add_test(NAME cli_check_shipped_files
  COMMAND ${coulomb_cli} check ${configs}/teams/baseline.xml ${configs}/teams/chaser.xml ${configs}/trees/baseline.xml
          ${configs}/snapshots/ball-held-shot.xml ${configs}/scenes/msl.xml ${configs}/experiments/cmaes-vs-baseline.xml
          ${configs}/mdps/corridor.xml --team ${configs}/teams/baseline.xml)
add_test(NAME cli_check_reports_every_problem
  COMMAND sh -c "sed -e 's|<coulomb-team format=\"1\"|<coulomb-team format=\"1\" colour=\"x\"|' -e 's|<psi |<bogus/><psi |' ${configs}/teams/baseline.xml > check-bad-team.xml; ${coulomb_cli} check check-bad-team.xml ${configs}/scenes/msl.xml; echo exit=$?")
set_tests_properties(cli_check_reports_every_problem PROPERTIES
  PASS_REGULAR_EXPRESSION "coulomb: error: check-bad-team.xml:[0-9]+: [^\n]*'colour'[^\n]*\ncoulomb: error: check-bad-team.xml:[0-9]+: [^\n]*'bogus'.*msl.xml: ok \\(scene\\)\nexit=2")
if(COULOMB_MPI)
  add_test(NAME mpi_ranks_write_what_one_process_writes
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_matches.sh ${coulomb_cli} ${configs})
  add_test(NAME mpi_run_with_a_killed_rank_resumes_to_the_same_files
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_rank_killed.sh ${coulomb_cli} ${configs})
endif()
add_test(NAME sweep_trains_seeds_evaluates_and_resumes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh ${coulomb_cli} ${configs})

# The simulator over the wire: ten coulomb-robot processes stepped in lockstep by coulomb serve
# write the in-process match's replay log, byte for byte.
add_test(NAME serve_lockstep_writes_the_in_process_log
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_lockstep.sh ${coulomb_cli} $<TARGET_FILE:coulomb-robot> ${configs}
    ${PROJECT_SOURCE_DIR}/experiments/scripts)
set_tests_properties(serve_lockstep_writes_the_in_process_log PROPERTIES TIMEOUT 300 PROCESSORS 2)
# A fault the robots in other processes cannot take is refused before anything is written.
add_test(NAME cli_serve_refuses_what_remote_robots_cannot_take
  COMMAND sh -c "rm -rf serve-refused; COULOMB_REGISTRY=off ${coulomb_cli} serve --home ${configs}/teams/baseline.xml --away ${configs}/teams/chaser.xml --robots serve-refused --fault exception:m1:Decision:1-2; echo exit=$?; test ! -e serve-refused && echo nothing-written")
set_tests_properties(cli_serve_refuses_what_remote_robots_cannot_take PROPERTIES
  PASS_REGULAR_EXPRESSION "coulomb: error: robots in other processes take no exception.*exit=2.*nothing-written")
add_test(NAME serve_robot_killed_resumes_from_its_checkpoint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_robot_killed.sh ${coulomb_cli} $<TARGET_FILE:coulomb-robot> ${configs}
    ${PROJECT_SOURCE_DIR}/experiments/scripts)
set_tests_properties(serve_robot_killed_resumes_from_its_checkpoint PROPERTIES TIMEOUT 300 PROCESSORS 2)
# Real time (1x): the robots on their own clocks, serve a cycle every period of wall time.
add_test(NAME serve_realtime_plays_on_the_robots_own_clocks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_realtime.sh ${coulomb_cli} $<TARGET_FILE:coulomb-robot> ${configs}
    ${PROJECT_SOURCE_DIR}/experiments/scripts)
set_tests_properties(serve_realtime_plays_on_the_robots_own_clocks PROPERTIES TIMEOUT 120 PROCESSORS 2)

# coulomb audit: the same decisions judged the same way in one process and in two; bad input
# writes nothing.
add_test(NAME cli_audit_is_the_same_with_one_or_two_jobs
  COMMAND sh -c "rm -rf audit1 audit2; for j in 1 2; do ${coulomb_cli} audit --team ${configs}/teams/baseline.xml --opponent ${configs}/teams/chaser.xml --scene ${configs}/scenes/msl.xml --matches 2 --decisions 3 --minutes 0.5 --horizon 1 --noise-seeds 2 --seed 5 --jobs $j --out audit$j || exit 1; done; cmp audit1/decisions.csv audit2/decisions.csv && cmp audit1/alternatives.csv audit2/alternatives.csv && test -s audit1/index.html && test $(wc -l < audit1/decisions.csv) -eq 4 && echo same")
set_tests_properties(cli_audit_is_the_same_with_one_or_two_jobs PROPERTIES PASS_REGULAR_EXPRESSION "audited 3 decisions.*same")
add_test(NAME cli_audit_of_a_missing_team_writes_nothing
  COMMAND sh -c "rm -rf never-audited; ${coulomb_cli} audit --team ${configs}/teams/nosuch.xml --opponent ${configs}/teams/chaser.xml --out never-audited; echo exit=$?; test ! -e never-audited && echo nothing-written")
set_tests_properties(cli_audit_of_a_missing_team_writes_nothing PROPERTIES
  PASS_REGULAR_EXPRESSION "nosuch.xml: cannot open: No such file or directory.*exit=2.*nothing-written")
add_test(NAME cli_thesis_fig6_2_short_budget
  COMMAND sh -c "rm -rf thesis-short; ${coulomb_cli} thesis fig6.2 --budget short --jobs 2 --out thesis-short || exit 1; test $(wc -l < thesis-short/fig6.2/fig6.2.csv) -eq 2 && grep -q '^| baseline (`baseline/`) | 4 |' thesis-short/fig6.2/README.md && test -s thesis-short/fig6.2/baseline/index.html && echo written")
set_tests_properties(cli_thesis_fig6_2_short_budget PROPERTIES PASS_REGULAR_EXPRESSION "fig6.2: thesis-short/fig6.2/.*written")
add_test(NAME cli_thesis_unknown_figure_is_refused
  COMMAND sh -c "${coulomb_cli} thesis fig9.9 --out never-thesis; echo exit=$?; test ! -e never-thesis && echo nothing-written")
set_tests_properties(cli_thesis_unknown_figure_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "coulomb: error: coulomb thesis regenerates fig3.3, fig3.4, fig6.1, fig6.2 or all, not 'fig9.9'.*exit=2.*nothing-written")
# 4 world models x 3 tasks x 2 dropout rates x 3 seeds, and every cell in the summary.
add_test(NAME cli_thesis_fig3_3_short_budget
  COMMAND sh -c "rm -rf thesis-short33; ${coulomb_cli} thesis fig3.3 --budget short --jobs 2 --out thesis-short33 || exit 1; test $(wc -l < thesis-short33/fig3.3/drills.csv) -eq 73 && test $(wc -l < thesis-short33/fig3.3/summary.csv) -eq 25 && grep -q '^| go-to-position | 30 % |' thesis-short33/fig3.3/README.md && echo written")
set_tests_properties(cli_thesis_fig3_3_short_budget PROPERTIES PASS_REGULAR_EXPRESSION "fig3.3: 72 drills .*written")
add_test(NAME cli_thesis_fig3_4_short_budget
  COMMAND sh -c "rm -rf thesis-short34; ${coulomb_cli} thesis fig3.4 --budget short --out thesis-short34 || exit 1; test $(wc -l < thesis-short34/fig3.4/fig3.4.csv) -eq 9 && grep -q '^particle-filter,0.30,' thesis-short34/fig3.4/fig3.4.csv && echo written")
set_tests_properties(cli_thesis_fig3_4_short_budget PROPERTIES PASS_REGULAR_EXPRESSION "fig3.4: 9[0-9][0-9] frames per dropout rate.*written")
add_test(NAME cli_thesis_fig6_1_short_budget
  COMMAND sh -c "rm -rf thesis-short61; ${coulomb_cli} thesis fig6.1 --budget short --jobs 2 --out thesis-short61 || exit 1; grep -q '^power-failure,1,1,1,0,0,' thesis-short61/fig6.1/table.csv && test $(wc -l < thesis-short61/fig6.1/per-minute.csv) -eq 3 && grep -q 'Crashes: 1 power failure' thesis-short61/fig6.1/README.md && echo written")
set_tests_properties(cli_thesis_fig6_1_short_budget PROPERTIES PASS_REGULAR_EXPRESSION "fig6.1: 4[0-9] faults injected in 2 matches.*written")
