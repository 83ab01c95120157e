// Every number an option of the table takes, through the loader and the render settings as the
// programs use them: NaN, the infinities and huge values are either accepted or refused in one
// line that starts with the option's flag, states the range it accepts (which of its bounds
// are accepted, exactly) and repeats the value given; and each stated bound behaves as stated
// (an inclusive bound is accepted, an exclusive one refused, a value just outside refused).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <regex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <cs/scene/option_table.h>
#include <cs/scene/reporter.h>
#include <cs/scene/scene_request.h>
#include <cs/scene/values.h>

namespace cs::scene {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The range a message states: its bounds (absent: unbounded on that side) and the values it
// accepts besides ("..., or 0 for none").
struct Bound {
  double value;
  bool inclusive;
};
struct StatedRange {
  std::optional<Bound> lo, hi;
  std::vector<double> also;
  bool contains(double v) const {
    for (double a : also)
      if (v == a) return true;
    if (!std::isfinite(v)) return false;
    if (lo && !(lo->inclusive ? lo->value <= v : lo->value < v)) return false;
    if (hi && !(hi->inclusive ? v <= hi->value : v < hi->value)) return false;
    return true;
  }
  bool operator==(const StatedRange& o) const {
    const auto same = [](const std::optional<Bound>& a, const std::optional<Bound>& b) {
      return a.has_value() == b.has_value() && (!a || (a->value == b->value && a->inclusive == b->inclusive));
    };
    return same(lo, o.lo) && same(hi, o.hi) && also == o.also;
  }
};

const std::string kNumber = R"((-?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?))";

// strtod, not std::stod: a subnormal such as 5e-324 (just below 0) is a number, not an error.
double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// The range in a message, in the forms the options use; nullopt where none is stated, or
// stated without saying whether its bounds are accepted ("between 0 and 90 degrees" alone).
std::optional<StatedRange> stated_range(const std::string& m) {
  StatedRange r;
  std::smatch x;
  static const std::regex between("between " + kNumber + " and " + kNumber + "((?: [a-z]+)*), (inclusive|exclusive)");
  static const std::regex two_ends("(at least|above) " + kNumber + " and (at most|below) " + kNumber + "\\b");
  static const std::regex from_to("(?:from )?" + kNumber + " to " + kNumber + "\\b");
  static const std::regex lower("(at least|above) " + kNumber + "\\b");
  static const std::regex upper("(at most|below) " + kNumber + "\\b");
  if (std::regex_search(m, x, between)) {
    const bool in = x[4] == "inclusive";
    r.lo = Bound{number(x[1]), in}, r.hi = Bound{number(x[2]), in};
  } else if (m.find("between") != std::string::npos) {
    return std::nullopt;  // a "between" that does not say whether its ends are accepted
  } else if (std::regex_search(m, x, two_ends)) {
    r.lo = Bound{number(x[2]), x[1] == "at least"}, r.hi = Bound{number(x[4]), x[3] == "at most"};
  } else if (std::regex_search(m, x, from_to)) {
    r.lo = Bound{number(x[1]), true}, r.hi = Bound{number(x[2]), true};
  } else if (std::regex_search(m, x, lower)) {
    r.lo = Bound{number(x[2]), x[1] == "at least"};
  } else if (std::regex_search(m, x, upper)) {
    r.hi = Bound{number(x[2]), x[1] == "at most"};
  } else if (m.find("0 or positive") != std::string::npos) {
    r.lo = Bound{0, true};
  } else if (m.find("a finite number") == std::string::npos) {
    return std::nullopt;
  }
  static const std::regex also(", or " + kNumber + " for ");
  for (auto it = std::sregex_iterator(m.begin(), m.end(), also); it != std::sregex_iterator(); ++it)
    r.also.push_back(number((*it)[1]));
  return r;
}

// The value after the message's last "got " (which must end the message), as written.
std::optional<std::string> got(const std::string& m) {
  const std::size_t at = m.rfind("got ");
  if (at == std::string::npos) return std::nullopt;
  std::string v = m.substr(at + 4);
  if (v.size() >= 2 && v.front() == '\'' && v.back() == '\'') v = v.substr(1, v.size() - 2);
  return v;
}

bool same_number(const std::string& written, double given) {
  char* end = nullptr;
  const double v = std::strtod(written.c_str(), &end);
  if (written.empty() || end != written.c_str() + written.size()) return false;
  return v == given || (std::isnan(v) && std::isnan(given));
}

class CancellingReporter : public Reporter {
 public:
  [[nodiscard]] bool cancelled() const override { return true; }
};

// Where an option's number is used, so that the load checks it: the built-in sphere for
// most; the flow options on a built-in field (its tracing cancelled once the checks have
// passed, so that a count at its upper bound costs nothing); the volume options on an
// analytic volume; --crease on a mesh file without normals.
struct Context {
  std::vector<std::pair<std::string, std::string>> args;
  bool cancel = false;  // a load cancelled after the checks counts as accepted
};

std::filesystem::path triangle_obj() {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "option_ranges_triangle.obj";
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  return file;
}

Context context_of(const Option& o) {
  if (o.flag == "--crease") return {{{"MODEL", triangle_obj().string()}}, true};
  // --random 0 with seeds of a rake (no seeds at all is an error of its own).
  if (o.flag == "--random") return {{{"--field", "abc"}, {"--max-steps", "2"}, {"--rake", "0,0,0:1,1,1:2"}}, true};
  if (o.group == Group::Flow) return {{{"--field", "abc"}, {"--max-steps", "2"}}, true};
  if (o.flag == "--volume-step")
    return {{{"--scene", "marschner-lobb"}, {"--volume-mode", "dvr"}, {"--volume-samples", "8"}}};
  if (o.flag == "--iso") return {{{"--scene", "marschner-lobb"}, {"--volume-samples", "8"}}};
  return {{{"--scene", "sphere"}, {"--size", "16x16"}}};
}

struct Outcome {
  bool parsed = true;  // false: set_from_text refused the text (not a number of the field's type)
  bool accepted = false;
  std::string message;
};

Outcome attempt(const Option& o, const std::string& text) {
  const Context c = context_of(o);
  SceneRequest r;
  for (const auto& [flag, value] : c.args) set_from_text(*find_option(flag), r, value);
  Outcome out;
  try {
    set_from_text(o, r, text);
  } catch (const std::invalid_argument& e) {
    return {false, false, e.what()};
  }
  CancellingReporter cancelling;
  try {
    const geom::Scene scene = load_scene(r, c.cancel ? static_cast<Reporter&>(cancelling) : silent());
    (void)render_settings(r, scene);
    out.accepted = true;
  } catch (const Cancelled&) {
    out.accepted = true;
  } catch (const std::invalid_argument& e) {
    out.message = e.what();
  }
  return out;
}

bool is_integer(const Option& o) {
  SceneRequest r;
  return std::visit(
      [](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        return std::is_integral_v<T> && !std::is_same_v<T, bool>;
      },
      o.field(r));
}

bool is_numeric(const Option& o) {
  SceneRequest r;
  return std::visit(
      [](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        return (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) || std::is_same_v<T, std::optional<double>>;
      },
      o.field(r));
}

// NaN is the unset value of these (the default times: FlowRequest), so a NaN given is taken as
// not given.
bool nan_is_unset(const Option& o) { return o.flag == "--t0" || o.flag == "--t1"; }

// The value as text that reads back exactly: "-5e-324", "1e+300", or a whole number.
std::string text_of(const Option& o, double v) {
  if (is_integer(o)) return std::to_string(static_cast<long long>(v));
  return exact_number(v);
}

// Checks one refusal of `text` (`value` as a number: nullopt for a text that does not parse);
// returns the range it states, if any.
std::optional<StatedRange> check_refusal(const Option& o, const std::string& text, const Outcome& out) {
  SCOPED_TRACE(o.flag + " " + text + ": " + out.message);
  EXPECT_EQ(out.message.find('\n'), std::string::npos) << "one line";
  EXPECT_EQ(out.message.rfind(o.flag + ": ", 0), 0u) << "starts with the flag";
  const auto written = got(out.message);
  if (!out.parsed) {  // the field's type refuses the text: it is repeated as given
    EXPECT_TRUE(written && *written == text) << "repeats the text given";
    return std::nullopt;
  }
  const double value = number(text);
  EXPECT_TRUE(written && same_number(*written, value)) << "ends with \"got " << text << "\"";
  const auto range = stated_range(out.message);
  EXPECT_TRUE(range) << "states the range it accepts, with its bounds' inclusion";
  if (range) {
    EXPECT_FALSE(range->contains(value)) << "refused although inside the range stated";
  }
  return range;
}

std::vector<std::string> extremes(const Option& o) {
  std::vector<std::string> texts{"nan", "inf", "-inf", "-1e300", "1e300"};
  if (is_integer(o)) {
    SceneRequest r;
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
            texts.push_back(std::to_string(std::numeric_limits<T>::min()));
            texts.push_back(std::to_string(std::numeric_limits<T>::max()));
            texts.push_back("-1");
            texts.push_back("0");
          }
        },
        o.field(r));
  }
  return texts;
}

