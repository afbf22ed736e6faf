#include "carrot/body/walker_config.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "carrot/core/yaml_fields.h"

namespace carrot {
namespace {

// A numeric setting: its key, its member and the interval it must lie in.
struct Field {
  const char* key;
  double MujocoWalkerParams::*member;
  double low, high;
  const char* unit;
};

constexpr double kBig = 1e12;

const std::array<Field, 28>& Fields() {
  static const std::array<Field, 28> fields = {{
      {"swing_height", &MujocoWalkerParams::swing_height, 0.0, 0.5, "m"},
      {"landing_depth", &MujocoWalkerParams::landing_depth, 0.0, 0.05, "m"},
      {"touchdown_phase", &MujocoWalkerParams::touchdown_phase, 0.0, 1.0, "fraction of the step"},
      {"touchdown_distance", &MujocoWalkerParams::touchdown_distance, 0.0, 1.0, "m"},
      {"late_touchdown_phase", &MujocoWalkerParams::late_touchdown_phase, 0.0, 1.0, "fraction of the step"},
      {"fall_height", &MujocoWalkerParams::fall_height, 0.0, 2.0, "m"},
      {"fall_tilt", &MujocoWalkerParams::fall_tilt, 0.0, 3.2, "rad"},
      {"start_shift", &MujocoWalkerParams::start_shift, 0.0, 1.0, "fraction"},
      {"settle_time", &MujocoWalkerParams::settle_time, 0.0, 60.0, "s"},
      {"record_period", &MujocoWalkerParams::record_period, 0.001, 10.0, "s"},
      {"push_duration", &MujocoWalkerParams::push_duration, 0.001, 0.4, "s"},
      {"com_height_kp", &MujocoWalkerParams::com_height_kp, 0.0, kBig, "1/s^2"},
      {"com_height_kd", &MujocoWalkerParams::com_height_kd, 0.0, kBig, "1/s"},
      {"balance_kp", &MujocoWalkerParams::balance_kp, 0.0, kBig, "1/s^2"},
      {"balance_kd", &MujocoWalkerParams::balance_kd, 0.0, kBig, "1/s"},
      {"torso_kp", &MujocoWalkerParams::torso_kp, 0.0, kBig, "1/s^2"},
      {"torso_kd", &MujocoWalkerParams::torso_kd, 0.0, kBig, "1/s"},
      {"swing_kp", &MujocoWalkerParams::swing_kp, 0.0, kBig, "1/s^2"},
      {"swing_kd", &MujocoWalkerParams::swing_kd, 0.0, kBig, "1/s"},
      {"contact_kd", &MujocoWalkerParams::contact_kd, 0.0, kBig, "1/s"},
      {"com_weight", &MujocoWalkerParams::com_weight, 0.0, kBig, "weight"},
      {"torso_weight", &MujocoWalkerParams::torso_weight, 0.0, kBig, "weight"},
      {"swing_weight", &MujocoWalkerParams::swing_weight, 0.0, kBig, "weight"},
      {"acceleration_weight", &MujocoWalkerParams::acceleration_weight, 1e-12, kBig, "weight"},
      {"force_weight", &MujocoWalkerParams::force_weight, 1e-12, kBig, "weight"},
      {"moment_weight", &MujocoWalkerParams::moment_weight, 0.0, kBig, "weight"},
      {"yaw_moment_weight", &MujocoWalkerParams::yaw_moment_weight, 0.0, kBig, "weight"},
      {"load_weight", &MujocoWalkerParams::load_weight, 0.0, kBig, "weight"},
  }};
  return fields;
}

std::string Interval(const Field& field) {
  char text[96];
  if (field.high >= kBig) {
    std::snprintf(text, sizeof(text), ">= %g", field.low);
  } else {
    std::snprintf(text, sizeof(text), "in [%g, %g]", field.low, field.high);
  }
  return text;
}

}  // namespace

StatusOr<MujocoWalkerParams> LoadMujocoWalkerConfig(const std::string& path, const MujocoWalkerParams& base) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot read the walker configuration file");
  std::stringstream text;
  text << in.rdbuf();
  MujocoWalkerParams params = base;
  try {
    const YAML::Node root = YAML::Load(text.str());
    if (root.IsNull()) return params;  // an empty file keeps every default
    if (!root.IsMap()) return Status::Error(path + ": expected a map of walker settings (docs/mujoco.md)");
    std::set<std::string> keys = {"model"};
    for (const Field& field : Fields()) keys.insert(field.key);
    yaml::RefuseUnknownKeys(root, "", keys);
    for (const Field& field : Fields()) {
      const YAML::Node node = root[field.key];
      if (!node) continue;
      const double value = yaml::Number(node, field.key);
      if (value < field.low || value > field.high) yaml::Fail(field.key, "must be " + Interval(field));
      params.*field.member = value;
    }
    if (const YAML::Node node = root["model"]) {
      params.model_path = yaml::Text(node, "model");
    }
  } catch (const yaml::FieldError& error) {
    return Status::Error(path + ": " + error.entry + ": " + error.problem);
  } catch (const YAML::Exception& error) {
    return Status::Error(path + ": malformed YAML: " + error.msg);
  }
  return params;
}

std::string MujocoWalkerConfigYaml(const MujocoWalkerParams& params) {
  std::ostringstream out;
  out.precision(12);
  out << "# carrot MuJoCo walker settings (docs/mujoco.md); every key is optional.\n";
  out << "model: " << yaml::Quoted(params.model_path) << "  # MJCF file; empty: the embedded carrot biped\n";
  for (const Field& field : Fields()) {
    out << field.key << ": " << params.*field.member << "  # " << field.unit << ", " << Interval(field) << "\n";
  }
  return out.str();
}

}  // namespace carrot
