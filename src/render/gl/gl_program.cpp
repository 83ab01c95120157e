#include "gl_program.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace cs::render::gl {
namespace {

struct Piece {
  std::string name;
  int first_line, lines;
};

// Turns "0(123) : error ..." (Mesa) or "0(123) : error" (NVIDIA) into the piece and its line.
std::string locate(const std::string& log, const std::vector<Piece>& pieces) {
  std::istringstream in(log);
  std::string first;
  std::getline(in, first);
  const auto open = first.find('('), close = first.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return first;
  int line = 0;
  try {
    line = std::stoi(first.substr(open + 1, close - open - 1));
  } catch (...) {
    return first;
  }
  for (const Piece& p : pieces)
    if (line >= p.first_line && line < p.first_line + p.lines)
      return p.name + " line " + std::to_string(line - p.first_line + 1) + first.substr(close + 1);
  return first;
}

GLuint compile(GLenum stage, const std::string& program, const std::vector<std::string>& names,
               const std::string& preamble) {
  std::string text = preamble;
  std::vector<Piece> pieces;
  int line = 1 + static_cast<int>(std::count(preamble.begin(), preamble.end(), '\n'));
  for (const auto& n : names) {
    std::string src(shader_source(n));
    if (!src.empty() && src.back() != '\n') src += '\n';
    const int lines = static_cast<int>(std::count(src.begin(), src.end(), '\n'));
    pieces.push_back({n, line, lines});
    line += lines;
    text += src;
  }
  const GLuint s = glCreateShader(stage);
  const char* ptr = text.c_str();
  glShaderSource(s, 1, &ptr, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(s, length, nullptr, log.data());
    glDeleteShader(s);
    throw std::runtime_error("shader compile error in " + program + ": " + locate(log, pieces));
  }
  return s;
}

}  // namespace

GlProgram::GlProgram(const std::string& name, const std::vector<std::string>& vertex_pieces,
                     const std::vector<std::string>& fragment_pieces, const std::string& defines) {
  const std::string preamble = "#version 450 core\n" + defines;
  const GLuint vs = compile(GL_VERTEX_SHADER, name, vertex_pieces, preamble);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, name, fragment_pieces, preamble);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(id_, length, nullptr, log.data());
    glDeleteProgram(id_);
    throw std::runtime_error("shader link error in " + name + ": " + log.substr(0, log.find('\n')));
  }
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

int GlProgram::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace cs::render::gl
