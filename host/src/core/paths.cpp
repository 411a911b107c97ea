#include "core/paths.h"

#include <unistd.h>

#include <cstdlib>

namespace polywear {
namespace fs = std::filesystem;

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::current_path();
  return exe.parent_path();
}

fs::path modelsDir() {
  std::error_code ec;
  if (const char* env = std::getenv("POLYWEAR_MODELS_DIR"); env && *env) return fs::path(env);
  const fs::path installed =
      executableDir().parent_path() / POLYWEAR_INSTALL_DATA_SUBDIR / "models";
  if (fs::is_directory(installed, ec)) return installed;
  return fs::path(POLYWEAR_SOURCE_MODELS_DIR);
}

std::vector<fs::path> pluginSearchPath(const std::vector<std::string>& extra) {
  std::vector<fs::path> dirs;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (p.empty() || !fs::is_directory(p, ec)) return;
    const fs::path canonical = fs::weakly_canonical(p, ec);
    for (const fs::path& d : dirs)
      if (d == canonical) return;
    dirs.push_back(canonical);
  };
  auto addList = [&](const std::string& list) {
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = list.find(':', start);
      add(fs::path(list.substr(start, end == std::string::npos ? std::string::npos : end - start)));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  };
  for (const std::string& e : extra) addList(e);
  if (const char* env = std::getenv("POLYWEAR_PLUGIN_PATH"); env && *env) addList(env);
  const fs::path exe_dir = executableDir();
  add(exe_dir / "plugins");
  add(exe_dir.parent_path() / POLYWEAR_INSTALL_PLUGIN_SUBDIR);
  return dirs;
}

}  // namespace polywear
