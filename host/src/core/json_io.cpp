#include "core/json_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {
/** Line and column (both from 1) of byte offset `byte` (1-based, as nlohmann reports). **/
void lineColumn(const std::string& text, std::size_t byte, std::size_t& line, std::size_t& col) {
  line = 1;
  col = 1;
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
}

std::string strippedParseMessage(const std::string& what) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
  // error while parsing object - unexpected '}'; expected string literal"
  std::string s = what;
  const auto colon = s.find(": ", s.find("parse error"));
  if (colon != std::string::npos) s = s.substr(colon + 2);
  if (s.rfind("syntax error while parsing ", 0) == 0) s = s.substr(27);
  return s;
}
}  // namespace

Json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text, nullptr, true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    std::size_t line = 0, col = 0;
    lineColumn(text, e.byte, line, col);
    std::ostringstream where;
    where << source << ':' << line << ':' << col;
    throw InputError("", {{where.str(), "syntax error: " + strippedParseMessage(e.what())}});
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e999"): nlohmann names the token but not where
    // it is, so look for it.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::string token =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = token.empty() ? std::string::npos : text.find(token);
    std::size_t line = 0, col = 0;
    lineColumn(text, at == std::string::npos ? 0 : at + 1, line, col);
    std::ostringstream where;
    where << source << ':' << line << ':' << col;
    throw InputError(
        "", {{where.str(), "number out of range: " +
                               (token.size() > 40 ? token.substr(0, 37) + "..." : token)}});
  }
}

std::string readTextFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError("", {{file.string(), "file not found"}});
  if (fs::is_directory(file, ec))
    throw InputError("", {{file.string(), "is a folder, expected a file"}});
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("", {{file.string(), std::string("cannot read: ") + std::strerror(errno)}});
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Json readJsonFile(const fs::path& file) {
  return parseJsonText(readTextFile(file), file.string());
}

void writeFileAtomic(const fs::path& file, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const fs::path tmp = dir / ("." + file.filename().string() + ".tmp." +
                              std::to_string(::getpid()) + "." + std::to_string(counter++));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot write " + file.string() + ": " + std::strerror(errno));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw RunError("cannot write " + file.string() + ": " + std::strerror(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw RunError("cannot write " + file.string() + ": " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw RunError("cannot write " + file.string() + ": " + std::strerror(err));
  }
}

std::string dumpJson(const Json& value) {
  return value.dump(2) + "\n";
}

}  // namespace polywear
