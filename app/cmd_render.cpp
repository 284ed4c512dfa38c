// `crater render`: frames of runs -> videos / stills, off-screen. One output renders in
// this process (llvmpipe uses both cores); several render in child processes, --jobs at a
// time with one llvmpipe thread each, under one progress line and a summary.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "analysis/run_directory.hpp"
#include "app/command.hpp"
#include "app/render_arguments.hpp"
#include "io/snapshot_source.hpp"
#include "render/render_job.hpp"
#include "sim/scene.hpp"

namespace crater {

namespace {

using Clock = std::chrono::steady_clock;

struct JobState {
  pid_t pid = -1;
  int fd = -1;
  std::size_t done = 0, total = 0;
  std::string buffer, error;
  int status = -1;  // exit code once finished
  double seconds = 0;
  Clock::time_point start;
};

void print_summary(const RenderCommand& command, const std::vector<JobState>& states) {
  std::printf("%-28s %-8s %8s %8s  %s\n", "render", "status", "frames", "seconds", "output");
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto& s = states[k];
    std::printf("%-28s %-8s %8zu %8.1f  %s\n", command.jobs[k].label.c_str(), s.status == 0 ? "ok" : "FAILED",
                s.done, s.seconds, s.status == 0 ? command.jobs[k].output.c_str() : s.error.c_str());
  }
}

// Runs one job here; errors propagate (main maps them to exit 2 / 1).
int run_here(const RenderCommand& command) {
  const RenderJob& job = command.jobs[0];
  const bool tty = isatty(STDERR_FILENO);
  const auto start = Clock::now();
  auto source = open_snapshots(job.input, command.local_dump);
  std::size_t shown = 0;
  const std::size_t frames = run_render_job(*source, job, [&](std::size_t done, std::size_t total) {
    if (tty) {
      std::fprintf(stderr, "\rrender %s: frame %zu/%zu", job.label.c_str(), done, total);
    } else if (done * 10 / total != shown || done == total) {
      shown = done * 10 / total;
      std::fprintf(stderr, "render %s: frame %zu/%zu\n", job.label.c_str(), done, total);
    }
  });
  if (tty) std::fprintf(stderr, "\n");
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("%s: %zu frame%s in %.1f s (%.0f ms/frame) -> %s\n", job.label.c_str(), frames, frames == 1 ? "" : "s",
              seconds, 1e3 * seconds / static_cast<double>(frames), job.output.c_str());
  return kExitOk;
}

// The child side: render one job, report "P done total" lines and "E message" on failure.
[[noreturn]] void child_main(const RenderCommand& command, std::size_t k, int fd) {
  setenv("LP_NUM_THREADS", "1", 1);  // one rasteriser thread per child: --jobs children fill the cores
  int code = kExitOk;
  try {
    auto source = open_snapshots(command.jobs[k].input, command.local_dump);
    run_render_job(*source, command.jobs[k], [&](std::size_t done, std::size_t total) {
      dprintf(fd, "P %zu %zu\n", done, total);
    });
  } catch (const InputError& e) {
    dprintf(fd, "E %s\n", e.what());
    code = kExitBadInput;
  } catch (const std::exception& e) {
    dprintf(fd, "E %s\n", e.what());
    code = kExitRunFailed;
  }
  ::close(fd);
  std::fflush(nullptr);
  _exit(code);
}

void read_reports(JobState& s) {
  char chunk[512];
  const ssize_t n = ::read(s.fd, chunk, sizeof chunk);
  if (n <= 0) {
    ::close(s.fd);
    s.fd = -1;
    return;
  }
  s.buffer.append(chunk, static_cast<std::size_t>(n));
  std::size_t eol;
  while ((eol = s.buffer.find('\n')) != std::string::npos) {
    const std::string line = s.buffer.substr(0, eol);
    s.buffer.erase(0, eol + 1);
    if (line.rfind("P ", 0) == 0) std::sscanf(line.c_str() + 2, "%zu %zu", &s.done, &s.total);
    else if (line.rfind("E ", 0) == 0) s.error = line.substr(2);
  }
}

void show_progress(const RenderCommand& command, const std::vector<JobState>& states, bool tty) {
  if (!tty) return;
  std::size_t finished = 0, running = 0;
  std::string parts;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto& s = states[k];
    if (s.status >= 0) ++finished;
    else if (s.pid > 0) {
      ++running;
      char part[96];
      std::snprintf(part, sizeof part, "  %s %zu/%zu", command.jobs[k].label.c_str(), s.done, s.total);
      parts += part;
    }
  }
  std::fprintf(stderr, "\r\033[Krender: %zu/%zu done, %zu running%s", finished, states.size(), running, parts.c_str());
}

