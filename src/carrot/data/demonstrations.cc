#include "carrot/data/demonstrations.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

#include "carrot/core/atomic_file.h"

namespace carrot {
namespace {

constexpr int kChunkRows = 256;
constexpr int kDeflateLevel = 4;

template <typename T>
const H5::PredType& FileType();
template <>
const H5::PredType& FileType<uint8_t>() { return H5::PredType::NATIVE_UINT8; }
template <>
const H5::PredType& FileType<float>() { return H5::PredType::NATIVE_FLOAT; }
template <>
const H5::PredType& FileType<int32_t>() { return H5::PredType::NATIVE_INT32; }

template <typename T>
void WriteColumn(H5::H5File& file, const std::string& name, const std::vector<T>& data, int rows,
                 const std::vector<hsize_t>& row_shape, bool compress) {
  std::vector<hsize_t> dims{static_cast<hsize_t>(rows)};
  dims.insert(dims.end(), row_shape.begin(), row_shape.end());
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DSetCreatPropList properties;
  if (rows > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min<hsize_t>(kChunkRows, static_cast<hsize_t>(rows));
    properties.setChunk(static_cast<int>(chunk.size()), chunk.data());
    if (compress) {
      properties.setShuffle();
      properties.setDeflate(kDeflateLevel);
    }
  }
  H5::DataSet dataset = file.createDataSet(name, FileType<T>(), space, properties);
  if (rows > 0) dataset.write(data.data(), FileType<T>());
}

// A fixed-length, null-terminated string (format 2): its bytes live in the attribute itself.
void WriteStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, value.size() + 1);
  H5::Attribute attribute = object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  attribute.write(type, value);
}

void WriteIntAttribute(H5::H5Object& object, const std::string& name, long long value) {
  H5::Attribute attribute = object.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR));
  attribute.write(H5::PredType::NATIVE_LLONG, &value);
}

std::string Join(const std::vector<std::string>& items, char separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? std::string(1, separator) : "") + items[i];
  return text;
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> items;
  if (text.empty()) return items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, separator);) items.push_back(item);
  return items;
}

// Reads dataset `name`, checking it has `rows` rows of `row_shape` (rows < 0: take its own).
template <typename T>
Status ReadColumn(const H5::H5File& file, const std::string& path, const std::string& name,
                  const std::vector<hsize_t>& row_shape, int* rows, std::vector<T>* out) {
  if (!file.nameExists(name)) return Status::Error(path + ": dataset '" + name + "' is missing");
  H5::DataSet dataset = file.openDataSet(name);
  H5::DataSpace space = dataset.getSpace();
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  space.getSimpleExtentDims(dims.data());
  std::vector<hsize_t> expected_row(dims.begin() + std::min<std::size_t>(1, dims.size()), dims.end());
  if (rank != static_cast<int>(row_shape.size()) + 1 || expected_row != row_shape) {
    return Status::Error(path + ": dataset '" + name + "' has the wrong shape");
  }
  if (*rows < 0) *rows = static_cast<int>(dims[0]);
  if (static_cast<int>(dims[0]) != *rows) {
    return Status::Error(path + ": dataset '" + name + "' has " + std::to_string(dims[0]) + " rows, expected " +
                         std::to_string(*rows));
  }
  std::size_t count = static_cast<std::size_t>(*rows);
  for (hsize_t d : row_shape) count *= d;
  out->resize(count);
  if (count > 0) dataset.read(out->data(), FileType<T>());
  return Status::Ok();
}

bool LooksLikeHdf5(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  return in.gcount() == 8 && std::equal(signature, signature + 8, "\x89HDF\r\n\x1a\n");
}

// Widens a version-2 dataset's scalar rows (14) to version 3's 17: the progress memory and the
// steps walked, recomputed from each episode's goal distances in step order by the env's own
// ProgressMemory (on the stored float32 values). Rows of one episode must be consecutive.
constexpr float kMaxGoalDistance = 1e6f;  // m: keeps every difference of two within float range

