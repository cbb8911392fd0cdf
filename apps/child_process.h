#pragma once
/// \file
/// A child process (`coral demo --mqtt` starts one `coral robot` per robot): this binary, or a
/// program of the user's (`--robot-command`, e.g. the arm64 coral-robot under qemu); its stdin is
/// a pipe the parent holds (closing it asks the child to leave), its stdout lines go to a
/// callback on a reader thread, its stderr is the parent's.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"

namespace coral::apps {

class ChildProcess {
 public:
  /// Runs `program` (its path or a name on PATH, then its own leading arguments; empty: this
  /// binary, /proc/self/exe) with `args`; `on_line` gets each line it prints and `on_end` is
  /// called once its stdout closes (it left, died, or could not be run: then its stderr says so).
  ChildProcess(const std::vector<std::string>& program, const std::vector<std::string>& args,
               std::function<void(const std::string&)> on_line, std::function<void()> on_end = {})
      : on_line_(std::move(on_line)), on_end_(std::move(on_end)) {
    int in[2], out[2];
    core::require(::pipe2(in, O_CLOEXEC) == 0 && ::pipe2(out, O_CLOEXEC) == 0,
                  "cannot create pipes for a child process");
    pid_ = ::fork();
    core::require(pid_ >= 0, "cannot fork a child process");
    if (pid_ == 0) {
      ::dup2(in[0], 0);
      ::dup2(out[1], 1);
      std::vector<char*> argv;
      std::string self = "/proc/self/exe";
      if (program.empty()) argv.push_back(self.data());
      for (const auto& a : program) argv.push_back(const_cast<char*>(a.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execvp(argv[0], argv.data());
      std::fprintf(stderr, "coral: cannot run %s: %s\n", argv[0], std::strerror(errno));
      ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    stdin_ = in[1];
    reader_ = std::thread([this, fd = out[0]] {
      std::FILE* f = ::fdopen(fd, "r");
      char* line = nullptr;
      size_t size = 0;
      ssize_t n;
      while ((n = ::getline(&line, &size, f)) > 0) {
        std::string text(line, static_cast<size_t>(n));
        if (!text.empty() && text.back() == '\n') text.pop_back();
        if (on_line_) on_line_(text);
      }
      std::free(line);
      std::fclose(f);
      if (on_end_) on_end_();
    });
  }
  /// Closes its stdin and waits up to 10 s for it to leave, then kills it.
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Kills it at once (SIGKILL), as a host that loses power would; stop() then reaps it.
  void kill() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
  }
  /// Asks it to leave (stdin closed) and waits; returns its exit status (-1 if it was killed).
  int stop() {
    if (stdin_ >= 0) {
      ::close(stdin_);
      stdin_ = -1;
    }
    if (pid_ > 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      int status = 0;
      pid_t done;
      while ((done = ::waitpid(pid_, &status, WNOHANG)) == 0 &&
             std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(
            std::chrono::milliseconds(10));  // Polling the exit, with a deadline.
      if (done == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
      }
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      pid_ = -1;
    }
    if (reader_.joinable()) reader_.join();
    return status_;
  }

 private:
  std::function<void(const std::string&)> on_line_;
  std::function<void()> on_end_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  int status_ = -1;
  std::thread reader_;
};

}  // namespace coral::apps