void check_option(const Option& o) {
  SCOPED_TRACE(o.flag);
  std::vector<StatedRange> ranges;
  bool nan_accepted = false, inf_accepted = false;
  for (const std::string& text : extremes(o)) {
    const Outcome out = attempt(o, text);
    if (out.accepted) {
      if (text == "nan") nan_accepted = true;
      if (text == "inf" || text == "-inf") inf_accepted = true;
      continue;
    }
    if (const auto r = check_refusal(o, text, out); r && std::find(ranges.begin(), ranges.end(), *r) == ranges.end())
      ranges.push_back(*r);
  }
  if (ranges.empty()) return;  // no range stated: the option's number is not checked where it is used here
  EXPECT_FALSE(nan_accepted && !nan_is_unset(o)) << "NaN passes a check that states a range";
  EXPECT_FALSE(inf_accepted) << "an infinity passes a check that states a range";
  const double step = is_integer(o) ? 1 : 0;  // just outside: the next number (or whole number) out
  const auto outward = [&](double v, double to) { return step != 0 ? v + (to > v ? 1 : -1) : std::nextafter(v, to); };
  for (const StatedRange& r : ranges) {
    for (double a : r.also) {
      const Outcome out = attempt(o, text_of(o, a));
      EXPECT_TRUE(out.accepted) << text_of(o, a) << " is stated as accepted: " << out.message;
    }
    for (const auto& [bound, away] : {std::pair{r.lo, -kInf}, std::pair{r.hi, kInf}}) {
      if (!bound) continue;
      const std::string at = text_of(o, bound->value);
      const Outcome on = attempt(o, at);
      if (bound->inclusive) {
        EXPECT_TRUE(on.accepted) << at << " is stated as accepted (inclusive): " << on.message;
      } else {
        EXPECT_FALSE(on.accepted) << at << " is stated as refused (exclusive)";
        if (!on.accepted) check_refusal(o, at, on);
      }
      const double beyond = outward(bound->value, away);
      if (std::find(r.also.begin(), r.also.end(), beyond) != r.also.end()) continue;
      const std::string out_text = text_of(o, beyond);
      const Outcome out = attempt(o, out_text);
      EXPECT_FALSE(out.accepted) << out_text << " lies just outside the range stated";
      if (!out.accepted) check_refusal(o, out_text, out);
    }
  }
}