Status AddProgressMemory(DemoDataset* dataset) {
  const int n = dataset->size();
  if (dataset->scalars.size() != static_cast<std::size_t>(n) * kScalarCountV2 ||
      dataset->next_scalars.size() != dataset->scalars.size() || dataset->step.size() != static_cast<std::size_t>(n) ||
      dataset->episode.size() != static_cast<std::size_t>(n)) {
    return Status::Error("demonstration arrays have inconsistent lengths");
  }
  auto widen = [&](const std::vector<float>& narrow, int row, const ProgressMemory& memory, int64_t steps, float* out) {
    std::copy_n(narrow.begin() + static_cast<std::ptrdiff_t>(row) * kScalarCountV2, kScalarCountV2, out);
    out[kStallSteps] = static_cast<float>(memory.steps_since_progress);
    out[kGoalRetreat] = static_cast<float>(out[kGoalDistance] - memory.best_goal_distance);
    out[kElapsedSteps] = static_cast<float>(steps);
  };
  std::vector<float> scalars(static_cast<std::size_t>(n) * kScalarCountV3), next(scalars.size());
  ProgressMemory memory;
  for (int i = 0; i < n; ++i) {
    const float goal = dataset->scalars[static_cast<std::size_t>(i) * kScalarCountV2 + kGoalDistance];
    const float next_goal = dataset->next_scalars[static_cast<std::size_t>(i) * kScalarCountV2 + kGoalDistance];
    for (float distance : {goal, next_goal}) {
      if (!(distance >= 0.0f && distance <= kMaxGoalDistance))
        return Status::Error("row " + std::to_string(i) + ": d_g is not a distance (" + std::to_string(distance) + ")");
    }
    const int64_t step = dataset->step[i];  // 64 bits: step + 1 of any stored value
    if (step == 0) {
      memory.Reset(goal);
    } else if (i > 0 && dataset->episode[i] == dataset->episode[i - 1] && step == int64_t{dataset->step[i - 1]} + 1) {
      memory.Update(goal);
    } else {
      return Status::Error("row " + std::to_string(i) +
                           ": an episode's rows are not consecutive steps from 0, so the version-3 progress memory "
                           "cannot be recomputed: collect the demonstrations again with `carrot collect`");
    }
    widen(dataset->scalars, i, memory, step, scalars.data() + static_cast<std::size_t>(i) * kScalarCountV3);
    ProgressMemory after = memory;
    after.Update(next_goal);
    widen(dataset->next_scalars, i, after, step + 1, next.data() + static_cast<std::size_t>(i) * kScalarCountV3);
  }
  dataset->scalars = std::move(scalars);
  dataset->next_scalars = std::move(next);
  return Status::Ok();
}

// Widens rows of `width` scalars to this carrot's kScalarCount with zeros: the guide's action of
// observation version 4, which a collection without a guide does not have.
void PadScalars(int width, std::vector<float>* rows) {
  if (width == kScalarCount) return;
  const std::size_t n = rows->size() / width;
  std::vector<float> wide(n * kScalarCount, 0.0f);
  for (std::size_t i = 0; i < n; ++i) std::copy_n(rows->begin() + i * width, width, wide.begin() + i * kScalarCount);
  *rows = std::move(wide);
}

}  // namespace

void DemoDataset::Add(const Observation& observation, const SubgoalAction& action, double reward,
                      const Observation& next, bool terminal, bool timeout, int episode_index, int step_index,
                      int scenario_index) {
  grids.insert(grids.end(), observation.grid.cells().begin(), observation.grid.cells().end());
  next_grids.insert(next_grids.end(), next.grid.cells().begin(), next.grid.cells().end());
  for (double v : observation.scalars) scalars.push_back(static_cast<float>(v));
  for (double v : next.scalars) next_scalars.push_back(static_cast<float>(v));
  actions.push_back(static_cast<float>(action.distance));
  actions.push_back(static_cast<float>(action.direction));
  rewards.push_back(static_cast<float>(reward));
  terminals.push_back(terminal ? 1 : 0);
  timeouts.push_back(timeout ? 1 : 0);
  episode.push_back(episode_index);
  step.push_back(step_index);
  scenario.push_back(scenario_index);
}

