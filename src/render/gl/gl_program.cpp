#include "gl_program.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace cs::render::gl {
namespace {

struct Piece {
  std::string name;
  int first_line, lines;
};

// Finds the line number in the first line of a compile log: Mesa writes "0:LINE(COLUMN):
// error ...", NVIDIA "0(LINE) : error ...". Returns the line and where the message starts.
std::pair<int, std::size_t> log_line(const std::string& first) {
  std::size_t i = 0;
  while (i < first.size() && std::isdigit(static_cast<unsigned char>(first[i]))) ++i;
  if (i == 0 || i >= first.size() || (first[i] != ':' && first[i] != '(')) return {0, 0};
  const std::size_t start = ++i;
  while (i < first.size() && std::isdigit(static_cast<unsigned char>(first[i]))) ++i;
  if (i == start) return {0, 0};
  const int line = std::stoi(first.substr(start, i - start));
  const std::size_t colon = first.find(':', i);
  return {line, colon == std::string::npos ? i : colon + 1};
}

// The log's first line with the concatenated line number turned into piece and line.
std::string locate(const std::string& log, const std::vector<Piece>& pieces) {
  std::istringstream in(log);
  std::string first;
  std::getline(in, first);
  const auto [line, message] = log_line(first);
  for (const Piece& p : pieces)
    if (line >= p.first_line && line < p.first_line + p.lines)
      return p.name + " line " + std::to_string(line - p.first_line + 1) + ":" + first.substr(message);
  return first;
}

// The info log of a shader or program (glGetShaderiv/glGetShaderInfoLog or the Program pair).
template <class GetIv, class GetLog>
std::string info_log(GLuint id, GetIv get_iv, GetLog get_log) {
  GLint length = 0;
  get_iv(id, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  get_log(id, length, nullptr, log.data());
  return log;
}

}  // namespace

struct GlProgram::Stage {
  GLuint shader = 0;
  std::vector<Piece> pieces;
  ~Stage() {
    if (shader) glDeleteShader(shader);
  }
};

namespace {

// Compiles a stage without asking for its status (which would wait for the compiler).
std::unique_ptr<GlProgram::Stage> compile(GLenum stage, const std::vector<std::string>& names, const std::string& preamble) {
  std::string text = preamble;
  auto out = std::make_unique<GlProgram::Stage>();
  int line = 1 + static_cast<int>(std::count(preamble.begin(), preamble.end(), '\n'));
  for (const auto& n : names) {
    std::string src(shader_source(n));
    if (!src.empty() && src.back() != '\n') src += '\n';
    const int lines = static_cast<int>(std::count(src.begin(), src.end(), '\n'));
    out->pieces.push_back({n, line, lines});
    line += lines;
    text += src;
  }
  out->shader = glCreateShader(stage);
  const char* ptr = text.c_str();
  glShaderSource(out->shader, 1, &ptr, nullptr);
  glCompileShader(out->shader);
  return out;
}

// Throws the stage's compile error, if it has one.
void check_compiled(const GlProgram::Stage& stage, const std::string& program) {
  GLint ok = 0;
  glGetShaderiv(stage.shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
    throw std::runtime_error("shader compile error in " + program + ": " +
                             locate(info_log(stage.shader, glGetShaderiv, glGetShaderInfoLog), stage.pieces));
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const std::vector<std::string>& vertex_pieces,
                     const std::vector<std::string>& fragment_pieces, const std::string& defines)
    : GlProgram(name, vertex_pieces, fragment_pieces, defines, true) {}

std::unique_ptr<GlProgram> GlProgram::start(const std::string& name, const std::vector<std::string>& vertex_pieces,
                                            const std::vector<std::string>& fragment_pieces,
                                            const std::string& defines) {
  return std::unique_ptr<GlProgram>(new GlProgram(name, vertex_pieces, fragment_pieces, defines, false));
}

GlProgram::GlProgram(const std::string& name, const std::vector<std::string>& vertex_pieces,
                     const std::vector<std::string>& fragment_pieces, const std::string& defines, bool wait)
    : name_(name) {
  const std::string preamble = "#version 450 core\n" + defines;
  vertex_ = compile(GL_VERTEX_SHADER, vertex_pieces, preamble);
  fragment_ = compile(GL_FRAGMENT_SHADER, fragment_pieces, preamble);
  id_ = glCreateProgram();
  glAttachShader(id_, vertex_->shader);
  glAttachShader(id_, fragment_->shader);
  glLinkProgram(id_);
  if (wait) {
    try {
      check();
    } catch (...) {
      glDeleteProgram(id_);  // a throwing constructor runs no destructor
      throw;
    }
  }
}

bool GlProgram::finished() const {
  if (!vertex_ || !epoxy_has_gl_extension("GL_KHR_parallel_shader_compile")) return true;
  GLint done = GL_TRUE;
  glGetProgramiv(id_, GL_COMPLETION_STATUS_KHR, &done);
  return done == GL_TRUE;
}

void GlProgram::check() {
  if (!vertex_) return;
  check_compiled(*vertex_, name_);
  check_compiled(*fragment_, name_);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(id_, glGetProgramiv, glGetProgramInfoLog);
    throw std::runtime_error("shader link error in " + name_ + ": " + log.substr(0, log.find('\n')));
  }
  // Linked: the shaders are no longer needed (deleted once the program is, as it holds them).
  vertex_.reset();
  fragment_.reset();
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

int GlProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

long GlProgram::block_offset(const char* name) const {
  const GLuint index = glGetProgramResourceIndex(id_, GL_UNIFORM, name);
  if (index == GL_INVALID_INDEX) return -1;
  const GLenum property = GL_OFFSET;
  GLint offset = -1;
  glGetProgramResourceiv(id_, GL_UNIFORM, index, 1, &property, 1, nullptr, &offset);
  return offset;
}

}  // namespace cs::render::gl

namespace cs::render::gl {

long GlProgram::stored_bytes() const {
  GLint length = 0;
  glGetProgramiv(id_, GL_PROGRAM_BINARY_LENGTH, &length);
  return length;
}

}  // namespace cs::render::gl
