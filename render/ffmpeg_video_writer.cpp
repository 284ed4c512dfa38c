#include "render/ffmpeg_video_writer.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace crater {

std::string unfinished_path(const std::string& path) {
  static std::atomic<unsigned> count{0};
  return path + "." + std::to_string(::getpid()) + "-" + std::to_string(count++) + ".part";
}

FfmpegVideoWriter::FfmpegVideoWriter(const std::string& path, int width, int height, int fps, const std::string& preset,
                                     int nice)
    : path_(path), part_path_(unfinished_path(path)), width_(width), height_(height) {
  if (width % 2 || height % 2 || width <= 0 || height <= 0)
    throw std::runtime_error("video " + path + ": frame size must be even, got " + std::to_string(width) + "x" +
                             std::to_string(height));
  std::signal(SIGPIPE, SIG_IGN);
  char stderr_template[] = "/tmp/crater-ffmpeg-XXXXXX";
  const int err_fd = mkstemp(stderr_template);
  if (err_fd < 0) throw std::runtime_error(std::string("video: cannot create a temporary file: ") + std::strerror(errno));
  stderr_path_ = stderr_template;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    ::close(err_fd);
    throw std::runtime_error(std::string("video: pipe: ") + std::strerror(errno));
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(err_fd);
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("video: fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // (a failure leaves the encoder at the caller's priority: slower, not wrong)
    if (nice > 0) (void)setpriority(PRIO_PROCESS, 0, getpriority(PRIO_PROCESS, 0) + nice);
    // Out of the terminal's process group: Ctrl-C reaches crater alone, which stops between
    // steps and closes this pipe, and ffmpeg then finishes the file with every frame sent.
    (void)setpgid(0, 0);
    dup2(fds[0], STDIN_FILENO);
    dup2(err_fd, STDERR_FILENO);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    // -nostdin is not used: stdin is the video. yuv420p and even sizes: what players accept.
    execlp("ffmpeg", "ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", size.c_str(), "-r", rate.c_str(), "-i", "-", "-an", "-c:v", "libx264", "-preset", preset.c_str(),
           "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", part_path_.c_str(),
           static_cast<char*>(nullptr));
    const char* msg = "crater: cannot run ffmpeg (is it installed? scripts/install-deps.sh)\n";
    if (::write(STDERR_FILENO, msg, std::strlen(msg)) < 0) {}
    _exit(127);
  }
  ::close(fds[0]);
  ::close(err_fd);
  stdin_fd_ = fds[1];
  pid_ = pid;
}

FfmpegVideoWriter::~FfmpegVideoWriter() {
  // Not closed: an exception is on its way (or the caller gave up), so the video is not
  // finished, and no file may pass for one that is.
  if (pid_ >= 0) {
    (void)end_input_and_wait();
    std::remove(part_path_.c_str());
  }
  if (!stderr_path_.empty()) std::remove(stderr_path_.c_str());
}

int FfmpegVideoWriter::end_input_and_wait() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
  pid_ = -1;
  return status;
}

std::string FfmpegVideoWriter::stderr_tail() const {
  std::ifstream in(stderr_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > 600) text = "..." + text.substr(text.size() - 600);
  for (char& c : text)
    if (c == '\n') c = ';';
  return text.empty() ? "(no message)" : text;
}

void FfmpegVideoWriter::write(const std::vector<std::uint8_t>& rgb) {
  if (stdin_fd_ < 0) throw std::runtime_error("video " + path_ + ": write after close");
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 3;
  if (rgb.size() != bytes) throw std::runtime_error("video " + path_ + ": frame has the wrong size");
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::write(stdin_fd_, rgb.data() + done, bytes - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      (void)end_input_and_wait();
      std::remove(part_path_.c_str());
      throw std::runtime_error("video " + path_ + ": ffmpeg stopped reading (" + std::strerror(e) + "): " + stderr_tail());
    }
    done += static_cast<std::size_t>(n);
  }
  ++frames_;
}

void FfmpegVideoWriter::close() {
  if (pid_ < 0) return;
  const int status = end_input_and_wait();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    std::remove(part_path_.c_str());
    throw std::runtime_error("video " + path_ + ": ffmpeg failed (" + how + "): " + stderr_tail());
  }
  // Only a finished file gets the name: a reader never sees a video still being written.
  if (std::rename(part_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("video " + path_ + ": cannot rename " + part_path_ + " to it: " + std::strerror(errno));
}

}  // namespace crater
