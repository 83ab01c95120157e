#include "cs/io/bench_report.h"

#include <nlohmann/json.hpp>

#include "cs/io/atomic_write.h"

namespace cs::io {

// Flat objects, one a record: readers (scripts/bench-report, tests) take them field by field.
std::string bench_json(const std::vector<BenchRecord>& records) {
  nlohmann::json list = nlohmann::json::array();
  for (const BenchRecord& r : records)
    list.push_back({{"scenario", r.scenario},
                    {"mode", r.mode},
                    {"eval", r.eval},
                    {"aa", r.aa},
                    {"backend", r.backend},
                    {"renderer", r.renderer},
                    {"width", r.width},
                    {"height", r.height},
                    {"triangles", r.triangles},
                    {"frames", r.frames},
                    {"ms_per_frame", r.ms_per_frame},
                    {"fps", r.fps},
                    {"mpixel_per_s", r.mpixel_per_s},
                    {"mtriangle_per_s", r.mtriangle_per_s},
                    {"peak_rss_mb", r.peak_rss_mb},
                    {"ms_min", r.ms_min},
                    {"ms_median", r.ms_median},
                    {"ms_max", r.ms_max},
                    {"commit", r.commit},
                    {"date", r.date},
                    {"cpu", r.cpu},
                    {"threads", r.threads},
                    {"build_type", r.build_type},
                    {"embree_version", r.embree_version},
                    {"tbb_version", r.tbb_version},
                    {"command_line", r.command_line}});
  return list.dump(2) + "\n";
}

void write_bench_json(const std::filesystem::path& file, const std::vector<BenchRecord>& records) {
  write_text_atomically(file, bench_json(records), "benchmark results");
}

}  // namespace cs::io
