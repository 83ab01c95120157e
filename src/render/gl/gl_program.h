#pragma once
// A linked GLSL program from embedded shader pieces. Needs a current context.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "../glsl/shader_sources.h"

namespace cs::render::gl {

class GlProgram {
 public:
  // Each stage is the concatenation of the named pieces after a common preamble
  // (#version 450 and `defines`). Throws std::runtime_error naming the failing piece and
  // its line on a compile error, or the program on a link error.
  GlProgram(const std::string& name, const std::vector<std::string>& vertex_pieces,
            const std::vector<std::string>& fragment_pieces, const std::string& defines);
  // The same program, compiled and linked without waiting for the driver: where it compiles
  // in parallel (GL_KHR_parallel_shader_compile) finished() says when it is done, and
  // check() (which waits) throws what the constructor would have thrown.
  [[nodiscard]] static std::unique_ptr<GlProgram> start(const std::string& name,
                                                        const std::vector<std::string>& vertex_pieces,
                                                        const std::vector<std::string>& fragment_pieces,
                                                        const std::string& defines);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  [[nodiscard]] unsigned id() const { return id_; }
  [[nodiscard]] int uniform(const char* name) const;
  // The byte offset of uniform block member `name` ("P.g_c.width") as the driver laid it
  // out, or -1 where the program has no such active uniform.
  [[nodiscard]] long block_offset(const char* name) const;
  // The size of the program as the driver would store it (GL_PROGRAM_BINARY_LENGTH; Mesa's
  // is its optimised shaders): 0 where the driver stores none.
  [[nodiscard]] long stored_bytes() const;
  // Whether the driver has finished compiling and linking (always true once checked, and
  // where the driver compiles before returning). Does not wait.
  [[nodiscard]] bool finished() const;
  // Waits for the compile and link and throws std::runtime_error on an error in either
  // (naming the piece and its line); a no-op once checked.
  void check();

  struct Stage;  // a stage's shader and its pieces' lines, until checked (gl_program.cpp)

 private:
  GlProgram(const std::string& name, const std::vector<std::string>& vertex_pieces,
            const std::vector<std::string>& fragment_pieces, const std::string& defines, bool wait);
  unsigned id_ = 0;
  std::string name_;
  std::unique_ptr<Stage> vertex_, fragment_;
};

}  // namespace cs::render::gl
