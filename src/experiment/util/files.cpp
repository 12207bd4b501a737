#include "experiment/util/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string_view>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace pg::experiment {
namespace fs = std::filesystem;

std::string readTextFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return {};
  const std::streamoff size = in.tellg();
  if (size <= 0) return {};
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(temporary.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw std::runtime_error(temporary.string() + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  fs::rename(temporary, file);
}

void replaceWithCopy(const fs::path& source, const fs::path& target) {
  const fs::path temporary = target.string() + ".tmp";
  fs::remove_all(temporary);
  fs::create_directories(temporary);
  if (fs::exists(source))
    fs::copy(source, temporary, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove_all(target);
  fs::rename(temporary, target);
}

void checkSettingsFile(const fs::path& file, const std::string& settings) {
  if (!fs::exists(file)) {
    writeFileAtomically(file, settings);
    return;
  }
  const std::string before = readTextFile(file);
  if (before != settings)
    throw std::runtime_error(file.parent_path().string() + " was started with other settings:\n" + before +
                             "now:\n" + settings + "Rerun with the same options, or use another --out folder.");
}

fs::path findInPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/bin:/bin";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const fs::path candidate = fs::path(std::string(rest.substr(0, colon))) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return {};
}

}  // namespace pg::experiment
