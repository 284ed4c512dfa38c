#include "render/mp4_concat.hpp"

#include "render/ffmpeg_video_writer.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace crater {

namespace {

// A line of ffmpeg's concat list: file 'PATH', a quote in PATH written '\''.
std::string list_line(const std::string& path) {
  std::string out = "file '";
  for (char c : path) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'\n";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ';';
  if (text.size() > 600) text = "..." + text.substr(text.size() - 600);
  return text.empty() ? "(no message)" : text;
}

}  // namespace

void concatenate_mp4(const std::vector<Mp4Part>& parts, const std::string& path) {
  namespace fs = std::filesystem;
  if (parts.empty()) throw std::invalid_argument("concatenate_mp4: no parts");
  const std::string part = unfinished_path(path), list = path + ".concat.txt", log = path + ".concat.log";
  {
    std::ofstream out(list, std::ios::trunc);
    out << "ffconcat version 1.0\n";
    char duration[64];
    for (const Mp4Part& p : parts) {
      std::snprintf(duration, sizeof duration, "duration %.17g\n", p.seconds);
      out << list_line(fs::absolute(p.path).string()) << duration;
    }
    if (!out.flush()) throw std::runtime_error("video " + path + ": cannot write " + list);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // its own process group, as the encoder's: a Ctrl-C reaches crater alone
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const char* argv[] = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "concat", "-safe", "0", "-i", list.c_str(),
                        "-c", "copy", "-movflags", "+faststart", "-f", "mp4", part.c_str(), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, &attributes, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  std::error_code ec;
  if (rc != 0) {
    fs::remove(list, ec);
    fs::remove(log, ec);
    throw std::runtime_error("video " + path + ": cannot run ffmpeg to join its segments (" + std::strerror(rc) +
                             "; is it installed? scripts/install-deps.sh)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  const std::string message = read_all(log);
  fs::remove(list, ec);
  fs::remove(log, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(part, ec);
    throw std::runtime_error("video " + path + ": ffmpeg could not join its " + std::to_string(parts.size()) +
                             " segments: " + message);
  }
  fs::rename(part, path, ec);
  if (ec) throw std::runtime_error("video " + path + ": cannot rename " + part + " to it: " + ec.message());
}

}  // namespace crater
