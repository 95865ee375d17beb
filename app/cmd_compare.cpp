// duorender compare REF TEST [--json OUT.json] [--heatmap OUT.png] [--html OUT.html]
//                  [--mask M] [--metrics LIST] [--ppd P] [--fail METRIC>VALUE ...]
//                  [--frames A..B: REF and TEST printf patterns of two sequences]
#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "app/commands.h"
#include "common/util/frame_range.h"
#include "common/image/image_io.h"
#include "common/image/rgb8_image.h"
#include "common/metrics/comparison.h"
#include "common/report/animated_png.h"
#include "common/report/sequence_comparison.h"
#include "common/report/html_report.h"
#include "common/report/comparison_page.h"
#include "common/report/comparison_report.h"
#include "common/report/thresholds.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"

namespace duo::app {
namespace {

struct CompareArgs {
  std::string reference, test, json, heatmap, html, mask = "auto", metrics = "all";
  double ppd = 67.02;
  std::vector<std::string> fail;
  std::string frames;  // REF and TEST printf patterns, these frames of them
};

// compare_images with both files named in its errors, a size mismatch kept
// apart (its own exit code).
Comparison compare_files(const Image& reference, const Image& test, const std::string& reference_path,
                         const std::string& test_path, const CompareOptions& options) {
  try {
    return compare_images(reference, test, options);
  } catch (const SizeMismatchError& e) {
    throw SizeMismatchError(reference_path + " vs " + test_path + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(reference_path + " vs " + test_path + ": " + e.what());
  }
}

// compare --frames: each frame pair's comparison (compare.json's keys, under
// "frames"), and the sequence's temporal metrics (common/metrics/temporal.h)
// under "temporal" and "shadow.<light>.flip_rate"; --heatmap the instability
// map; --html a page with the last pair, a strip of up to 8 frames of each
// sequence, the per-frame FLIP and the instability map. "all" runs from
// frame 0 while the reference pattern names a file.
int run_compare_frames(const CompareArgs& args, const std::vector<Threshold>& thresholds, const CompareOptions& options) {
  // An explicit range is unbounded here: its files say whether they exist.
  int count = std::numeric_limits<int>::max();
  if (args.frames == "all") {
    count = 0;
    while (std::filesystem::exists(frame_path(args.reference, count))) ++count;
    if (count == 0) throw InputError(frame_path(args.reference, 0) + ": no such file (the sequence's frame 0)");
  }
  const auto [first, last] = frame_range(args.frames, count);
  const std::filesystem::path inputs[] = {args.reference, args.test, args.mask};
  for (const std::string& out : {args.json, args.heatmap, args.html})
    if (!out.empty()) prepare_output(out, inputs);
  SequenceComparison sequence_json;
  // The page's strip: up to 8 frames, evenly spread, kept with the last pair.
  const int strip_step = std::max(1, (last - first + 8) / 8);
  std::vector<std::pair<Image, Image>> kept;
  std::vector<Rgb8Image> played_reference, played_test;  // --html: every frame, for the animated previews
  double frame_rate = 0.0;                               // the render's, from the EXR metadata
  ReportSequence sequence;
  sequence.series_name = "beauty.flip";
  for (int frame = first; frame <= last; ++frame) {
    const std::string ref_path = frame_path(args.reference, frame), test_path = frame_path(args.test, frame);
    Image reference = read_image(ref_path), test = read_image(test_path);
    const Comparison c = compare_files(reference, test, ref_path, test_path, options);
    const nlohmann::json* frame_json = nullptr;
    try {
      frame_json = &sequence_json.add(frame, c, reference, test);
    } catch (const InputError& e) {
      throw InputError(ref_path + " vs " + test_path + ": " + e.what());
    }
    const bool flip = (*frame_json)["beauty"].contains("flip");
    if (flip) sequence.series.emplace_back(frame, (*frame_json)["beauty"]["flip"].get<double>());
    if (!args.html.empty()) {
      played_reference.push_back(tonemapped_beauty(reference));
      played_test.push_back(tonemapped_beauty(test));
      if (const auto rate = reference.metadata.find("frame_rate"); rate != reference.metadata.end() && frame_rate <= 0.0)
        frame_rate = std::atof(rate->second.c_str());
    }
    if (!args.html.empty() && ((frame - first) % strip_step == 0 || frame == last)) {
      sequence.frames.push_back(frame);
      kept.emplace_back(std::move(reference), std::move(test));
    }
    std::printf("frame %d: beauty flip %s\n", frame, flip ? (*frame_json)["beauty"]["flip"].dump().c_str() : "-");
  }
  const TemporalResult t = sequence_json.temporal();
  const nlohmann::json json = sequence_json.json();
  std::vector<std::string> failures;
  for (const Threshold& th : thresholds)
    if (std::string failure = th.check(json); !failure.empty()) failures.push_back(std::move(failure));
  if (!args.json.empty()) write_text_atomically(args.json, json.dump(2) + "\n");
  if (!args.heatmap.empty()) write_bytes_atomically(args.heatmap, instability_png(t.on_screen.instability_map, t.width, t.height));
  if (!args.html.empty()) {
    ReportPage page;
    page.title = "sequence: " + args.test + " against " + args.reference;
    page.comparison = {{"temporal", json["temporal"]}};
    if (json.contains("shadow")) page.comparison["shadow"] = json["shadow"];
    for (const auto& [reference, test] : kept) sequence.reference.push_back(&reference), sequence.test.push_back(&test);
    page.reference = {"reference, frame " + std::to_string(last), sequence.reference.back()};
    page.test = {"test, frame " + std::to_string(last), sequence.test.back()};
    // Played at the animation's rate (render --frames records it).
    const double fps = frame_rate > 0.0 && frame_rate <= 1000.0 ? frame_rate : kPreviewFallbackFps;
    sequence.reference_preview = encode_animated_png(played_reference, fps);
    sequence.test_preview = encode_animated_png(played_test, fps);
    page.sequence = sequence;
    page.heatmaps.push_back({"temporal instability (|Δ test − Δ reference| per pixel, its mean over the steps)",
                             t.on_screen.instability_map, t.width, t.height,
                             instability_scale(t.on_screen.instability_map)});
    page.definitions = temporal_definitions();
    write_text_atomically(args.html, html_report(page));
  }
  const auto print = [](const TemporalMeasures& m, const std::string& after_instability) {
    std::printf("instability %.6g%s", m.instability, after_instability.c_str());
    if (m.ao_instability) std::printf(", ao instability %.6g", *m.ao_instability);
    for (const auto& [light, rate] : m.flip_rate)
      std::printf(", shadow %s flip rate %.4f %% (missed %.4f %%)", light.c_str(), 100.0 * rate,
                  100.0 * m.missed_flip_rate.at(light));
  };
  std::printf("temporal: ");
  print(t.on_screen, " over " + std::to_string(t.steps) + " frame steps");
  if (t.reprojected) {
    std::printf("; reprojected (%.1f %% judged): ", 100.0 * t.reprojected->judged);
    print(*t.reprojected, "");
  }
  std::printf("\n");
  for (const std::string& failure : failures) std::cout << failure << "\n";
  return failures.empty() ? 0 : 1;
}

int run_compare(const CompareArgs& args) {
  std::vector<Threshold> thresholds;
  for (const std::string& f : args.fail) thresholds.push_back(Threshold::parse(f));
  const CompareOptions options{MaskSpec::parse(args.mask), args.ppd, MetricSelection::parse(args.metrics)};
  if (!args.frames.empty()) return run_compare_frames(args, thresholds, options);
  if (!args.heatmap.empty() && !options.metrics.wants("flip"))
    throw InputError("--heatmap " + args.heatmap + ": the heat map is LDR-FLIP's; add flip to --metrics " + args.metrics);
  const std::filesystem::path inputs[] = {args.reference, args.test, args.mask};
  for (const std::string& out : {args.json, args.heatmap, args.html})
    if (!out.empty()) prepare_output(out, inputs);
  const Image reference = read_image(args.reference);
  const Image test = read_image(args.test);
  const Comparison c = compare_files(reference, test, args.reference, args.test, options);
  nlohmann::json json = comparison_json(c, reference, test);
  // Where the images are, so `duorender report` can rebuild the pictures.
  json["files"] = {{"reference", std::filesystem::absolute(args.reference).string()},
                   {"test", std::filesystem::absolute(args.test).string()}};
  std::vector<std::string> failures;  // before any output: a misspelt key (exit 2) writes nothing
  for (const Threshold& t : thresholds)
    if (std::string failure = t.check(json); !failure.empty()) failures.push_back(std::move(failure));
  if (!args.json.empty()) write_text_atomically(args.json, json.dump(2) + "\n");
  if (!args.heatmap.empty()) write_bytes_atomically(args.heatmap, flip_heatmap_png(c));
  if (!args.html.empty()) write_text_atomically(args.html, html_report(comparison_page(c, json, reference, test)));
  std::cout << comparison_summary(c, reference, test);

  for (const std::string& failure : failures) std::cout << failure << "\n";
  return failures.empty() ? 0 : 1;
}

}  // namespace

Subcommand add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Measure how a test image differs from a reference");
  cmd->add_option("reference", args->reference, "Reference image (usually the ray tracer's EXR)")->required();
  cmd->add_option("test", args->test, "Test image (usually the rasterizer's EXR); plain RGB EXR/PNG/HDR work too")
      ->required();
  cmd->add_option("--json", args->json, "Write every metric as JSON to this file");
  cmd->add_option("--heatmap", args->heatmap, "Write the per-pixel LDR-FLIP map as a PNG (magma colour map, 0 to 1)");
  cmd->add_option("--html", args->html, "Write a self-contained HTML report: images, heat maps, overlays, tables");
  cmd->add_option("--mask", args->mask,
                  "Pixels to compare: auto (same-object when both have objectid), all, same-object, object=ID, "
                  "material=NAME, or a mask image (first channel > 0.5)")
      ->capture_default_str();
  cmd->add_option("--metrics", args->metrics,
                  "What to compute, comma-separated: beauty metrics (mae, mse, rmse, max_error, psnr, relmse, smape, "
                  "ssim, flip, hdrflip) and analyses (objectid, shadow, ao, reflection, noise); all = everything")
      ->capture_default_str();
  cmd->add_option("--ppd", args->ppd, "FLIP's pixels per degree of visual angle")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--frames", args->frames,
                  "all, N or A..B: REF and TEST are printf patterns (f_%04d.exr) of two sequences: each frame's "
                  "metrics, and temporal.instability and shadow.<light>.flip_rate over them (--heatmap: the "
                  "instability map)");
  cmd->add_option("--fail", args->fail,
                  "METRIC>VALUE or METRIC<VALUE on a compare.json key (beauty.flip>0.05, shadow.sun.acne_rate>0.01): "
                  "exit 1 when it holds (repeatable)");
  return {cmd, [args] { return run_compare(*args); }};
}

}  // namespace duo::app
