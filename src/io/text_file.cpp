#include "cs/io/text_file.h"

#include <algorithm>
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

std::string last_line(const std::filesystem::path& file, std::size_t window) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - static_cast<std::streamoff>(window)));
  std::string tail(window, '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  tail.resize(static_cast<std::size_t>(in.gcount()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' ' || tail.back() == '\t'))
    tail.pop_back();
  return tail.substr(tail.find_last_of('\n') + 1);  // npos + 1 == 0: the whole tail
}

}  // namespace cs::io
