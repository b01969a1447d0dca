#pragma once
/// One child process started by the report (an elementtest or particles run), with its
/// standard output and error sent to a log file.
#include <sys/types.h>

#include <string>
#include <vector>

namespace geo::report {

class Subprocess {
 public:
  /// Starts argv[0] with `argv`; `env_extra` entries ("NAME=value") are added to (or replace
  /// those of) the current environment. Throws IoError when it cannot start.
  Subprocess(const std::vector<std::string>& argv, const std::vector<std::string>& env_extra,
             const std::string& log_file);
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  ~Subprocess();

  /// True once the child has exited; then exit_code() is its status (128 + signal when killed).
  bool poll();
  /// Blocks until the child exits.
  int wait();
  /// Waits at most `seconds`; a child still running then is terminated. True when it exited
  /// by itself (exit_code() is its status).
  bool wait_for(double seconds);
  /// Sends SIGTERM, then SIGKILL after `grace_s` seconds, and reaps the child.
  void terminate(double grace_s = 3.0);
  int exit_code() const { return exit_code_; }
  bool running() const { return !done_; }
  pid_t pid() const { return pid_; }

 private:
  void record(int status);
  pid_t pid_ = -1;
  bool done_ = false;
  int exit_code_ = -1;
};

/// Last `max_lines` lines of a text file ("" when unreadable).
std::string tail_lines(const std::string& path, std::size_t max_lines);

}  // namespace geo::report
