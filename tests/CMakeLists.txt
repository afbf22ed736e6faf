find_package(GTest REQUIRED)
include(GoogleTest)

function(carrot_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE carrot_stack carrot_bench_lib carrot_eval carrot_data carrot_train GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

carrot_test(core_test core/base64_test.cc)
carrot_test(world_test world/geometry_test.cc world/scenario_io_test.cc world/generator_test.cc)
carrot_test(perception_test perception/occupancy_grid_test.cc)
carrot_test(lip_test lip/lip_model_test.cc)
carrot_test(mpc_test mpc/lmpc_test.cc mpc/nmpc_test.cc)
target_compile_definitions(mpc_test PRIVATE CARROT_MPC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/mpc/data")
carrot_test(rl_test rl/reward_test.cc)
carrot_test(sim_test sim/episode_test.cc sim/navigation_env_test.cc)
carrot_test(planners_test planners/rrt_expert_test.cc)
carrot_test(stack_test stack/registry_test.cc)
target_link_libraries(sim_test PRIVATE nlohmann_json::nlohmann_json)
carrot_test(eval_test eval/metrics_test.cc eval/evaluation_test.cc eval/robustness_test.cc)
target_link_libraries(eval_test PRIVATE nlohmann_json::nlohmann_json)
carrot_test(data_test data/demonstrations_test.cc)
# The dataset tests write what only a corrupt file holds, with HDF5 itself.
target_include_directories(data_test PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(data_test PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
carrot_test(learn_test learn/learn_test.cc learn/loader_test.cc)
target_compile_definitions(learn_test PRIVATE CARROT_LEARN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/learn/data")
target_link_libraries(learn_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(learn_test PRIVATE -Wno-unused-parameter)
carrot_test(cli_test cli/cli_test.cc)
target_compile_definitions(cli_test PRIVATE CARROT_BINARY="$<TARGET_FILE:carrot>")
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test carrot)
carrot_test(body_test body/mujoco_walker_test.cc body/walker_config_test.cc)
target_link_libraries(body_test PRIVATE ${LODEPNG_LIBRARY})

# scripts/fuzz.sh's sorting of artifacts (carrot's, third-party, unreproduced), on fake reports.
add_test(NAME Scripts.fuzz_classify COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/fuzz_classify_test.sh)
set_tests_properties(Scripts.fuzz_classify PROPERTIES PASS_REGULAR_EXPRESSION "all cases passed")

if(CARROT_BUILD_PYTHON)
  # The Python package with Debian's interpreter, run from outside the repository root
  # (docs/python.md). One ctest entry per unittest case class, so ctest -j spreads them.
  foreach(case test_env.ResetAndStep test_env.FullBodyWalker test_env.ScenariosAndErrors test_env.Spaces
               test_vector_and_planners.VectorEnvAutoreset test_vector_and_planners.PlannersAndPolicies
               test_export.TorchScriptExport test_export.OnnxExport test_examples.SpeedCap test_examples.CompareRuns
               test_examples.DemoCoverage test_examples.Stands test_examples.RolloutHeadroom
               test_examples.GuidedCorrections test_examples.TurnGain)
    add_test(NAME Python.${case} COMMAND ${CARROT_PYTHON_EXECUTABLE} -m unittest -v ${case}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${case} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CARROT_BINARY=$<TARGET_FILE:carrot>")
  endforeach()
endif()

if(CARROT_BUILD_PYTHON)
  # The examples and the Python bench stay runnable (short budgets; the figures are in docs/python.md).
  add_test(NAME Python.example_train_ppo
           COMMAND ${CARROT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/train_ppo.py --steps 2048)
  add_test(NAME Python.example_evaluate_policy
           COMMAND ${CARROT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/evaluate_policy.py --suite unseen
                   --out ${CMAKE_CURRENT_BINARY_DIR}/example_episode.png)
  add_test(NAME Python.example_ablate_inputs
           COMMAND ${CARROT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/ablate_inputs.py --suite unseen
                   --hold omega,d_c_prev,phi_c_prev)
  add_test(NAME Python.bench_env_steps
           COMMAND ${CARROT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_env_bench.py --steps 200 --vector-steps 20)
  set_tests_properties(Python.example_train_ppo Python.example_evaluate_policy Python.example_ablate_inputs
                       Python.bench_env_steps PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  set_tests_properties(Python.example_train_ppo PROPERTIES PASS_REGULAR_EXPRESSION "done: 2048 env steps")
  set_tests_properties(Python.example_evaluate_policy PROPERTIES PASS_REGULAR_EXPRESSION "successes.*wrote")
  # The committed policy solves all 25 unseen scenarios (as in the README's table), then the ablated run.
  set_tests_properties(Python.example_ablate_inputs PROPERTIES PASS_REGULAR_EXPRESSION
                       "unseen, as observed: 25/25 successes.*failed: none\n.*holding omega,d_c_prev,phi_c_prev at 0: [0-9]+/25")
  set_tests_properties(Python.bench_env_steps PROPERTIES PASS_REGULAR_EXPRESSION "VectorEnv\\(8\\) C\\+\\+")
endif()

if(CARROT_BUILD_VIEWER)
  # The viewer in Debian's Chromium (headless, playwright-core from viewer/node_modules): an
  # evaluation of five methods on tests/viewer/scenarios.yaml, its viewer page, then the browser
  # test (readouts against the traces, scrubbing, pickers, opening time, fps, a damaged page).
  set(VIEWER_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  add_test(NAME Viewer.evaluation
           COMMAND $<TARGET_FILE:carrot> evaluate --suite ${CMAKE_CURRENT_SOURCE_DIR}/viewer/scenarios.yaml
                   --methods lmpc,rrt-lmpc,sac-demo,sac,ppo --trials 1 --no-figures --quiet
                   --out ${VIEWER_TEST_DIR}/evaluation)
  set_tests_properties(Viewer.evaluation PROPERTIES FIXTURES_SETUP viewer_evaluation)
  add_test(NAME Viewer.browser
           COMMAND ${CARROT_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/viewer_test.mjs
                   ${VIEWER_TEST_DIR}/evaluation/viewer-scenarios.html ${VIEWER_TEST_DIR}/evaluation/traces
                   ${VIEWER_TEST_DIR}/screenshots
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer)
  # It measures the opening time and frame rate (printed, not checked): alone on the machine.
  set_tests_properties(Viewer.browser PROPERTIES FIXTURES_REQUIRED viewer_evaluation TIMEOUT 180 RUN_SERIAL TRUE)
  # MuJoCo episodes: the page adds the 3-D view of the biped.
  add_test(NAME Viewer.mujoco_run
           COMMAND $<TARGET_FILE:carrot> run --planner lmpc --walker mujoco
                   --scenario ${CMAKE_CURRENT_SOURCE_DIR}/viewer/scenarios.yaml --trace-dt 0.05
                   --out ${VIEWER_TEST_DIR}/mujoco)
  add_test(NAME Viewer.mujoco_page COMMAND $<TARGET_FILE:carrot> view ${VIEWER_TEST_DIR}/mujoco)
  set_tests_properties(Viewer.mujoco_run PROPERTIES FIXTURES_SETUP viewer_mujoco_run)
  set_tests_properties(Viewer.mujoco_page PROPERTIES FIXTURES_REQUIRED viewer_mujoco_run FIXTURES_SETUP viewer_mujoco)
  add_test(NAME Viewer.mujoco_browser
           COMMAND ${CARROT_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/viewer_test.mjs
                   ${VIEWER_TEST_DIR}/mujoco/viewer.html ${VIEWER_TEST_DIR}/mujoco ${VIEWER_TEST_DIR}/screenshots-mujoco
                   --expect-3d 1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer)
  set_tests_properties(Viewer.mujoco_browser PROPERTIES FIXTURES_REQUIRED viewer_mujoco TIMEOUT 180 RUN_SERIAL TRUE)
endif()
