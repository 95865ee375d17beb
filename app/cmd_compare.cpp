// duorender compare REF TEST [--json OUT.json] [--max-rmse X] [--min-objectid-agreement F]
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/report/comparison_report.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"

namespace duo::app {
namespace {

struct CompareArgs {
  std::string reference, test, json;
  std::optional<double> max_rmse, min_agreement;
};

int run_compare(const CompareArgs& args) {
  const Image reference = read_image(args.reference);
  const Image test = read_image(args.test);
  Comparison c;
  try {
    c = compare_images(reference, test);
  } catch (const InputError& e) {
    throw InputError(args.reference + " vs " + args.test + ": " + e.what());
  }
  if (!args.json.empty()) write_text_atomically(args.json, comparison_json(c, reference, test).dump(2) + "\n");
  std::cout << comparison_summary(c, reference, test);

  int status = 0;
  if (args.max_rmse && !(c.beauty_rmse <= *args.max_rmse)) {
    std::cout << "FAIL: beauty RMSE " << c.beauty_rmse << " > " << *args.max_rmse << "\n";
    status = 1;
  }
  if (args.min_agreement && !(c.objectid_agreement >= *args.min_agreement)) {
    std::cout << "FAIL: objectid agreement " << c.objectid_agreement << " < " << *args.min_agreement << "\n";
    status = 1;
  }
  return status;
}

}  // namespace

Subcommand add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Measure how a test image differs from a reference");
  cmd->add_option("reference", args->reference, "Reference EXR (usually the ray tracer's)")->required();
  cmd->add_option("test", args->test, "Test EXR (usually the rasterizer's)")->required();
  cmd->add_option("--json", args->json, "Write the metrics as JSON to this file");
  cmd->add_option("--max-rmse", args->max_rmse, "Exit 1 when beauty RMSE exceeds this (linear radiance)");
  cmd->add_option("--min-objectid-agreement", args->min_agreement,
                  "Exit 1 when the fraction of pixels whose objectid agree is below this, in [0, 1]")
      ->check(CLI::Range(0.0, 1.0));
  return {cmd, [args] { return run_compare(*args); }};
}

}  // namespace duo::app
