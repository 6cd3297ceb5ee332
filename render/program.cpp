#include "render/program.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <glad/gl.h>
#include <zlib.h>

#include "core/io/file.hpp"

namespace continuum::render {

namespace {

core::Result<GLuint> compile(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return core::Error{std::string("shader ") + name + " does not compile: " + log.c_str()};
  }
  return shader;
}

bool linked(GLuint program) {
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  return ok == GL_TRUE;
}

core::Result<GLuint> compileAndLink(const ProgramSource& source, bool retrievable) {
  auto vs = compile(GL_VERTEX_SHADER, source.vertex, source.name);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, source.fragment, source.name);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = glCreateProgram();
  if (retrievable) glProgramParameteri(program, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDetachShader(program, *vs);
  glDetachShader(program, *fs);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  if (!linked(program)) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return core::Error{std::string("shader program ") + source.name + " does not link: " + log.c_str()};
  }
  return program;
}

// ---- the cache ----------------------------------------------------------------------------------------------

// A cache file: magic, key, binary format, length and CRC-32 of the driver's bytes, the bytes. The CRC keeps
// a damaged file from reaching a driver that might not check its own blobs (Mesa does).
constexpr char kMagic[8] = {'C', 'N', 'T', 'M', 'P', 'R', 'G', '2'};
constexpr std::size_t kHeaderSize = sizeof kMagic + 8 + 4 + 4 + 4;

std::uint32_t crcOf(const char* bytes, std::size_t size) {
  return static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(bytes), static_cast<uInt>(size)));
}

bool binariesSupported() {
  if (GLAD_GL_ARB_get_program_binary == 0 || glProgramBinary == nullptr || glGetProgramBinary == nullptr ||
      glProgramParameteri == nullptr) {
    return false;
  }
  GLint formats = 0;
  glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
  return formats > 0;
}

/// FNV-1a, 64 bits, over each part followed by a zero byte.
std::uint64_t keyOf(std::initializer_list<std::string_view> parts) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::string_view part : parts) {
    for (const char c : part) h = (h ^ static_cast<std::uint8_t>(c)) * 0x100000001b3ull;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? s : "";
}

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}
void putU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
}
std::uint64_t getLittleEndian(const std::string& in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(in[at + i])) << (8 * i);
  return v;
}

/// The program from a cache file, or 0 when there is none, it is not for `key`, or the driver rejects it.
GLuint load(const std::string& path, std::uint64_t key) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return 0;
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (data.size() < kHeaderSize || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) return 0;
  if (getLittleEndian(data, 8, 8) != key) return 0;
  const auto format = static_cast<GLenum>(getLittleEndian(data, 16, 4));
  const std::uint64_t length = getLittleEndian(data, 20, 4);
  if (length != data.size() - kHeaderSize || length > 0x7fffffff) return 0;
  if (getLittleEndian(data, 24, 4) != crcOf(data.data() + kHeaderSize, length)) return 0;
  const GLuint program = glCreateProgram();
  glProgramBinary(program, format, data.data() + kHeaderSize, static_cast<GLsizei>(length));
  if (!linked(program)) {
    glDeleteProgram(program);
    while (glGetError() != GL_NO_ERROR) {
    }  // A refused binary may leave GL_INVALID_ENUM (a format this driver no longer offers) behind.
    return 0;
  }
  return program;
}

/// Keeps the kKeptPerProgram most recently used files of the program `name` in `dir` and deletes the rest:
/// every new driver version or shader change adds a file, and machines with two drivers (a GPU's for the
/// window, llvmpipe's offscreen) use two at once. Loading a file marks it used (its time is set to now).
constexpr std::size_t kKeptPerProgram = 4;

void prune(const std::string& dir, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string prefix = "program-" + name + "-";
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string file = it->path().filename().string();
    if (file.size() != prefix.size() + 16 + 4 || file.compare(0, prefix.size(), prefix) != 0 ||
        file.compare(file.size() - 4, 4, ".bin") != 0)
      continue;
    std::error_code timeError;
    const auto time = fs::last_write_time(it->path(), timeError);
    if (!timeError) files.emplace_back(time, it->path());
  }
  if (files.size() <= kKeptPerProgram) return;
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = kKeptPerProgram; i < files.size(); ++i) fs::remove(files[i].second, error);
}

/// Stores the binary of a linked program; failures only cost the next run its compile.
void store(GLuint program, const std::string& dir, const std::string& path, std::uint64_t key,
           const std::string& name) {
  GLint length = 0;
  glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0) return;
  std::string binary(static_cast<std::size_t>(length), '\0');
  GLenum format = 0;
  GLsizei written = 0;
  glGetProgramBinary(program, length, &written, &format, binary.data());
  if (written <= 0) return;
  binary.resize(static_cast<std::size_t>(written));
  std::string data(kMagic, sizeof kMagic);
  putU64(data, key);
  putU32(data, format);
  putU32(data, static_cast<std::uint32_t>(binary.size()));
  putU32(data, crcOf(binary.data(), binary.size()));
  data += binary;
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  if (core::writeFileAtomic(path, data)) prune(dir, name);
}

}  // namespace

core::Result<LinkedProgram> linkProgram(const ProgramSource& source, const std::string& cacheDir) {
  const bool caching = !cacheDir.empty() && binariesSupported();
  std::string path;
  std::uint64_t key = 0;
  if (caching) {
    key = keyOf({glString(GL_VENDOR), glString(GL_RENDERER), glString(GL_VERSION),
                 glString(GL_SHADING_LANGUAGE_VERSION), source.vertex, source.fragment});
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(key));
    path = cacheDir + "/program-" + source.name + "-" + hex + ".bin";
    if (const GLuint program = load(path, key); program != 0) {
      std::error_code ignored;  // Marks the file used, for prune().
      std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now(), ignored);
      return LinkedProgram{program, true};
    }
  }
  auto program = compileAndLink(source, caching);
  if (!program) return program.error();
  if (caching) store(*program, cacheDir, path, key, source.name);
  return LinkedProgram{*program, false};
}

std::string defaultProgramCacheDir() {
  if (const char* off = std::getenv("CONTINUUM_PROGRAM_CACHE"); off != nullptr && std::string_view(off) == "off")
    return {};
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && xdg[0] == '/')
    return std::string(xdg) + "/continuum";
  if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0')
    return std::string(home) + "/.cache/continuum";
  return {};
}

}  // namespace continuum::render
