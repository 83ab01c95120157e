#pragma once
// The study report's box plots as an image: per shading condition a group of boxes, one
// per imperfection, of the correct answers' times, on a time axis with labelled seconds.
#include <vector>

#include <cs/study/study_analysis.h>

namespace cs::report {

struct BoxPlotImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // row 0 at the top
};

// width >= 320, height >= 240. The axis runs from 0 to the longest time, rounded up.
[[nodiscard]] BoxPlotImage draw_box_plot(const study::StudyAnalysis& a, int width, int height);

}  // namespace cs::report
