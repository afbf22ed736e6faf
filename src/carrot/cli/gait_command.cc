// carrot gait-check: the MuJoCo walker's straight and turning runs with pushes (docs/mujoco.md).
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "carrot/body/gait_check.h"
#include "carrot/body/walker_config.h"
#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"

namespace carrot::cli {

void AddGaitCheckCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "gait-check", "MuJoCo walker: walk straight and turn at the maximum rate under small pushes, on several seeds");
  struct Options {
    GaitCheckParams gait;
    std::vector<std::string> modes = {"straight", "turn"};
    WalkerOptions walker;
    bool json = false;
    bool print_config = false;
  };
  auto o = std::make_shared<Options>();
  command->add_option("--modes", o->modes, "straight, turn (default: both)")->delimiter(',');
  command->add_option("--seeds", o->gait.seeds, "runs per mode, seeds 1..N (default 10)")->check(CLI::Range(1, 1000));
  command->add_option("--duration", o->gait.duration, "simulated seconds per run (default 60)")->check(CLI::PositiveNumber);
  command->add_option("--speed", o->gait.speed, "straight walking speed, m/s (default 0.5)")->check(CLI::Range(0.05, 0.8));
  command->add_option("--turn-speed", o->gait.turn_speed, "forward speed while turning, m/s (default 0.2)")
      ->check(CLI::Range(0.0, 0.8));
  command->add_option("--push-probability", o->gait.push_probability, "chance of a push per step (default 0.25)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--push-magnitude", o->gait.push_magnitude, "velocity impulse of a push, m/s (default 0.1)")
      ->check(CLI::NonNegativeNumber);
  AddWalkerOptions(*command, &o->walker);
  AddRecoveryOption(*command, &o->walker);
  command->add_flag("--print-walker-config", o->print_config,
                    "print the walker's settings (defaults, or those of --walker-config) as YAML and exit");
  command->add_flag("--json", o->json, "print one JSON object on stdout");
  command->callback([o]() {
    const MujocoWalkerParams walker = ResolveWalkerParams(o->walker);
    if (o->print_config) {
      std::cout << MujocoWalkerConfigYaml(walker);
      return;
    }
    o->gait.recovery = ResolveRecovery(o->walker);
    auto runs = RunGaitCheck(o->gait, walker, LmpcParams{}, o->modes);
    if (!runs.ok()) Fail(runs.status().message());
    int falls = 0;
    double slowest = 1e300;
    nlohmann::json json = nlohmann::json::array();
    std::ostringstream table;
    table << "| mode | seed | fell | LMPC misses | walked s | mean speed m/s | turned rad | pushes | max landing error m | real-time factor |\n"
             "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const GaitRun& run : runs.value()) {
      falls += run.fell ? 1 : 0;
      slowest = std::min(slowest, run.real_time_factor);
      char row[256];
      std::snprintf(row, sizeof(row), "| %s | %llu | %s | %d | %.1f | %.3f | %.2f | %d | %.4f | %.1f |\n", run.mode.c_str(),
                    static_cast<unsigned long long>(run.seed), run.fell ? "yes" : "no", run.infeasible_touchdowns,
                    run.walked_s, run.mean_speed, run.turned_rad, run.pushes, run.max_landing_error, run.real_time_factor);
      table << row;
      json.push_back({{"mode", run.mode}, {"seed", run.seed}, {"fell", run.fell}, {"lmpc_infeasible_touchdowns", run.infeasible_touchdowns},
                      {"walked_s", run.walked_s}, {"distance_m", run.distance_m}, {"mean_speed", run.mean_speed},
                      {"turned_rad", run.turned_rad}, {"pushes", run.pushes},
                      {"max_landing_error_m", run.max_landing_error}, {"real_time_factor", run.real_time_factor}});
    }
    if (o->json) {
      std::cout << nlohmann::json{{"runs", json}, {"falls", falls}}.dump(1) << std::endl;
    } else {
      std::cout << table.str();
      std::printf("%d of %zu runs fell; slowest real-time factor %.1fx (one core)\n", falls, runs.value().size(), slowest);
    }
    if (falls > 0) Exit(1);
  });
}

}  // namespace carrot::cli
