#include "render/link_program.h"

namespace seedwood::editor {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  if (isProgram) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compileShader(GLenum stage, std::span<const char* const> chunks, const char* label, std::string* error) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, static_cast<GLsizei>(chunks.size()), chunks.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    if (error) {
      *error = std::string(label) + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
               " shader failed to compile:\n" + infoLog(shader, false);
    }
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

GLuint linkProgram(const char* label, std::span<const char* const> vertexChunks,
                   std::span<const char* const> fragmentChunks, std::string* error) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertexChunks, label, error);
  if (vs == 0) return 0;
  const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragmentChunks, label, error);
  if (fs == 0) {
    glDeleteShader(vs);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged for deletion; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    if (error) *error = std::string(label) + " program failed to link:\n" + infoLog(program, true);
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

}  // namespace seedwood::editor
