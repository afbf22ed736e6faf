// `carrot collect`: the demonstration dataset (SPEC 9, 12).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"
#include "carrot/data/collect.h"
#include "carrot/world/scenario_io.h"

namespace carrot::cli {

namespace {

constexpr const char* kLayout = R"(
File layout (HDF5, D4RL-style names; N transitions):
  /observations/grid          uint8   [N,64,64]  occupancy grid, row 0 = 4.5 m ahead, col 0 = 3 m left
  /observations/scalars       float32 [N,19]     p_x p_y v_x v_y theta i_l d_g dtheta_g d_o G_x G_y
                                                 omega d_c_prev phi_c_prev stall_steps d_g_retreat steps
                                                 d_c_guide phi_c_guide (SI; observation version 4; the
                                                 last two are 0 unless --guide-view runs a guide; files
                                                 of version 3 with the first 17 and of version 2 with 14
                                                 still read)
  /next_observations/grid     uint8   [N,64,64]
  /next_observations/scalars  float32 [N,19]
  /actions                    float32 [N,2]      d_c (m, [0,3]), phi_c (rad, [-pi/4,pi/4]); with
                                                 --guide-view the correction of the guide's action
  /rewards                    float32 [N]
  /terminals                  uint8   [N]        success, collision or fall
  /timeouts                   uint8   [N]        time-out at T_max, or the cut at the last transition
  /infos/episode, /infos/step, /infos/scenario   int32 [N]
Root attributes: format, format_version, carrot_version, created_utc, suite, seed, planner, reward and
rrt_* settings, action_noise, greedy_chance, greedy_steps, guide_view, guide_correction and
clipped_corrections (guided only), episodes, expert_success_rate, terminal_share,
scalar_names, scenario_names, complete (= 1, written last). The file is written to a temporary name
and renamed when done.
See docs/dataset.md for an h5py example.)";

}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto* command = app.add_subcommand("collect", "Record RRT-LMPC demonstrations (s, a, r, s', terminal, timeout) to HDF5");
  command->footer(kLayout);
  struct Options {
    CollectOptions collect;
    std::string suite = "train";
    std::string out;
    bool json = false;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  command->add_option("--transitions", o->collect.transitions, "number of transitions (default 10000)")
      ->check(CLI::Range(1, 100000000));
  command->add_option("--out", o->out, "output file (.h5)")->required();
  command->add_option("--suite", o->suite, "train (default), unseen, stress, walls, a scenario file / folder, or several joined by +");
  command->add_option("--seed", o->collect.seed, "base seed: episode e uses MixSeed(seed, e)");
  command->add_option("--max-steps", o->collect.episode.max_steps, "time-out in walking steps (default 150)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--action-noise", o->collect.action_noise,
                      "perturbed demonstrations: std of a Gaussian noise on each expert action, as a share of "
                      "its half range (1.5 m, pi/4 rad); the noisy action is walked and recorded (default 0)")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--greedy-chance", o->collect.greedy_chance,
                      "perturbed demonstrations: chance per step that a goal-direct segment begins, in which "
                      "the walked and recorded action points straight at the goal (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--greedy-steps", o->collect.greedy_steps, "steps of each goal-direct segment (default 20)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--guide-view", o->collect.guide_view,
                      "guided demonstrations, for carrot train --algo sac-demo or cql --observation-version 4: a guide "
                      "with this view (local, memory or seen) plans at every step, and the expert's action is recorded "
                      "as the correction of the guide's that walks it (default: no guide)")
      ->check(CLI::IsMember(GuideViewNames()));
  command->add_option("--guide-correction", o->collect.guide_correction,
                      "guided demonstrations: share of the half action range the correction spans; must equal "
                      "the training's --guide-correction (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--json", o->json, "print the collection statistics as JSON on stdout");
  command->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  AddRrtOptions(*command, &o->collect.rrt);
  AddRewardOption(*command, &o->collect.reward.variant, "reward written to /rewards");
  command->callback([o]() {
    auto suite = LoadSuite(o->suite);
    if (!suite.ok()) Fail(suite.status().message());
    o->collect.suite_name = o->suite;
    int last_report = 0;
    CollectStats stats;
    auto dataset = CollectDemonstrations(suite.value(), o->collect, &stats, [&](const CollectStats& s, int n) {
      if (o->quiet || (n - last_report < 1000 && n < o->collect.transitions)) return;
      last_report = n;
      std::fprintf(stderr, "carrot collect: %6d / %d transitions, %4d episodes, expert success %.1f %%\n", n,
                   o->collect.transitions, s.episodes, 100.0 * s.success_rate());
    });
    if (!dataset.ok()) Fail(dataset.status().message());
    const Status written = WriteDemonstrations(o->out, dataset.value());
    if (!written.ok()) Fail(written.message());
    std::error_code error;
    const auto bytes = std::filesystem::file_size(o->out, error);
    nlohmann::json json;
    json["file"] = o->out;
    json["transitions"] = dataset->size();
    json["episodes"] = stats.episodes;
    json["complete_episodes"] = stats.complete_episodes;
    json["expert_success_rate"] = stats.success_rate();
    json["collisions"] = stats.collisions;
    json["falls"] = stats.falls;
    json["timeouts"] = stats.timeouts;
    json["greedy_transitions"] = stats.greedy_transitions;
    if (!o->collect.guide_view.empty()) json["clipped_corrections"] = stats.clipped_corrections;
    json["terminal_share"] = static_cast<double>(stats.terminal_transitions) / dataset->size();
    json["seconds"] = stats.seconds;
    json["bytes"] = error ? 0 : bytes;
    if (o->json) std::cout << json.dump(2) << std::endl;
    if (!o->quiet) {
      std::fprintf(stderr,
                   "carrot collect: wrote %d transitions (%d episodes, expert success %.1f %%, terminal share "
                   "%.2f %%) to %s, %.1f MB, in %.1f s\n",
                   dataset->size(), stats.episodes, 100.0 * stats.success_rate(),
                   100.0 * stats.terminal_transitions / dataset->size(), o->out.c_str(), bytes / 1e6, stats.seconds);
    }
  });
}

}  // namespace carrot::cli
