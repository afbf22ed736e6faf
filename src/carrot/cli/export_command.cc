// carrot export: a policy as TorchScript or ONNX, with policy_contract.json beside it
// (docs/python.md "Policy export").
#include <cstdio>
#include <filesystem>

#include "carrot/cli/commands.h"
#include "carrot/cli/common.h"
#include "carrot/cli/subprocess.h"
#include "carrot/core/atomic_file.h"
#include "carrot/core/data_path.h"
#include "carrot/learn/policy.h"
#include "carrot/learn/policy_export.h"
#include "carrot/sim/navigation_env.h"

namespace carrot::cli {
namespace {

namespace fs = std::filesystem;

// python3-torch's exporter on the TorchScript module, then python3-onnx's checker; argv: the
// TorchScript file, the ONNX file to write, the scalar count. Batch size stays dynamic.
constexpr const char* kOnnxScript = R"(
import sys
import warnings
import onnx
import torch
warnings.simplefilter("ignore")  # the exporter's notes on script modules are not the user's business
source, target, scalar_count = sys.argv[1], sys.argv[2], int(sys.argv[3])
module = torch.jit.load(source)
grid = torch.zeros(1, 64, 64)
scalars = torch.zeros(1, scalar_count, dtype=torch.float64)
torch.onnx.export(module, (grid, scalars), target, input_names=["grid", "scalars"], output_names=["action"],
                  dynamic_axes={"grid": {0: "B"}, "scalars": {0: "B"}, "action": {0: "B"}}, opset_version=13)
onnx.checker.check_model(onnx.load(target))
)";

}  // namespace

void AddExportCommand(CLI::App& app) {
  auto* command = app.add_subcommand("export", "Write a policy as TorchScript or ONNX, with policy_contract.json beside it");
  struct Options {
    std::string policy = learn::kDefaultPolicyPath;
    std::string format = "torchscript";
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  command->add_option("policy", o->policy, "policy file (default: the committed policies/sac-demo/policy.pt)");
  command->add_option("--format", o->format, "torchscript (LibTorch / torch.jit.load) or onnx (python3-torch's exporter)")
      ->check(CLI::IsMember({"torchscript", "onnx"}));
  command->add_option("--out", o->out, "file to write; policy_contract.json goes into the same folder")->required();
  command->add_flag("--quiet", o->quiet, "no summary line on stderr");
  command->footer(
      "The module maps raw observations to actions: forward(grid [B,64,64] of 0/1, scalars [B,19] raw SI) -> [B,2]\n"
      "float64 (d_c m, phi_c rad), the deterministic action carrot takes (a guided policy's: a correction of its guide's). The contract lists the scalar order,\n"
      "units and normalisation, the grid geometry, the action bounds and the policy's provenance.");
  command->callback([o]() {
    const fs::path policy = o->policy == learn::kDefaultPolicyPath ? FindDataPath(o->policy) : fs::path(o->policy);
    const fs::path out(o->out);
    const fs::path contract_path = out.parent_path() / "policy_contract.json";
    // ONNX is converted from the TorchScript module, written beside the target for the exporter.
    const fs::path script_module =
        o->format == "torchscript" ? out : TemporarySibling(fs::path(out.string() + ".pt"));
    const auto contract = learn::ExportTorchScript(policy, script_module);
    if (!contract.ok()) Fail(contract.status().message());
    if (o->format == "onnx") {
      const fs::path onnx = TemporarySibling(out);
      const ProcessResult exported =
          RunProcess({PythonInterpreter(), "-c", kOnnxScript, script_module.string(), onnx.string(),
                      std::to_string(kScalarCount)},
                     ProcessIo{});
      fs::remove(script_module);
      if (!exported.ok()) {
        fs::remove(onnx);
        Fail(out.string() + ": the ONNX export failed (" + exported.Describe() +
             "; it needs python3-torch and python3-onnx, or CARROT_PYTHON set to a Python with both)");
      }
      const Status committed = CommitTemporary(onnx, out);
      if (!committed.ok()) Fail(committed.message());
    }
    const Status written = WriteFileAtomically(contract_path, contract.value() + "\n");
    if (!written.ok()) Fail(written.message());
    if (!o->quiet)
      std::fprintf(stderr, "carrot export: wrote %s (%s, %.1f kB) and %s\n", out.c_str(), o->format.c_str(),
                   fs::file_size(out) / 1024.0, contract_path.c_str());
  });
}

}  // namespace carrot::cli