Status DemoDataset::Validate() const {
  const std::size_t n = rewards.size();
  const bool ok = grids.size() == n * kGridCells && next_grids.size() == n * kGridCells &&
                  scalars.size() == n * kScalarCount && next_scalars.size() == n * kScalarCount &&
                  actions.size() == n * 2 && terminals.size() == n && timeouts.size() == n && episode.size() == n &&
                  step.size() == n && scenario.size() == n;
  if (!ok) return Status::Error("demonstration arrays have inconsistent lengths");
  for (int32_t s : scenario) {
    if (s < 0 || s >= static_cast<int32_t>(scenario_names.size())) {
      return Status::Error("demonstration scenario index out of range");
    }
  }
  // What a collection writes: finite numbers, cells and flags 0 or 1, indices >= 0. The first
  // value that is not names its dataset and row.
  const auto bad = [](const char* column, std::size_t index, std::size_t width, const char* what) {
    return Status::Error(std::string("dataset '") + column + "', row " + std::to_string(index / width) + ": " + what);
  };
  for (const auto& [column, values, width] :
       {std::tuple{"/observations/scalars", &scalars, std::size_t{kScalarCount}},
        std::tuple{"/next_observations/scalars", &next_scalars, std::size_t{kScalarCount}},
        std::tuple{"/actions", &actions, std::size_t{2}}, std::tuple{"/rewards", &rewards, std::size_t{1}}}) {
    for (std::size_t i = 0; i < values->size(); ++i)
      if (!std::isfinite((*values)[i])) return bad(column, i, width, "a value is not finite");
  }
  for (const auto& [column, values, width] :
       {std::tuple{"/observations/grid", &grids, std::size_t{kGridCells}},
        std::tuple{"/next_observations/grid", &next_grids, std::size_t{kGridCells}},
        std::tuple{"/terminals", &terminals, std::size_t{1}}, std::tuple{"/timeouts", &timeouts, std::size_t{1}}}) {
    for (std::size_t i = 0; i < values->size(); ++i)
      if ((*values)[i] > 1) return bad(column, i, width, "a value is neither 0 nor 1");
  }
  for (const auto& [column, values] : {std::pair{"/infos/episode", &episode}, std::pair{"/infos/step", &step}}) {
    for (std::size_t i = 0; i < values->size(); ++i)
      if ((*values)[i] < 0) return bad(column, i, 1, "a negative index");
  }
  return Status::Ok();
}

Status WriteDemonstrations(const std::filesystem::path& path, const DemoDataset& dataset) {
  if (Status valid = dataset.Validate(); !valid.ok()) return Status::Error(path.string() + ": " + valid.message());
  const std::string scenario_names = Join(dataset.scenario_names, ',');
  std::map<std::string, std::string> strings = dataset.attributes;
  strings["scenario_names"] = scenario_names;
  for (const auto& [key, value] : strings) {
    if (value.size() >= kMaxDemoAttributeBytes) {
      return Status::Error(path.string() + ": attribute '" + key + "' would hold " + std::to_string(value.size()) +
                           " bytes, more than the " + std::to_string(kMaxDemoAttributeBytes) +
                           " an HDF5 attribute holds (fewer or shorter scenario names)");
    }
  }
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  const std::filesystem::path temporary = TemporarySibling(path);
  const int n = dataset.size();
  const std::vector<hsize_t> grid{64, 64}, scalars{kScalarCount}, actions{2}, none{};
  try {
    H5::Exception::dontPrint();
    H5::H5File file(temporary.string(), H5F_ACC_TRUNC);
    file.createGroup("/observations");
    file.createGroup("/next_observations");
    file.createGroup("/infos");
    WriteColumn(file, "/observations/grid", dataset.grids, n, grid, true);
    WriteColumn(file, "/observations/scalars", dataset.scalars, n, scalars, true);
    WriteColumn(file, "/next_observations/grid", dataset.next_grids, n, grid, true);
    WriteColumn(file, "/next_observations/scalars", dataset.next_scalars, n, scalars, true);
    WriteColumn(file, "/actions", dataset.actions, n, actions, true);
    WriteColumn(file, "/rewards", dataset.rewards, n, none, true);
    WriteColumn(file, "/terminals", dataset.terminals, n, none, true);
    WriteColumn(file, "/timeouts", dataset.timeouts, n, none, true);
    WriteColumn(file, "/infos/episode", dataset.episode, n, none, true);
    WriteColumn(file, "/infos/step", dataset.step, n, none, true);
    WriteColumn(file, "/infos/scenario", dataset.scenario, n, none, true);
    H5::Group root = file.openGroup("/");
    WriteStringAttribute(root, "format", kDemoFormat);
    WriteIntAttribute(root, "format_version", kDemoFormatVersion);
    WriteIntAttribute(root, "transitions", n);
    std::vector<std::string> names(ScalarNames().begin(), ScalarNames().end());
    WriteStringAttribute(root, "scalar_names", Join(names, ','));
    WriteStringAttribute(root, "action_names", "d_c,phi_c");
    WriteStringAttribute(root, "scenario_names", scenario_names);
    for (const auto& [key, value] : dataset.attributes) WriteStringAttribute(root, key, value);
    WriteIntAttribute(root, "complete", 1);  // last: a file without it was not finished
    file.close();
  } catch (const H5::Exception& e) {
    std::filesystem::remove(temporary, error);
    return Status::Error(path.string() + ": cannot write HDF5 (" + e.getDetailMsg() + ")");
  }
  return CommitTemporary(temporary, path);
}

