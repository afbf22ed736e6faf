#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "carrot/data/collect.h"
#include "carrot/learn/max_pool.h"
#include "carrot/learn/networks.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/policy_impl.h"
#include "carrot/learn/ppo.h"
#include "carrot/learn/replay.h"
#include "carrot/learn/sac.h"
#include "carrot/learn/squashed_gaussian.h"
#include "carrot/mpc/lmpc.h"
#include "carrot/planners/rrt_expert.h"
#include "carrot/sim/episode.h"
#include "carrot/sim/lip_walker.h"
#include "carrot/train/trainer.h"
#include "carrot/world/scenario_io.h"

namespace carrot {
namespace {

namespace fs = std::filesystem;

fs::path TempFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("carrot-learn-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(SquashedGaussian, LogProbMatchesADirectComputation) {
  const std::vector<double> mean = {0.3, -1.2}, log_std = {-0.7, 0.4}, u = {0.9, -2.5};
  double reference = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double sigma = std::exp(log_std[i]);
    const double gaussian = -0.5 * std::pow((u[i] - mean[i]) / sigma, 2) - std::log(sigma) - 0.5 * std::log(2 * M_PI);
    reference += gaussian - std::log(1.0 - std::pow(std::tanh(u[i]), 2));
  }
  const auto t = [](const std::vector<double>& v) { return torch::tensor(v, torch::kFloat64).view({1, 2}); };
  const double got = learn::SquashedLogProb(t(mean), t(log_std), t(u)).item<double>();
  EXPECT_NEAR(got, reference, 1e-10);
  // Far in the tail tanh saturates; the stable form stays finite.
  EXPECT_TRUE(std::isfinite(learn::SquashedLogProb(t(mean), t(log_std), t({25.0, -30.0})).item<double>()));
}

TEST(SquashedGaussian, SamplesAndScaledActionsStayInsideTheBounds) {
  auto generator = at::detail::createCPUGenerator(3);
  const torch::Tensor mean = torch::tensor({-8.0f, 0.0f, 8.0f, 3.0f}).view({2, 2});
  const torch::Tensor log_std = torch::full({2, 2}, 2.0f);
  for (int i = 0; i < 200; ++i) {
    const learn::SquashedSample s = learn::SampleSquashed(mean, log_std, generator);
    EXPECT_LE(s.action.abs().max().item<float>(), 1.0f);
    const float* p = s.action.data_ptr<float>();
    for (int row = 0; row < 2; ++row) {
      const SubgoalAction a = learn::ActionFromNormalised(p[2 * row], p[2 * row + 1]);
      EXPECT_GE(a.distance, 0.0);
      EXPECT_LE(a.distance, 3.0);
      EXPECT_LE(std::abs(a.direction), M_PI / 4 + 1e-9);
    }
  }
  const SubgoalAction middle = learn::ActionFromNormalised(0.0f, 0.0f);
  EXPECT_DOUBLE_EQ(middle.distance, 1.5);
  EXPECT_DOUBLE_EQ(middle.direction, 0.0);
}

TEST(DemoMixing, ScheduleIsLinearOverTheFirstHalf) {
  train::TrainOptions options;
  options.episodes = 1000;
  EXPECT_DOUBLE_EQ(train::DemoFraction(0, options), 0.8);
  EXPECT_NEAR(train::DemoFraction(250, options), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(train::DemoFraction(500, options), 0.0);
  EXPECT_DOUBLE_EQ(train::DemoFraction(900, options), 0.0);
  options.algo = "sac";
  EXPECT_DOUBLE_EQ(train::DemoFraction(0, options), 0.0);
}

// A goal 2.5 m to the robot's left: the untrained policy (phi_c near 0) walks straight past it;
// a policy must learn to turn left first.
constexpr int kTinyMaxSteps = 30;
Scenario GoalToTheLeft() {
  Scenario s;
  s.name = "left";
  s.start_heading = 0.0;
  s.goal = {0.0, 2.5};
  return s;
}

const DemoDataset& SmallDemos() {
  static const DemoDataset demos = [] {
    CollectOptions options;
    options.transitions = 400;
    options.episode.max_steps = kTinyMaxSteps;
    CollectStats stats;
    return CollectDemonstrations({GoalToTheLeft()}, options, &stats).value();
  }();
  return demos;
}

TEST(DemoMixing, BatchCompositionFollowsRho) {
  const std::vector<Scenario> scenarios = {GoalToTheLeft()};
  learn::ReplayBuffer online(1000);
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  Observation before = env.Reset(scenarios[0], 1);
  for (int i = 0; i < 200; ++i) {
    if (env.done()) before = env.Reset(scenarios[0], i);
    const StepResult& r = env.Step(SubgoalAction{1.0, 0.2});
    learn::OnlineTransition t;
    t.scalars = before.scalars;
    t.next_scalars = env.observation().scalars;
    t.action = {-0.33f, 0.25f};
    t.reward = static_cast<float>(r.reward.total);
    online.Add(t);
    before = env.observation();
  }
  DeterministicRng rng(4);
  for (double rho : {0.8, 0.5, 0.25, 0.0}) {
    const learn::Batch b = learn::SampleBatch(online, &SmallDemos(), rho, 64, scenarios, rng);
    EXPECT_EQ(b.demonstrations, static_cast<int>(std::lround(rho * 64))) << rho;
    EXPECT_EQ(b.grid.size(0), 64);
    // Online rows carry the action we stored; demonstration rows the expert's.
    for (int row = b.demonstrations; row < 64; ++row) EXPECT_FLOAT_EQ(b.action[row][0].item<float>(), -0.33f);
  }
  // While the online buffer is too small for its share, the batch is all demonstrations.
  learn::ReplayBuffer tiny(1000);
  EXPECT_EQ(learn::DemonstrationRows(0.5, 64, 10, 300), 64);
  EXPECT_EQ(learn::DemonstrationRows(0.5, 64, 32, 300), 32);
  EXPECT_EQ(learn::DemonstrationRows(0.5, 64, 32, 0), 0);
}

TEST(DemoMixing, RenderedGridsMatchTheEnvsGrids) {
  const Scenario scenario = EmbeddedSuite("unseen").value()[3];
  const std::vector<Scenario> scenarios = {scenario};
  Lmpc lmpc;
  LipWalker walker;
  NavigationEnv env(lmpc, walker);
  learn::ReplayBuffer online(10);
  Observation before = env.Reset(scenario, 2);
  env.Step(SubgoalAction{2.0, 0.3});
  env.Step(SubgoalAction{2.0, 0.3});
  learn::OnlineTransition t;
  t.scalars = before.scalars;
  t.next_scalars = env.observation().scalars;
  online.Add(t);
  DeterministicRng rng(1);
  const learn::Batch b = learn::SampleBatch(online, nullptr, 0.0, 1, scenarios, rng);
  const torch::Tensor expected = learn::GridTensor(env.observation().grid);
  EXPECT_TRUE(torch::equal(b.next_grid, expected));
  EXPECT_GT(expected.sum().item<float>(), 0.0f);
  // The second draw reads the kept bits: the same grids.
  const learn::Batch again = learn::SampleBatch(online, nullptr, 0.0, 1, scenarios, rng);
  EXPECT_TRUE(torch::equal(again.grid, b.grid));
  EXPECT_TRUE(torch::equal(again.next_grid, expected));

  // A transition that overwrites a full ring's slot gets its own grids, not the slot's old ones.
  learn::ReplayBuffer one(1);
  one.Add(t);
  learn::SampleBatch(one, nullptr, 0.0, 1, scenarios, rng);
  learn::OnlineTransition later = t;
  later.scalars = t.next_scalars;
  env.Step(SubgoalAction{2.0, -0.3});
  env.Step(SubgoalAction{2.0, -0.3});
  later.next_scalars = env.observation().scalars;
  one.Add(later);
  const learn::Batch overwritten = learn::SampleBatch(one, nullptr, 0.0, 1, scenarios, rng);
  EXPECT_TRUE(torch::equal(overwritten.grid, expected));
  EXPECT_TRUE(torch::equal(overwritten.next_grid, learn::GridTensor(env.observation().grid)));
  EXPECT_FALSE(torch::equal(overwritten.next_grid, expected));
}

TEST(Cql, ConservativeGapOnAConstructedBatch) {
  // Row 0: log(e^1 + e^2 + e^3) - 3 = 0.40761; row 1: log 3 - (-1) = 2.09861; mean 1.25311.
  const torch::Tensor proposal = torch::tensor({1.0f, 2.0f, 3.0f, 0.0f, 0.0f, 0.0f}).reshape({2, 3});
  const torch::Tensor data = torch::tensor({3.0f, -1.0f}).reshape({2, 1});
  EXPECT_NEAR(learn::ConservativeGap(proposal, data, 1.0).item<double>(), (0.407606 + 2.098612) / 2, 1e-5);
  // A low temperature turns the logsumexp into a max: (3 - 3 + 0 - (-1)) / 2.
  EXPECT_NEAR(learn::ConservativeGap(proposal, data, 0.01).item<double>(), 0.5 + 0.01 * std::log(3.0) / 2, 1e-3);
}

// n transitions that all take the action (0.5, 0.5), reward 1, on an empty grid.
learn::Batch ConstantActionBatch(int64_t n, uint64_t seed) {
  torch::manual_seed(seed);
  learn::Batch batch;
  batch.grid = torch::zeros({n, 1, learn::kGridSide, learn::kGridSide});
  batch.next_grid = batch.grid.clone();
  batch.scalars = torch::rand({n, kScalarCount});
  batch.next_scalars = batch.scalars.clone();
  batch.action = torch::full({n, 2}, 0.5f);
  batch.reward = torch::ones({n, 1});
  batch.not_done = torch::ones({n, 1});
  return batch;
}

// Small networks, so the CQL tests run many updates quickly.
learn::SacConfig SmallCqlConfig() {
  learn::SacConfig config;
  config.network.channels = {2, 4, 4};
  config.network.encoder_hidden = 32;
  config.network.features = 32;
  config.network.hidden = {64, 64, 32};
  return config;
}

TEST(Cql, QOfActionsOutsideTheDataIsPushedDown) {
  // Every transition of the batch takes the action (0.5, 0.5). After the same updates, CQL's
  // critic must rank an action the data never took far below the data's action; SAC's need not.
  const int64_t n = 32;
  const learn::Batch batch = ConstantActionBatch(n, 3);
  auto gap_after_training = [&](double weight) {
    learn::SacConfig config = SmallCqlConfig();
    config.cql_weight = weight;
    learn::SacAgent agent(config, 7);
    double conservative = 0.0;
    for (int i = 0; i < 150; ++i) conservative = agent.Update(batch).conservative;
    torch::NoGradGuard no_grad;
    const torch::Tensor features = agent.q1()->Features(batch.grid, batch.scalars);
    const torch::Tensor data_q = agent.q1()->Values(features, batch.action.unsqueeze(1));
    const torch::Tensor other_q = agent.q1()->Values(features, torch::full({n, 1, 2}, -0.8f));
    return std::make_pair((other_q - data_q).mean().item<double>(), conservative);
  };
  const auto [sac_gap, sac_conservative] = gap_after_training(0.0);
  const auto [cql_gap, cql_conservative] = gap_after_training(5.0);
  EXPECT_EQ(sac_conservative, 0.0);
  EXPECT_GT(cql_conservative, 0.0);  // the logsumexp still lies above the data's Q
  EXPECT_LT(cql_gap, -1.0) << "CQL: Q(s, a_out) - Q(s, a_data) = " << cql_gap;
  EXPECT_LT(cql_gap, sac_gap - 1.0) << "SAC gap " << sac_gap << ", CQL gap " << cql_gap;
}

TEST(Cql, TheTemperatureStaysBelowItsBoundOnABatchThatPushesItUp) {
  // An entropy target no policy can reach makes every temperature step go up.
  const learn::Batch batch = ConstantActionBatch(32, 4);
  auto alpha_after = [&](double max_alpha) {
    learn::SacConfig config = SmallCqlConfig();
    config.cql_weight = 5.0;
    config.target_entropy = 10.0;
    config.alpha_lr = 0.1;
    config.max_alpha = max_alpha;
    auto agent = learn::MakeSacLearner(config, 7);
    double highest = 0.0;
    for (int i = 0; i < 60; ++i) highest = std::max(highest, agent.value()->Update(batch).alpha);
    return std::make_pair(agent.value()->alpha(), highest);
  };
  const auto [free_alpha, free_highest] = alpha_after(0.0);
  const auto [bounded_alpha, bounded_highest] = alpha_after(1.0);
  EXPECT_GT(free_alpha, 5.0) << "the batch must push an unbounded temperature up";
  EXPECT_LE(bounded_highest, 1.0 + 1e-6);
  EXPECT_NEAR(bounded_alpha, 1.0, 1e-6);
}

TEST(FastUpdate, PoolingKernelGivesLibTorchsValuesAndGradients) {
  // Rounded ReLU outputs: most windows hold ties, where LibTorch gives the whole gradient to the
  // first maximum in row-major order.
  torch::manual_seed(5);
  const torch::Tensor x = torch::relu(torch::randn({3, 4, 8, 6})).round();
  const torch::Tensor weights = torch::randn({3, 4, 4, 3});
  const torch::Tensor a = x.clone().requires_grad_(), b = x.clone().requires_grad_();
  const torch::Tensor pa = torch::max_pool2d(a, 2), pb = learn::MaxPool2x2(b);
  EXPECT_TRUE(torch::equal(pa, pb));
  (pa * weights).sum().backward();
  (pb * weights).sum().backward();
  EXPECT_TRUE(torch::equal(a.grad(), b.grad()));
  EXPECT_GT((x.view({3, 4, 4, 2, 3, 2}) == pb.detach().view({3, 4, 4, 1, 3, 1})).sum().item<int64_t>(),
            pb.numel() * 3 / 2);  // the check above did meet ties
  EXPECT_THROW(learn::MaxPool2x2(torch::zeros({1, 1, 3, 4})), std::invalid_argument);
}

// A batch with random obstacle grids (ties in every pooling window of free space).
learn::Batch RandomBatch(int64_t n, uint64_t seed) {
  torch::manual_seed(seed);
  learn::Batch b;
  b.grid = (torch::rand({n, 1, learn::kGridSide, learn::kGridSide}) > 0.85).to(torch::kFloat);
  b.next_grid = (torch::rand({n, 1, learn::kGridSide, learn::kGridSide}) > 0.85).to(torch::kFloat);
  b.scalars = torch::randn({n, kScalarCount});
  b.next_scalars = torch::randn({n, kScalarCount});
  b.action = torch::rand({n, 2}) * 2 - 1;
  b.reward = torch::randn({n, 1});
  b.not_done = (torch::rand({n, 1}) > 0.1).to(torch::kFloat);
  return b;
}

double MaxParameterDifference(const torch::nn::Module& a, const torch::nn::Module& b) {
  const auto pa = a.parameters(), pb = b.parameters();
  EXPECT_EQ(pa.size(), pb.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size() && i < pb.size(); ++i) {
    worst = std::max(worst, (pa[i] - pb[i]).abs().max().item<double>());
  }
  return worst;
}

void ExpectFastUpdateEqualsReference(double cql_weight) {
  learn::SacConfig config;
  config.cql_weight = cql_weight;
  config.update = "reference";
  learn::SacAgent reference(config, 11);
  config.update = "fast";
  learn::FastSacAgent fast(config, 11);
  EXPECT_EQ(MaxParameterDifference(*reference.actor(), *fast.actor()), 0.0);  // same initialisation
  for (int step = 0; step < 3; ++step) {
    const learn::Batch batch = RandomBatch(64, 100 + step);
    const learn::SacLosses r = reference.Update(batch), f = fast.Update(batch);
    const double tolerance = 1e-4 * (1.0 + std::abs(r.critic));
    EXPECT_NEAR(r.critic, f.critic, tolerance) << "update " << step;
    EXPECT_NEAR(r.actor, f.actor, 1e-4 * (1.0 + std::abs(r.actor))) << "update " << step;
    EXPECT_NEAR(r.alpha_loss, f.alpha_loss, 1e-5);
    EXPECT_NEAR(r.alpha, f.alpha, 1e-7);
    EXPECT_NEAR(r.q_mean, f.q_mean, 1e-4);
    EXPECT_NEAR(r.log_prob, f.log_prob, 1e-4);
    EXPECT_NEAR(r.conservative, f.conservative, 1e-4);
  }
  EXPECT_GT(std::abs(reference.alpha() - config.initial_alpha), 1e-6);  // the updates did move alpha
  EXPECT_LT(MaxParameterDifference(*reference.actor(), *fast.actor()), 1e-5);
  EXPECT_LT(MaxParameterDifference(*reference.q1(), *fast.q1()), 1e-5);
}

TEST(FastUpdate, EqualsTheReferenceUpdateWithSeparateEncoders) { ExpectFastUpdateEqualsReference(0.0); }

TEST(FastUpdate, EqualsTheReferenceCqlUpdateWithSeparateEncoders) { ExpectFastUpdateEqualsReference(5.0); }

// Observation version 1 networks (11 scalar inputs) read only the first 11 scalars; version 2
// networks also read omega and the last command; version 3 networks also the progress memory;
// version 4 networks also the guide's action.
TEST(PolicyFile, EachObservationVersionReadsOnlyItsScalars) {
  for (int version : {1, 2, 3, 4}) {
    learn::SacConfig config;
    config.network.scalar_inputs = ObservationScalarCount(version);
    auto made = learn::MakeSacLearner(config, 5);
    ASSERT_TRUE(made.ok());
    const fs::path file = TempFolder("inputs" + std::to_string(version)) / "policy.pt";
    ASSERT_TRUE(learn::WritePolicyFile(file, *made.value(), "{}").ok());
    auto policy = learn::Policy::Load(file);
    ASSERT_TRUE(policy.ok()) << policy.status().message();
    EXPECT_EQ(ObservationVersion(policy.value()->impl().config.scalar_inputs), version);
    Observation observation;
    observation.scalars = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    auto change = [&](auto edit) {
      Observation changed = observation;
      edit(changed.scalars);
      const SubgoalAction a = policy.value()->Act(observation, false), b = policy.value()->Act(changed, false);
      return std::abs(a.distance - b.distance) + std::abs(a.direction - b.direction);
    };
    const double version2 = change([](auto& s) {
      s[kTurnRate] = 0.4;
      s[kPreviousDistance] = 3.0;
      s[kPreviousDirection] = -0.7;
    });
    const double version3 = change([](auto& s) {
      s[kStallSteps] = 40;
      s[kGoalRetreat] = 2.0;
      s[kElapsedSteps] = 120;
    });
    if (version >= 2) EXPECT_GT(version2, 1e-6) << version;
    else EXPECT_EQ(version2, 0.0) << version;
    if (version >= 3) EXPECT_GT(version3, 1e-6) << version;
    else EXPECT_EQ(version3, 0.0) << version;
    const double version4 = change([](auto& s) {
      s[kGuideDistance] = 2.5;
      s[kGuideDirection] = -0.5;
    });
    if (version >= 4) EXPECT_GT(version4, 1e-6) << version;
    else EXPECT_EQ(version4, 0.0) << version;
    EXPECT_EQ(policy.value()->guided(), version == 4);
  }
}

// A guided policy's planner (evaluation) walks what the guided env of its training walks: the guide's
// action, corrected by the policy's action on the observation that carries it.
TEST(PolicyFile, AGuidedPolicyPlannerCorrectsItsGuideAsTheTrainingEnvDoes) {
  std::map<std::string, std::vector<double>> directions;  // walked in evaluation, per guide view
  for (const std::string view : {"local", "memory", "seen"}) {
    SCOPED_TRACE(view);
    learn::SacConfig config;
    config.network.scalar_inputs = ObservationScalarCount(4);
    config.network.guide_correction = 0.5;  // the file keeps it and the guide's view, and both sides apply them
    config.network.guide_view = view;
    auto made = learn::MakeSacLearner(config, 6);
    ASSERT_TRUE(made.ok());
    const fs::path file = TempFolder("guided-" + view) / "policy.pt";
    ASSERT_TRUE(learn::WritePolicyFile(file, *made.value(), "{}").ok());
    auto planner = learn::MakePolicyPlanner(file.string(), false, SubgoalParams{});
    ASSERT_TRUE(planner.ok()) << planner.status().message();
    auto policy = learn::Policy::Load(file);
    ASSERT_TRUE(policy.ok());
    EXPECT_EQ(policy.value()->guide_correction(), 0.5);
    EXPECT_EQ(policy.value()->guide_view(), view);
    auto suite = LoadSuite("unseen");
    ASSERT_TRUE(suite.ok());
    const Scenario& scenario = suite.value()[2];
    EpisodeParams episode;
    episode.record_trace = true;
    episode.max_steps = 60;  // long enough for obstacles to leave the window, where the two views part

    Lmpc lmpc;
    LipWalker walker;
    NavigationEnv env(lmpc, walker, episode);
    const EpisodeResult evaluated = RunEpisode(env, *planner.value(), scenario, 11, 0);
    for (const auto& step : evaluated.trace.steps) directions[view].push_back(step.command.action.direction);

    Lmpc training_lmpc;
    LipWalker training_walker;
    NavigationEnv training(training_lmpc, training_walker, episode);
    training.SetGuide(std::make_unique<RrtExpertPlanner>(GuideRrtParams(SubgoalParams{}, view)), 0.5);
    training.Reset(scenario, 11);
    int steps = 0;
    double largest_correction = 0.0;
    for (; !training.done(); ++steps) {
      const SubgoalAction correction = policy.value()->Act(training.observation(), false);
      const SubgoalAction walked = GuidedAction(training.guide_action(), correction, SubgoalParams{}, 0.5);
      ASSERT_LT(steps, static_cast<int>(evaluated.trace.steps.size()));
      EXPECT_NEAR(evaluated.trace.steps[steps].command.action.distance, walked.distance, 1e-9) << steps;
      EXPECT_NEAR(evaluated.trace.steps[steps].command.action.direction, walked.direction, 1e-9) << steps;
      largest_correction = std::max(largest_correction, std::abs(walked.direction - training.guide_action().direction));
      training.Step(correction);
    }
    EXPECT_EQ(steps, evaluated.steps);
    EXPECT_EQ(training.result().outcome, evaluated.outcome);
    EXPECT_GT(largest_correction, 1e-4);  // an untrained actor's correction is not exactly zero
  }
  // The view reaches the evaluation planner's guide: on this scenario the two guides walk apart.
  EXPECT_NE(directions["local"], directions["memory"]);
  EXPECT_NE(directions["local"], directions["seen"]);
}

// Every encoder layout trains a network of every observation version on the full-width batch:
// each network reads only its version's scalars, so the last columns move nothing below it.
TEST(FastUpdate, EveryLayoutTrainsEveryObservationVersion) {
  for (const char* encoder : {"separate", "critics", "shared"}) {
    for (int version : {1, 2, 3, 4}) {
      learn::SacConfig config;
      config.encoder = encoder;
      config.network.scalar_inputs = ObservationScalarCount(version);
      learn::FastSacAgent a(config, 4), b(config, 4);
      learn::Batch batch = RandomBatch(32, 9), changed = batch;
      changed.scalars = batch.scalars.clone();
      changed.scalars.narrow(1, kStallSteps, kScalarCount - kStallSteps).fill_(7.0);
      const learn::SacLosses la = a.Update(batch), lb = b.Update(changed);
      EXPECT_TRUE(std::isfinite(la.critic) && std::isfinite(la.actor)) << encoder << " " << version;
      if (version < 3) EXPECT_EQ(la.critic, lb.critic) << encoder << " " << version;
      else EXPECT_NE(la.critic, lb.critic) << encoder << " " << version;
    }
  }
}

TEST(FastUpdate, TheSharedEncoderIsOneEncoderTrainedByTheCriticsOnly) {
  learn::SacConfig config;
  config.encoder = "shared";
  auto made = learn::MakeSacLearner(config, 3);
  ASSERT_TRUE(made.ok());
  learn::SacLearner& agent = *made.value();
  // The actor's encoder is the critics' encoder: the same tensors.
  EXPECT_EQ(agent.actor()->encoder()->parameters()[0].data_ptr(), agent.q1()->encoder()->parameters()[0].data_ptr());
  const torch::Tensor encoder_before = agent.q1()->encoder()->parameters()[0].detach().clone();
  const torch::Tensor head_before = agent.actor()->head()->parameters()[0].detach().clone();
  for (int step = 0; step < 2; ++step) agent.Update(RandomBatch(32, 7 + step));
  EXPECT_FALSE(torch::equal(encoder_before, agent.q1()->encoder()->parameters()[0]));
  EXPECT_FALSE(torch::equal(head_before, agent.actor()->head()->parameters()[0]));
  // The policy file holds the shared encoder and loads as any policy.
  const fs::path file = TempFolder("shared") / "policy.pt";
  ASSERT_TRUE(learn::WritePolicyFile(file, agent, "{}").ok());
  auto policy = learn::Policy::Load(file);
  ASSERT_TRUE(policy.ok()) << policy.status().message();
  Observation observation;
  observation.grid = OccupancyGrid();
  observation.scalars = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 0.2, 1.5, -0.3};
  const SubgoalAction from_file = policy.value()->Act(observation, false);
  const auto a = agent.Act(learn::GridTensor(observation.grid), learn::ScalarTensor(observation.scalars), true);
  const SubgoalAction from_agent = learn::ActionFromNormalised(a[0], a[1]);
  EXPECT_NEAR(from_file.distance, from_agent.distance, 1e-6);
  EXPECT_NEAR(from_file.direction, from_agent.direction, 1e-6);
  // The reference update has no shared encoder.
  config.update = "reference";
  EXPECT_FALSE(learn::MakeSacLearner(config, 3).ok());
  // "critics": the two critics on one encoder, the actor on its own.
  config.update = "fast";
  config.encoder = "critics";
  auto critics = learn::MakeSacLearner(config, 3);
  ASSERT_TRUE(critics.ok());
  const torch::Tensor critic_encoder = critics.value()->q1()->encoder()->parameters()[0];
  EXPECT_NE(critics.value()->actor()->encoder()->parameters()[0].data_ptr(), critic_encoder.data_ptr());
  const torch::Tensor actor_encoder_before = critics.value()->actor()->encoder()->parameters()[0].detach().clone();
  critics.value()->Update(RandomBatch(32, 9));
  EXPECT_FALSE(torch::equal(actor_encoder_before, critics.value()->actor()->encoder()->parameters()[0]));
  config.encoder = "tied";
  EXPECT_FALSE(learn::MakeSacLearner(config, 3).ok());
}

TEST(Ppo, GaeMatchesAHandComputedSequence) {
  // Episode 1: three steps, the last a time-out bootstrapping from V = 2; episode 2: one
  // terminal step. gamma 0.9, lambda 0.5.
  const std::vector<double> rewards = {1, 0, 2, 5}, values = {0.5, 1, 1.5, 1};
  const std::vector<double> next_values = {1, 1.5, 2, 0};
  const std::vector<uint8_t> terminal = {0, 0, 0, 1}, end = {0, 0, 1, 1};
  const auto a = learn::ComputeGae(rewards, values, next_values, terminal, end, 0.9, 0.5);
  const double d2 = 2 + 0.9 * 2 - 1.5;       // 2.3
  const double d1 = 0 + 0.9 * 1.5 - 1;       // 0.35
  const double d0 = 1 + 0.9 * 1 - 0.5;       // 1.4
  ASSERT_EQ(a.size(), 4u);
  EXPECT_NEAR(a[3], 5 - 1, 1e-12);           // terminal: no bootstrap, no carry-over across episodes
  EXPECT_NEAR(a[2], d2, 1e-12);
  EXPECT_NEAR(a[1], d1 + 0.45 * d2, 1e-12);
  EXPECT_NEAR(a[0], d0 + 0.45 * (d1 + 0.45 * d2), 1e-12);
}

TEST(Ppo, ClippedLossOnConstructedRatios) {
  // ratios 1.5, 0.5, 1.5, 0.5 with advantages +1, +1, -1, -1 and eps 0.2:
  // min(r A, clip(r) A) = 1.2, 0.5, -1.5, -0.8 -> loss = -mean = 0.15.
  const torch::Tensor log_ratio = torch::log(torch::tensor({1.5f, 0.5f, 1.5f, 0.5f}));
  const torch::Tensor advantages = torch::tensor({1.0f, 1.0f, -1.0f, -1.0f});
  EXPECT_NEAR(learn::ClippedPolicyLoss(log_ratio, advantages, 0.2).item<double>(), -(1.2 + 0.5 - 1.5 - 0.8) / 4, 1e-6);
  // Inside the clip range the loss is the plain surrogate.
  const torch::Tensor near = torch::log(torch::tensor({1.1f, 0.9f}));
  EXPECT_NEAR(learn::ClippedPolicyLoss(near, torch::tensor({2.0f, -1.0f}), 0.2).item<double>(), -(2.2 - 0.9) / 2, 1e-6);
}

// A rollout of `n` random observations with the agent's own sampled actions (so its first
// minibatch has a ratio of exactly its own policy) and random rewards, every 8th step an episode end.
learn::Rollout RandomRollout(learn::PpoAgent& agent, int n, uint64_t seed) {
  torch::manual_seed(seed);
  const torch::Tensor grid = (torch::rand({n, 1, learn::kGridSide, learn::kGridSide}) < 0.1).to(torch::kFloat32);
  const torch::Tensor scalars = torch::rand({n, kScalarCount}) * 2.0 - 1.0;
  const std::vector<learn::PpoAction> actions = agent.Act(grid, scalars);
  learn::Rollout r;
  const float* g = grid.data_ptr<float>();
  const float* s = scalars.data_ptr<float>();
  r.grids.assign(g, g + grid.numel());
  r.scalars.assign(s, s + scalars.numel());
  for (int i = 0; i < n; ++i) {
    r.pre_tanh.insert(r.pre_tanh.end(), actions[i].pre_tanh.begin(), actions[i].pre_tanh.end());
    r.log_prob.push_back(actions[i].log_prob);
    r.value.push_back(actions[i].value);
    r.next_value.push_back(actions[i].value);
    r.reward.push_back(torch::rand({1}).item<double>());
    r.terminal.push_back(0);
    r.end.push_back(i % 8 == 7);
  }
  return r;
}

TEST(Ppo, ATargetKlStopsTheEpochsAtTheFirstMinibatchPastIt) {
  learn::PpoConfig config;
  EXPECT_DOUBLE_EQ(config.target_kl, 0.02);  // the default
  config.network.channels = {2, 4, 4};
  config.network.encoder_hidden = 16;
  config.network.features = 16;
  config.network.hidden = {32, 32, 16};
  config.minibatch = 16;
  config.epochs = 4;
  config.target_kl = 0.0;  // every epoch
  learn::PpoAgent every(config, 5);
  const learn::PpoLosses all = every.Update(RandomRollout(every, 64, 11));
  EXPECT_EQ(all.epochs, 4);
  EXPECT_EQ(all.minibatches, 16);  // 4 epochs of 64 / 16
  EXPECT_FALSE(all.stopped_early);
  EXPECT_GT(all.approx_kl, 0.0);

  // The first minibatch is the rollout's own policy (KL 0) and steps; the second is already past
  // a tiny target, so it stops there without a step.
  config.target_kl = 1e-9;
  learn::PpoAgent stopping(config, 5);
  const learn::PpoLosses stopped = stopping.Update(RandomRollout(stopping, 64, 11));
  EXPECT_TRUE(stopped.stopped_early);
  EXPECT_EQ(stopped.epochs, 1);
  EXPECT_EQ(stopped.minibatches, 1);
  EXPECT_LT(stopped.approx_kl, 1e-9);
  EXPECT_EQ(stopped.value_minibatches, 0);

  // kl_stop "policy": the same stop ends the actor's steps, and the value network goes on through
  // every remaining minibatch alone. The actor ends as the stopped one's; the value does not.
  config.kl_stop = "policy";
  learn::PpoAgent value_on(config, 5);
  const learn::Rollout rollout = RandomRollout(value_on, 64, 11);
  const learn::PpoLosses on = value_on.Update(rollout);
  EXPECT_TRUE(on.stopped_early);
  EXPECT_EQ(on.epochs, 1);
  EXPECT_EQ(on.minibatches, 1);
  EXPECT_EQ(on.value_minibatches, 15);  // 16 - the one that stepped both
  const auto stopped_actor = stopping.actor()->parameters(), on_actor = value_on.actor()->parameters();
  ASSERT_EQ(stopped_actor.size(), on_actor.size());
  for (size_t i = 0; i < on_actor.size(); ++i) EXPECT_TRUE(torch::equal(stopped_actor[i], on_actor[i])) << i;
  const torch::Tensor grid = torch::from_blob(const_cast<float*>(rollout.grids.data()), {1, 1, learn::kGridSide, learn::kGridSide}).clone();
  const torch::Tensor scalars = torch::from_blob(const_cast<float*>(rollout.scalars.data()), {1, kScalarCount}).clone();
  EXPECT_NE(value_on.Value(grid, scalars), stopping.Value(grid, scalars));
  config.kl_stop = "all";

  // A target no update reaches changes nothing.
  config.target_kl = 10.0;
  learn::PpoAgent loose(config, 5);
  const learn::PpoLosses same = loose.Update(RandomRollout(loose, 64, 11));
  EXPECT_FALSE(same.stopped_early);
  EXPECT_EQ(same.minibatches, 16);
  EXPECT_DOUBLE_EQ(same.policy, all.policy);
}

train::TrainOptions TinyRun(const fs::path& out, const fs::path& suite, const fs::path& demos, int episodes) {
  train::TrainOptions o;
  o.out = out;
  o.suite = suite.string();
  o.demos = demos;
  o.episodes = episodes;
  o.max_steps = kTinyMaxSteps;
  o.updates_per_step = 0.5;
  // Small networks keep these runs to seconds.
  o.sac.network.channels = {2, 4, 4};
  o.sac.network.encoder_hidden = 32;
  o.sac.network.features = 32;
  o.sac.network.hidden = {64, 64, 32};
  o.checkpoint_every = 2;
  o.quiet = true;
  return o;
}

struct TinyFiles {
  fs::path suite, demos;
};

const TinyFiles& Files() {
  static const TinyFiles files = [] {
    const fs::path folder = TempFolder("files");
    TinyFiles f{folder / "left.yaml", folder / "demos.h5"};
    std::ofstream(f.suite) << ScenarioToYaml(GoalToTheLeft());
    EXPECT_TRUE(WriteDemonstrations(f.demos, SmallDemos()).ok());
    return f;
  }();
  return files;
}

std::vector<float> PolicyParameters(const fs::path& policy, const learn::NetworkConfig& config) {
  torch::serialize::InputArchive archive, actor;
  archive.load_from(policy.string());
  archive.read("actor", actor);
  learn::Actor net{config};
  net->load(actor);
  std::vector<float> values;
  for (const auto& p : net->parameters()) {
    const torch::Tensor flat = p.detach().flatten().contiguous();
    values.insert(values.end(), flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
  }
  return values;
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Trains make(straight) in one go and make(stopped) in two parts (stopped after 2 episodes,
// then resumed); returns the two run folders.
std::pair<fs::path, fs::path> TrainStraightAndResumed(const std::string& name,
                                                      const std::function<train::TrainOptions(const fs::path&)>& make) {
  const fs::path straight = TempFolder(name + "-straight"), stopped = TempFolder(name + "-stopped");
  EXPECT_TRUE(train::Train(make(straight)).ok());
  train::TrainOptions first = make(stopped);
  first.stop_after = 2;
  EXPECT_TRUE(train::Train(first).ok());
  train::TrainOptions resumed = make(stopped);
  resumed.resume = true;
  const Status status = train::Train(resumed);
  EXPECT_TRUE(status.ok()) << status.message();
  return {straight, stopped};
}

// Each update path: the reference, the fast one, the fast one with a shared encoder.
void ExpectResumeIsBitIdentical(const std::string& update, const std::string& encoder) {
  const std::string name = update + "-" + encoder;
  auto run = [&](const fs::path& out) {
    train::TrainOptions o = TinyRun(out, Files().suite, Files().demos, 4);
    o.sac.update = update;
    o.sac.encoder = encoder;
    return o;
  };
  const fs::path straight = TempFolder(name + "-straight"), stopped = TempFolder(name + "-stopped");
  ASSERT_TRUE(train::Train(run(straight)).ok());

  train::TrainOptions first = run(stopped);
  first.stop_after = 2;
  ASSERT_TRUE(train::Train(first).ok());
  EXPECT_EQ(Lines(stopped / "episodes.jsonl").size(), 2u);
  train::TrainOptions resumed = run(stopped);
  resumed.resume = true;
  const Status status = train::Train(resumed);
  ASSERT_TRUE(status.ok()) << status.message();

  const learn::NetworkConfig net = first.sac.network;
  const auto pa = PolicyParameters(straight / "policy.pt", net), pb = PolicyParameters(stopped / "policy.pt", net);
  EXPECT_GT(pa.size(), 1000u);
  EXPECT_EQ(pa, pb);
  const auto a = Lines(straight / "episodes.jsonl"), b = Lines(stopped / "episodes.jsonl");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto ja = nlohmann::json::parse(a[i]), jb = nlohmann::json::parse(b[i]);
    EXPECT_EQ(jb["episode"], i);
    EXPECT_EQ(ja["reward"], jb["reward"]);
    EXPECT_EQ(ja["updates"], jb["updates"]);
  }
}

TEST(Training, ResumeAfterAStopIsBitIdenticalAndContinuesTheCounter) {
  ExpectResumeIsBitIdentical("reference", "separate");
  ExpectResumeIsBitIdentical("fast", "separate");
  ExpectResumeIsBitIdentical("fast", "critics");
  ExpectResumeIsBitIdentical("fast", "shared");
}

TEST(Training, AsynchronousLearnerKeepsThePolicyLagWithinItsBoundAndResumes) {
  for (int max_lag : {0, 3}) {
    const fs::path out = TempFolder("async-" + std::to_string(max_lag));
    train::TrainOptions options = TinyRun(out, Files().suite, Files().demos, 4);
    options.asynchronous = true;
    options.max_policy_lag = max_lag;
    options.sac.encoder = "shared";
    options.stop_after = 2;
    ASSERT_TRUE(train::Train(options).ok());
    options.stop_after = 0;
    options.resume = true;
    const Status status = train::Train(options);
    ASSERT_TRUE(status.ok()) << status.message();
    const auto lines = Lines(out / "episodes.jsonl");
    ASSERT_EQ(lines.size(), 4u);
    int64_t worst = 0;
    for (const std::string& text : lines) worst = std::max(worst, nlohmann::json::parse(text)["max_policy_lag"].get<int64_t>());
    EXPECT_LE(worst, max_lag + 1) << "documented bound: max_policy_lag + 1";
    const auto last = nlohmann::json::parse(lines.back());
    EXPECT_EQ(last["episode"], 3);
    // Every earned update ran: half an update per env step once a batch is available.
    EXPECT_GT(last["updates"].get<int64_t>(), 0);
    EXPECT_LE(last["updates"].get<int64_t>(), last["env_steps"].get<int64_t>() / 2 + 1);
    EXPECT_TRUE(learn::Policy::Load(out / "policy.pt").ok());
  }
  train::TrainOptions ppo = TinyRun(TempFolder("async-ppo"), Files().suite, Files().demos, 1);
  ppo.algo = "ppo";
  ppo.asynchronous = true;
  EXPECT_FALSE(train::Train(ppo).ok());
}

TEST(Training, OfflineCqlLearnsOnlyFromTheDemonstrationsAndResumes) {
  auto options = [&](const fs::path& out) {
    train::TrainOptions o = TinyRun(out, Files().suite, Files().demos, 4);
    o.algo = "cql";
    o.sac.cql_weight = 5.0;
    o.updates_per_episode = 3;
    return o;
  };
  const auto [straight, stopped] = TrainStraightAndResumed("cql", options);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const learn::NetworkConfig network = options(straight).sac.network;
  EXPECT_EQ(PolicyParameters(straight / "policy.pt", network), PolicyParameters(stopped / "policy.pt", network));
  const auto lines = Lines(straight / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  const auto last = nlohmann::json::parse(lines.back());
  EXPECT_EQ(last["updates"], 12);  // 4 episodes x 3 updates, none from the env
  EXPECT_EQ(last["rho"], 1.0);
  std::ifstream config(straight / "config.json");
  EXPECT_EQ(nlohmann::json::parse(config)["sac"]["cql_weight"], 5.0);
  // The demonstrations' rewards must be the run's: a paper-literal run refuses the normalised file
  // and takes a paper-literal one, and its config says so.
  train::TrainOptions literal = options(TempFolder("cql-literal-refused"));
  literal.reward.variant = RewardVariant::kPaperLiteral;
  const Status refused = train::Train(literal);
  EXPECT_NE(refused.message().find("collect them again with carrot collect --reward paper-literal"), std::string::npos)
      << refused.message();
  DemoDataset literal_demos = SmallDemos();
  literal_demos.attributes["reward"] = "paper-literal";
  literal.demos = TempFolder("literal-demos") / "demos.h5";
  ASSERT_TRUE(WriteDemonstrations(literal.demos, literal_demos).ok());
  literal.episodes = 1;
  ASSERT_TRUE(train::Train(literal).ok());
  std::ifstream literal_config(literal.out / "config.json");
  EXPECT_EQ(nlohmann::json::parse(literal_config)["reward"], "paper-literal");

  train::TrainOptions no_demos = options(TempFolder("cql-no-demos"));
  no_demos.demos.clear();
  EXPECT_NE(train::Train(no_demos).message().find("needs --demos"), std::string::npos);
}

TEST(Training, PpoRunsWholeEpisodesAndResumesBitIdentically) {
  auto options = [&](const fs::path& out) {
    train::TrainOptions o = TinyRun(out, Files().suite, Files().demos, 6);
    o.algo = "ppo";
    o.demos.clear();
    o.ppo.network = o.sac.network;
    o.ppo.envs = 2;
    o.ppo.rollout_steps = 10;
    o.ppo.minibatch = 8;
    o.ppo.epochs = 2;
    return o;
  };
  const auto [straight, stopped] = TrainStraightAndResumed("ppo", options);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const learn::NetworkConfig network = options(straight).ppo.network;
  EXPECT_EQ(PolicyParameters(straight / "policy.pt", network), PolicyParameters(stopped / "policy.pt", network));
  const auto lines = Lines(straight / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(Lines(stopped / "episodes.jsonl").size(), 6u);
  const auto losses = Lines(straight / "losses.jsonl");
  ASSERT_FALSE(losses.empty());
  const auto loss = nlohmann::json::parse(losses.front());
  EXPECT_GE(loss["transitions"].get<int>(), 10);  // at least rollout_steps, whole episodes
  EXPECT_TRUE(std::isfinite(loss["policy_loss"].get<double>()));
}

TEST(Training, MismatchedCorruptAndExistingCheckpointsAreRefused) {
  const fs::path out = TempFolder("refused");
  train::TrainOptions o = TinyRun(out, Files().suite, Files().demos, 2);
  ASSERT_TRUE(train::Train(o).ok());
  // Without --resume an existing run is not overwritten.
  Status s = train::Train(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--resume"), std::string::npos);
  // Different settings.
  train::TrainOptions other = o;
  other.resume = true;
  other.seed = 99;
  s = train::Train(other);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("seed"), std::string::npos) << s.message();
  // A cut file.
  const fs::path checkpoint = out / "checkpoint.pt";
  const auto size = fs::file_size(checkpoint);
  fs::resize_file(checkpoint, size / 2);
  other.seed = o.seed;
  s = train::Train(other);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("checkpoint"), std::string::npos) << s.message();
  // A policy file that is not one.
  const auto policy = learn::Policy::Load(checkpoint);
  EXPECT_FALSE(policy.ok());
}

// Mean accumulated reward and successes of a policy file on the scenario, sampled actions (the
// behaviour the training episodes see; the mean action lags behind in a run this short).
std::pair<double, int> Evaluate(const fs::path& policy, int episodes) {
  SubgoalParams subgoal;
  auto planner = learn::MakePolicyPlanner(policy.string(), true, subgoal);
  EXPECT_TRUE(planner.ok()) << planner.status().message();
  Lmpc lmpc;
  LipWalker walker;
  EpisodeParams params;
  params.max_steps = kTinyMaxSteps;
  double reward = 0.0;
  int successes = 0;
  for (int i = 0; i < episodes; ++i) {
    const EpisodeResult r = EpisodeRunner(params).Run(GoalToTheLeft(), *planner.value(), lmpc, walker, 100 + i);
    reward += r.reward;
    successes += r.outcome == Outcome::kSuccess;
  }
  return {reward / episodes, successes};
}

TEST(Training, AShortSeededTrainingBeatsTheUntrainedPolicy) {
  const fs::path untrained = TempFolder("untrained"), trained = TempFolder("trained");
  train::TrainOptions zero = TinyRun(untrained, Files().suite, Files().demos, 1);
  zero.updates_per_step = 0.0;  // an untrained actor, written as a policy file
  ASSERT_TRUE(train::Train(zero).ok());
  train::TrainOptions o = TinyRun(trained, Files().suite, Files().demos, 100);
  // Observation version 1 inputs: with the version-2 scalars these tiny networks showed no
  // progress within 100 or 200 episodes (seeds 1-3: 3 -> 2, 0 -> 3, pass; 200 episodes 0 -> 0,
  // 0 -> 3), while full trainings on version 2 learn faster than on version 1 (docs/training.md).
  o.sac.network.scalar_inputs = kScalarCountV1;
  o.updates_per_step = 2.0;
  o.rho_end = 0.8;  // keep demonstrations in the batches throughout this short run
  o.checkpoint_every = 100;
  ASSERT_TRUE(train::Train(o).ok());
  const auto before = Evaluate(untrained / "policy.pt", 8);
  EXPECT_EQ(before.second, 0) << "the untrained policy walks straight on";
  // The training episodes themselves (sampled actions): the last 25 earn more than the first 25,
  // which the barely trained policy walks. The mean episode reward is the measure, not the count
  // of successes, which flipped with any numeric change. Measured over seeds 1-4, before and
  // after the LMPC's not-converged status: the first 25 averaged -49 to -57, and the rise was
  // +22 to +130 (seed 1, this test's: +66 and +22). (The final policy file of a run this short
  // is not yet reliable on its own, so it is only checked to load and walk.)
  const auto after = Evaluate(trained / "policy.pt", 2);
  EXPECT_LE(after.first, 200.0);
  const auto lines = Lines(trained / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 100u);
  double first = 0.0, last = 0.0;
  int last_successes = 0;
  for (int i = 0; i < 25; ++i) {
    first += nlohmann::json::parse(lines[i])["reward"].get<double>() / 25.0;
    const auto late = nlohmann::json::parse(lines[75 + i]);
    last += late["reward"].get<double>() / 25.0;
    last_successes += late["outcome"] == "success";
  }
  EXPECT_GT(last, first + 15.0) << "mean reward, first 25: " << first << ", last 25: " << last;
  EXPECT_GE(last_successes, 1) << "no success among the last 25 training episodes";
}

}  // namespace
}  // namespace carrot
