#include "usage_error.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

namespace cs::app {

namespace {

// CLI11's message names the arguments it did not expect last one first ("cpu --backend" for
// "--backend cpu"); the parse keeps them in the order typed (a subcommand's with it).
std::string unexpected(const CLI::App& app, const std::string& message) {
  std::vector<std::string> args = app.remaining(true);
  if (args.empty()) {  // not kept: undo the message's reversal, word by word
    const std::size_t colon = message.find(": ");
    if (colon == std::string::npos) return message;
    std::istringstream words(message.substr(colon + 2));
    for (std::string w; words >> w;) args.push_back(w);
    std::reverse(args.begin(), args.end());
  }
  std::string out = args.size() > 1 ? "unexpected arguments:" : "unexpected argument:";
  for (const std::string& a : args) out += " " + a;
  return out + " (--help lists the options)";
}

}  // namespace

int report_parse_error(const CLI::App& app, const CLI::ParseError& e, const std::string& program) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
  const std::string message = dynamic_cast<const CLI::ExtrasError*>(&e) ? unexpected(app, e.what()) : e.what();
  std::fprintf(stderr, "%s: error: %s\n", program.c_str(), message.c_str());
  return 2;
}

}  // namespace cs::app