int run_in_children(const RenderCommand& command) {
  const bool tty = isatty(STDERR_FILENO);
  std::vector<JobState> states(command.jobs.size());
  std::size_t next = 0, running = 0;
  std::fflush(nullptr);
  while (next < states.size() || running > 0) {
    while (next < states.size() && running < static_cast<std::size_t>(command.parallel)) {
      int fds[2];
      if (pipe(fds) != 0) throw std::runtime_error("render: pipe failed");
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("render: fork failed");
      if (pid == 0) {
        ::close(fds[0]);
        child_main(command, next, fds[1]);
      }
      ::close(fds[1]);
      states[next].pid = pid;
      states[next].fd = fds[0];
      states[next].start = Clock::now();
      ++next;
      ++running;
    }
    std::vector<pollfd> polls;
    std::vector<std::size_t> owners;
    for (std::size_t k = 0; k < states.size(); ++k)
      if (states[k].fd >= 0) {
        polls.push_back({states[k].fd, POLLIN, 0});
        owners.push_back(k);
      }
    if (!polls.empty()) poll(polls.data(), polls.size(), 500);
    for (std::size_t p = 0; p < polls.size(); ++p)
      if (polls[p].revents & (POLLIN | POLLHUP | POLLERR)) read_reports(states[owners[p]]);
    for (std::size_t k = 0; k < states.size(); ++k) {
      auto& s = states[k];
      if (s.pid <= 0 || s.status >= 0 || s.fd >= 0) continue;
      int status = 0;
      if (waitpid(s.pid, &status, 0) != s.pid) continue;
      s.status = WIFEXITED(status) ? WEXITSTATUS(status) : kExitRunFailed;
      if (s.status != 0 && s.error.empty())
        s.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : "failed";
      s.seconds = std::chrono::duration<double>(Clock::now() - s.start).count();
      --running;
      if (!tty)
        std::fprintf(stderr, "render %s: %s\n", command.jobs[k].label.c_str(),
                     s.status == 0 ? "done" : s.error.c_str());
    }
    show_progress(command, states, tty);
  }
  if (tty) std::fprintf(stderr, "\n");
  print_summary(command, states);
  for (const auto& s : states)
    if (s.status != 0) return kExitRunFailed;
  return kExitOk;
}

}  // namespace

// A run that stopped early (its FAILED: a guard, a failed output, Ctrl-C) renders fine up
// to where it stopped; say so, lest its video be taken for the whole impact.
void note_stopped_runs(const RenderCommand& command) {
  namespace fs = std::filesystem;
  std::set<std::string> seen;
  for (const auto& job : command.jobs) {
    fs::path dir(job.input);
    if (!fs::is_directory(dir)) dir = dir.parent_path();
    if (!seen.insert(dir.string()).second) continue;
    if (const std::string why = analysis::stop_reason(dir.string()); !why.empty())
      std::fprintf(stderr, "crater render: note: %s stopped early (FAILED: %s); its frames end there\n",
                   dir.string().c_str(), why.c_str());
  }
}

int cmd_render(const std::vector<std::string>& args) {
  const RenderCommand command = parse_render_arguments(args);  // InputError -> exit 2, before any work
  note_stopped_runs(command);
  if (command.jobs.size() == 1) return run_here(command);
  return run_in_children(command);
}

}  // namespace crater