StatusOr<DemoDataset> ReadDemonstrations(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::is_regular_file(path)) return Status::Error(name + ": no such file");
  if (!LooksLikeHdf5(path)) return Status::Error(name + ": not an HDF5 file");
  DemoDataset dataset;
  try {
    H5::Exception::dontPrint();
    H5::H5File file(name, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    auto int_attribute = [&](const std::string& key, long long* value) {
      if (!root.attrExists(key)) return false;
      H5::Attribute attribute = root.openAttribute(key);
      if (attribute.getTypeClass() != H5T_INTEGER) return false;
      attribute.read(H5::PredType::NATIVE_LLONG, value);
      return true;
    };
    // The version first (an integer): it says whether variable-length strings may be read. A
    // versioned file of another format holding one is refused before anything is read; in a file
    // without a version they are never read.
    long long version = 0, complete = 0, transitions = -1;
    const bool versioned = int_attribute("format_version", &version);
    const bool variable_strings = version == kDemoFormatVariableStrings;
    const auto is_variable = [](const H5::Attribute& attribute) {
      return attribute.getTypeClass() == H5T_STRING && attribute.getStrType().isVariableStr();
    };
    if (versioned && !variable_strings) {
      for (int i = 0; i < root.getNumAttrs(); ++i) {
        const H5::Attribute attribute = root.openAttribute(static_cast<unsigned>(i));
        if (is_variable(attribute)) {
          return Status::Error(name + ": attribute '" + attribute.getName() +
                               "' is a variable-length string, which a format " + std::to_string(version) +
                               " file does not hold (corrupt or not written by carrot)");
        }
      }
    }
    auto string_attribute = [&](const std::string& key, std::string* value) {
      if (!root.attrExists(key)) return false;
      H5::Attribute attribute = root.openAttribute(key);
      if (attribute.getTypeClass() != H5T_STRING || (!variable_strings && is_variable(attribute))) return false;
      attribute.read(attribute.getStrType(), *value);
      return true;
    };
    std::string format;
    if (!string_attribute("format", &format) || format != kDemoFormat) {
      return Status::Error(name + ": not a carrot demonstration file (attribute 'format' is not '" +
                           std::string(kDemoFormat) + "')");
    }
    if (!versioned || (version != kDemoFormatVersion && version != kDemoFormatVariableStrings)) {
      return Status::Error(name + ": unsupported format_version " + std::to_string(version) + " (this carrot reads " +
                           std::to_string(kDemoFormatVariableStrings) + " and " + std::to_string(kDemoFormatVersion) +
                           ")");
    }
    if (!int_attribute("complete", &complete) || complete != 1) {
      return Status::Error(name + ": incomplete file (the writer did not finish)");
    }
    if (!int_attribute("transitions", &transitions)) return Status::Error(name + ": attribute 'transitions' missing");
    std::string scalar_names;
    string_attribute("scalar_names", &scalar_names);
    const std::vector<std::string> names = Split(scalar_names, ',');
    const std::vector<std::string> expected(ScalarNames().begin(), ScalarNames().end());
    const std::vector<std::string> version2(expected.begin(), expected.begin() + kScalarCountV2);
    const std::vector<std::string> version3(expected.begin(), expected.begin() + kScalarCountV3);
    if (names != expected && names != version3 && names != version2) {
      return Status::Error(name + ": attribute 'scalar_names' does not match this carrot's observation layout (" +
                           std::to_string(expected.size()) + " scalars, observation version 4, or the first " +
                           std::to_string(kScalarCountV3) + " of version 3 or " + std::to_string(kScalarCountV2) +
                           " of version 2): collect the demonstrations again with `carrot collect`");
    }
    const int width = static_cast<int>(names.size());
    std::string scenario_names;
    string_attribute("scenario_names", &scenario_names);
    dataset.scenario_names = Split(scenario_names, ',');
    int rows = static_cast<int>(transitions);
    const std::vector<hsize_t> grid{64, 64}, scalars{static_cast<hsize_t>(width)}, actions{2}, none{};
    for (Status s : {ReadColumn(file, name, "/observations/grid", grid, &rows, &dataset.grids),
                     ReadColumn(file, name, "/observations/scalars", scalars, &rows, &dataset.scalars),
                     ReadColumn(file, name, "/next_observations/grid", grid, &rows, &dataset.next_grids),
                     ReadColumn(file, name, "/next_observations/scalars", scalars, &rows, &dataset.next_scalars),
                     ReadColumn(file, name, "/actions", actions, &rows, &dataset.actions),
                     ReadColumn(file, name, "/rewards", none, &rows, &dataset.rewards),
                     ReadColumn(file, name, "/terminals", none, &rows, &dataset.terminals),
                     ReadColumn(file, name, "/timeouts", none, &rows, &dataset.timeouts),
                     ReadColumn(file, name, "/infos/episode", none, &rows, &dataset.episode),
                     ReadColumn(file, name, "/infos/step", none, &rows, &dataset.step),
                     ReadColumn(file, name, "/infos/scenario", none, &rows, &dataset.scenario)}) {
      if (!s.ok()) return s;
    }
    int stored = width;  // scalars per row in memory so far
    if (width == kScalarCountV2) {
      if (Status widened = AddProgressMemory(&dataset); !widened.ok()) return Status::Error(name + ": " + widened.message());
      stored = kScalarCountV3;
    }
    PadScalars(stored, &dataset.scalars);
    PadScalars(stored, &dataset.next_scalars);
    const int attributes = root.getNumAttrs();
    for (int i = 0; i < attributes; ++i) {
      H5::Attribute attribute = root.openAttribute(static_cast<unsigned>(i));
      if (attribute.getTypeClass() != H5T_STRING || (!variable_strings && is_variable(attribute))) continue;
      std::string value;
      attribute.read(attribute.getStrType(), value);
      const std::string key = attribute.getName();
      if (key != "format" && key != "scalar_names" && key != "action_names" && key != "scenario_names") {
        dataset.attributes[key] = value;
      }
    }
  } catch (const H5::Exception& e) {
    return Status::Error(name + ": cannot read the HDF5 file (truncated or corrupt?): " + e.getDetailMsg());
  }
  if (Status valid = dataset.Validate(); !valid.ok()) return Status::Error(name + ": " + valid.message());
  return dataset;
}