TEST(OptionRanges, TheParsingOfRangesIsStrict) {
  // Today's message for --study-tilt 0 before this test: a "between" that does not say its ends
  // are refused, and no value.
  EXPECT_FALSE(stated_range("--study-tilt: must be between 0 and 90 degrees"));
  EXPECT_FALSE(got("--study-tilt: must be between 0 and 90 degrees").has_value());
  const auto tilt = stated_range("--study-tilt: must be between 0 and 90 degrees, exclusive, got 0");
  ASSERT_TRUE(tilt);
  EXPECT_FALSE(tilt->contains(0));
  EXPECT_TRUE(tilt->contains(45));
  EXPECT_FALSE(tilt->contains(90));
  const auto g2 = stated_range("--g2-curvature: must be above 0 and at most 1000 percent, got 0");
  ASSERT_TRUE(g2);
  EXPECT_TRUE(g2->contains(1000));
  EXPECT_FALSE(g2->contains(0));
  const auto random = stated_range("--random: must be from 0 to 10000000 seeds, or -1 for the default, got -5");
  ASSERT_TRUE(random);
  EXPECT_TRUE(random->contains(-1));
  EXPECT_FALSE(random->contains(-2));
  EXPECT_FALSE(stated_range("--zoom: must be between 0.001 and 1000 (2: twice as large)"));
  EXPECT_FALSE(stated_range("--frames: must be positive"));
  ASSERT_TRUE(stated_range("--fov: field of view must be between 0.1 and 1e+12 degrees, inclusive, got 0"));
  EXPECT_EQ(stated_range("--fov: must be between 0.1 and 1e+12 degrees, inclusive, got 0")->hi->value, 1e12);
}

TEST(OptionRanges, EveryNumericOptionStatesWhatItAccepts) {
  int checked = 0;
  for (const Option& o : options()) {
    if (!is_numeric(o)) continue;
    check_option(o);
    ++checked;
  }
  EXPECT_GE(checked, 38);
}

}  // namespace
}  // namespace cs::scene
