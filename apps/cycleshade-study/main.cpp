// cycleshade-study: the paper's user study (docs/study.md), runnable by anyone.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdio>
#include <exception>
#include <iostream>

#include "study_window.h"
#include "usage_error.h"

int main(int argc, char** argv) {
  CLI::App app("cycleshade-study: find the flaw on the sphere (the user study of Weiskopf & Hauser 2005, Sec. 8)");
  std::string config_file, script_file, size;
  bool windowed = false, print_config = false;
  cs::study::StudyWindowOptions o;
  std::string results = o.results_dir.string();
  app.add_option("--study", config_file, "The study file (JSON, docs/study.md); default: the paper's study");
  app.add_option("--results", results, "Directory of the results files, one PARTICIPANT.csv each")->capture_default_str();
  app.add_option("--participant", o.participant, "The participant's ID (else asked in the window)");
  app.add_option("--script", script_file, "Scripted mode: run the protocol from a file of timed events");
  // Not CLI::Range: it lets NaN through, and its "[0 - 100]" names no unit.
  const CLI::Validator pace_range(
      [](std::string& text) -> std::string {
        double v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || end != text.data() + text.size()) return "expected a number, got '" + text + "'";
        if (0 <= v && v <= 100) return {};
        return "must be between 0 and 100 real seconds a script second, inclusive (0: as fast as it goes), got " + text;
      },
      "0..100");
  app.add_option("--pace", o.pace, "Scripted mode: real seconds per script second (0: as fast as it goes)")
      ->check(pace_range);
  std::string shots;
  app.add_option("--shots", shots, "Scripted mode: where the script's shot events write PNGs");
  app.add_flag("--windowed", windowed, "A window instead of full screen");
  app.add_option("--size", size, "Window size WxH with --windowed (default 1280x960)");
  app.add_flag("--print-study", print_config, "Print the study file in effect (all keys) and exit");
  try {
    app.parse(argc, argv);
    o.config = config_file.empty() ? cs::study::paper_study() : cs::study::read_study_file(config_file);
    if (print_config) {
      std::cout << cs::study::study_to_json(o.config);
      return 0;
    }
    o.results_dir = results;
    if (!script_file.empty()) o.script = cs::study::read_event_script(script_file);
    o.fullscreen = !windowed;
    o.shots_dir = shots;
    if (!size.empty()) {
      int w = 0, h = 0;
      char x = 0, rest = 0;
      if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 64 || h < 64 || w > 16384 || h > 16384)
        throw std::invalid_argument("--size: expected WxH, width and height each from 64 to 16384 pixels, got '" + size +
                                    "'");
      o.width = w, o.height = h;
    }
    const int code = cs::study::run_study_window(o);
    if (code == 3) std::fprintf(stderr, "cycleshade-study: error: the script ended before the last trial\n");
    return code;
  } catch (const CLI::ParseError& e) {
    return cs::app::report_parse_error(app, e, "cycleshade-study");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cycleshade-study: error: %s\n", e.what());
    return 1;
  }
}
