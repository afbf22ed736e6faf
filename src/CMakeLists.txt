# One static library per module keeps heavy dependencies behind their module.
configure_file(carrot/core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/carrot/core/version.h)

add_library(carrot_core STATIC
  carrot/core/status.cc
  carrot/core/angles.cc
  carrot/core/atomic_file.cc
  carrot/core/thread_pool.cc
  carrot/core/machine.cc
  carrot/core/data_path.cc
  carrot/core/base64.cc)
target_include_directories(carrot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(carrot_core PUBLIC Eigen3::Eigen Threads::Threads)

# yaml-cpp readers shared by the scenario and walker configuration files.
add_library(carrot_yaml STATIC
  carrot/core/yaml_fields.cc)
target_link_libraries(carrot_yaml PUBLIC carrot_core yaml-cpp)

add_library(carrot_world STATIC
  carrot/world/geometry.cc
  carrot/world/scenario.cc
  carrot/world/scenario_io.cc
  carrot/world/generator.cc)
target_link_libraries(carrot_world PUBLIC carrot_core carrot_yaml)
# GCC 12 reports false positives inside std::variant moves and Boost.Geometry here.
target_compile_options(carrot_world PRIVATE "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized;-Wno-restrict>")

add_library(carrot_perception STATIC
  carrot/perception/occupancy_grid.cc)
target_link_libraries(carrot_perception PUBLIC carrot_world)

add_library(carrot_lip STATIC
  carrot/lip/lip_model.cc)
target_link_libraries(carrot_lip PUBLIC carrot_core)

add_library(carrot_mpc STATIC
  carrot/mpc/lmpc.cc
  carrot/mpc/nmpc.cc
  carrot/mpc/qp_problem.cc
  carrot/mpc/alglib_qp.cc
  carrot/mpc/active_set_shortcut.cc
  carrot/mpc/ipopt_qp.cc
  carrot/mpc/ipopt_dense.cc)
target_include_directories(carrot_mpc PRIVATE ${ALGLIB_INCLUDE_DIRS})
target_link_libraries(carrot_mpc PUBLIC carrot_lip carrot_world PRIVATE ${ALGLIB_LIB} PkgConfig::IPOPT)

add_library(carrot_rl_reward STATIC
  carrot/rl/reward.cc)
target_link_libraries(carrot_rl_reward PUBLIC carrot_world)

add_library(carrot_sim STATIC
  carrot/sim/lip_walker.cc
  carrot/planners/subgoal_planner.cc  # the subgoal interface the env steps with
  carrot/sim/navigation_env.cc
  carrot/sim/env_batch.cc
  carrot/sim/episode.cc
  carrot/sim/trajectory_io.cc)
target_link_libraries(carrot_sim PUBLIC carrot_mpc carrot_perception carrot_rl_reward PRIVATE nlohmann_json::nlohmann_json)

# HDF5 stays behind the dataset module.
add_library(carrot_dataset STATIC
  carrot/data/demonstrations.cc)
target_include_directories(carrot_dataset PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(carrot_dataset PRIVATE ${HDF5_DEFINITIONS} ${HDF5_CXX_DEFINITIONS})
target_link_libraries(carrot_dataset PUBLIC carrot_sim PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})

# LibTorch stays behind the learning modules: their public headers (policy.h, trainer.h,
# config.h) do not include it.
add_library(carrot_learn STATIC
  carrot/learn/networks.cc
  carrot/learn/squashed_gaussian.cc
  carrot/learn/replay.cc
  carrot/learn/max_pool.cc
  carrot/learn/sac.cc
  carrot/learn/sac_fast.cc
  carrot/learn/ppo.cc
  carrot/learn/policy.cc
  carrot/learn/policy_export.cc
  carrot/learn/stored_tensors.cc)
# carrot_planners: a guided policy's planner runs the RRT expert as its guide (learn/policy.cc).
target_link_libraries(carrot_learn PUBLIC carrot_dataset carrot_planners ${TORCH_LIBRARIES}
                      PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# LibTorch's headers trip GCC 12's -Wextra in many places.
target_compile_options(carrot_learn PRIVATE -Wno-unused-parameter ${CARROT_TORCH_CLANG_FIX})

# MuJoCo (and OSMesa for offscreen frames) stays behind the full-body walker.
set(CARROT_BIPED_MODEL ${PROJECT_SOURCE_DIR}/models/biped.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CARROT_BIPED_MODEL})
file(READ ${CARROT_BIPED_MODEL} CARROT_BIPED_MODEL_TEXT)
configure_file(carrot/body/biped_model.cc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/carrot/body/biped_model.cc @ONLY)
# The walker settings file reader needs neither MuJoCo nor the simulator (only their parameter
# structs), so its fuzz harness links it alone.
add_library(carrot_walker_config STATIC
  carrot/body/walker_config.cc)
target_link_libraries(carrot_walker_config PUBLIC carrot_yaml carrot_lip)
add_library(carrot_body STATIC
  carrot/body/mujoco_walker.cc
  carrot/body/body_poses.cc
  carrot/body/gait_check.cc
  carrot/body/offscreen.cc
  ${CMAKE_CURRENT_BINARY_DIR}/generated/carrot/body/biped_model.cc)
target_link_libraries(carrot_body PUBLIC carrot_sim carrot_mpc carrot_walker_config PRIVATE carrot_yaml mujoco::mujoco PkgConfig::OSMESA ${LODEPNG_LIBRARY})

# OMPL stays behind the expert: only rrt_expert.cc sees its headers.
add_library(carrot_planners STATIC
  carrot/planners/goal_direct.cc
  carrot/planners/rrt_expert.cc)
target_include_directories(carrot_planners PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(carrot_planners PUBLIC carrot_sim PRIVATE ${OMPL_LIBRARIES})

add_library(carrot_data STATIC
  carrot/data/collect.cc)
target_link_libraries(carrot_data PUBLIC carrot_planners carrot_dataset)

# The checkpoint part every trainer shares, apart so its fuzz harness needs no planner.
add_library(carrot_train_common STATIC
  carrot/train/run_common.cc)
target_link_libraries(carrot_train_common PUBLIC carrot_learn PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(carrot_train_common PRIVATE -Wno-unused-parameter ${CARROT_TORCH_CLANG_FIX})

add_library(carrot_train STATIC
  carrot/train/trainer.cc
  carrot/train/async_learner.cc
  carrot/train/train_bench.cc
  carrot/train/ppo_trainer.cc)
target_link_libraries(carrot_train PUBLIC carrot_learn carrot_planners carrot_train_common PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(carrot_train PRIVATE -Wno-unused-parameter ${CARROT_TORCH_CLANG_FIX})

# Episode metrics and the run JSON reader need no planner (their fuzz harness links them alone).
add_library(carrot_metrics STATIC
  carrot/eval/metrics.cc
  carrot/eval/run_json.cc)
target_link_libraries(carrot_metrics PUBLIC carrot_sim PRIVATE nlohmann_json::nlohmann_json)

add_library(carrot_eval STATIC
  carrot/eval/runner.cc
  carrot/eval/evaluation.cc
  carrot/eval/robustness.cc
  carrot/eval/viewer_page.cc)
target_link_libraries(carrot_eval PUBLIC carrot_sim carrot_metrics PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The composition root (stack/registry.h): maps planner, controller and walker names to classes,
# so it links everything it builds from; only the CLI and the Python bindings sit above it.
add_library(carrot_stack STATIC
  carrot/stack/registry.cc)
target_link_libraries(carrot_stack PUBLIC carrot_planners carrot_body carrot_sim PRIVATE carrot_learn)

add_library(carrot_bench_lib STATIC
  carrot/eval/benchmarks.cc)
target_link_libraries(carrot_bench_lib PUBLIC carrot_eval carrot_planners carrot_learn PRIVATE nlohmann_json::nlohmann_json)

# The plotting script is compiled into the binary so `carrot evaluate` works from any folder.
set(CARROT_PLOT_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/carrot_plot.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CARROT_PLOT_SCRIPT})
file(READ ${CARROT_PLOT_SCRIPT} CARROT_PLOT_SCRIPT_TEXT)
configure_file(carrot/cli/plot_script.cc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/carrot/cli/plot_script.cc @ONLY)

add_executable(carrot
  carrot/cli/main.cc
  carrot/cli/evaluate_command.cc
  carrot/cli/subprocess.cc
  ${CMAKE_CURRENT_BINARY_DIR}/generated/carrot/cli/plot_script.cc
  carrot/cli/common.cc
  carrot/cli/commands.cc
  carrot/cli/collect_command.cc
  carrot/cli/train_command.cc
  carrot/cli/gait_command.cc
  carrot/cli/export_command.cc
  carrot/cli/view_command.cc)
target_link_libraries(carrot PRIVATE carrot_stack carrot_bench_lib carrot_eval carrot_data carrot_train CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
