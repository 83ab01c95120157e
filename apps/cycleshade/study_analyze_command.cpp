#include "study_analyze_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include <cs/io/atomic_write.h>
#include <cs/io/image_writers.h>
#include <cs/report/box_plot.h>
#include <cs/scene/values.h>
#include <cs/study/study_analysis.h>

namespace cs::app {
namespace {

struct AnalyzeOptions {
  std::vector<std::string> files;
  std::string report = "study-report.md", plot, size = "720x480";
};

void run_analyze(const AnalyzeOptions& o) {
  std::vector<std::filesystem::path> files;
  for (const auto& f : o.files) {
    if (std::filesystem::is_directory(f)) {  // a results directory: its CSV files, sorted
      std::vector<std::filesystem::path> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(f))
        if (e.path().extension() == ".csv") in_dir.push_back(e.path());
      if (in_dir.empty()) throw std::invalid_argument(f + ": no .csv results files in this directory");
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.emplace_back(f);
    }
  }
  const std::filesystem::path report = o.report;
  const std::filesystem::path plot =
      o.plot.empty() ? std::filesystem::path(report).replace_extension(".png") : std::filesystem::path(o.plot);
  for (const auto& f : files) io::ensure_not_same_file(report, f), io::ensure_not_same_file(plot, f);
  const auto [w, h] = scene::parse_size("--size", o.size);
  if (w < 320 || h < 240)
    throw std::invalid_argument(
        "--size: a box plot needs at least 320x240 pixels (width at least 320, height at least 240), got " + o.size);

  const study::StudyAnalysis a = study::analyse_study(study::read_study_results(files));
  const report::BoxPlotImage img = report::draw_box_plot(a, w, h);
  io::write_png(plot, img.width, img.height, img.rgb);
  // The report links the plot by its path relative to the report's directory.
  const auto relative = std::filesystem::proximate(plot, report.parent_path().empty() ? "." : report.parent_path());
  io::write_text_atomically(report, study::study_report(a, files, relative.string()), "report");
  std::cout << report.string() << "\n" << plot.string() << "\n";
}

}  // namespace

void add_study_analyze_command(CLI::App& parent) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "study-analyze",
      "The user study's statistics from cycleshade-study's results files: times, correct, incorrect and "
      "time-out shares, two-way and repeated-measures ANOVA, as a Markdown report with box plots");
  cmd->add_option("results", o->files, "Results files (PARTICIPANT.csv) or directories of them")->required();
  cmd->add_option("-o,--output", o->report, "The report (Markdown)")->capture_default_str();
  cmd->add_option("--plot", o->plot, "The box plots (PNG); default: the report's name with .png");
  cmd->add_option("--size", o->size, "Box plot size WIDTHxHEIGHT")->capture_default_str();
  cmd->callback([o] { run_analyze(*o); });
}

}  // namespace cs::app