StatusOr<RewardVariant> DemoRewardVariant(const DemoDataset& dataset, const std::filesystem::path& path) {
  const auto found = dataset.attributes.find("reward");
  if (found == dataset.attributes.end()) return RewardVariant::kNormalised;
  if (auto variant = ParseRewardVariant(found->second)) return *variant;
  return Status::Error(path.string() + ": attribute 'reward' is '" + found->second +
                       "', not a reward variant (" + RewardVariantList() + ")");
}

std::string GuideCorrectionText(double share) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", share);
  return text;
}

Status CheckDemoGuide(const DemoDataset& dataset, const std::filesystem::path& path, const std::string& view,
                      double share) {
  const auto attribute = [&](const char* key) {
    const auto found = dataset.attributes.find(key);
    return found == dataset.attributes.end() ? std::string() : found->second;
  };
  const std::string demo_view = attribute("guide_view");
  if (demo_view == view) {
    if (view.empty()) return Status::Ok();
    char* end = nullptr;
    const std::string text = attribute("guide_correction");
    const double demo_share = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') {
      return Status::Error(path.string() + ": attribute 'guide_correction' is '" + text + "', not a number");
    }
    if (std::abs(demo_share - share) <= 1e-9 * share) return Status::Ok();
    const std::string run_share = GuideCorrectionText(share);
    return Status::Error(path.string() + ": its actions correct the guide over " + text + " of the half range and this run's over " +
                         run_share + ": collect them again with carrot collect --guide-view " + view + " --guide-correction " + run_share);
  }
  if (demo_view.empty()) {
    return Status::Error(path.string() + ": collected without a guide, so its actions are not corrections of this run's guide (view " +
                         view + "): collect them again with carrot collect --guide-view " + view);
  }
  if (view.empty()) {
    return Status::Error(path.string() + ": collected with a guide (view " + demo_view +
                         "), so its actions are corrections: they train a guided policy only (--observation-version 4 --guide-view " +
                         demo_view + ")");
  }
  return Status::Error(path.string() + ": its actions correct a guide with view " + demo_view + " and this run's guide has view " +
                       view + ": collect them again with carrot collect --guide-view " + view);
}

}  // namespace carrot
