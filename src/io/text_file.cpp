#include "cs/io/text_file.h"

#include <fstream>
#include <sstream>

namespace cs::io {

std::string read_text_file(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw IoError(file, "cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cs::io
