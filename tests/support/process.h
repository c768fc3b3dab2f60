#pragma once
// Running programs from a test, one way for every test folder: the built
// `squashpose` with its streams captured (tests/cli), tools through the shell
// (node, blender, xdotool, script), and a child read line by line or killed
// part-way (the viewer under Xvfb, a bake interrupted on purpose).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace squashpose::test {

struct ProcessResult {
  int exitCode = -1;  ///< -1: ended by a signal, or could not be run
  std::string out, err;
};

/// `s` as one word for /bin/sh, whatever it contains.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The exit code in a wait status (std::system, waitpid), or -1 for a signal.
inline int exitCodeOf(int status) { return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

/// Runs `command` through the shell; its exit code (or -1).
inline int runShell(const std::string& command) { return exitCodeOf(std::system(command.c_str())); }

/// What `command` writes on stdout, trailing newlines and spaces removed.
inline std::string shellOutput(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

inline std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `program ARGS...` (in `cwd` when given) with stdin empty and stdout
/// and stderr captured. The captures go through files in the temporary
/// folder, outside `cwd`, so a test can check what else appeared there.
inline ProcessResult runProgram(const std::string& program, const std::vector<std::string>& args,
                                const std::optional<std::filesystem::path>& cwd = std::nullopt) {
  const std::string capture =
      (std::filesystem::temp_directory_path() / ("squashpose_test_capture_" + std::to_string(::getpid()))).string();
  // Appended piece by piece: GCC 12 misreports `"literal" + std::string` chains (-Wrestrict).
  std::string command;
  if (cwd) {
    command += "cd ";
    command += shellQuote(cwd->string());
    command += " && ";
  }
  command += shellQuote(program);
  for (const std::string& a : args) {
    command += ' ';
    command += shellQuote(a);
  }
  command += " > ";
  command += shellQuote(capture + ".out");
  command += " 2> ";
  command += shellQuote(capture + ".err");
  command += " < /dev/null";
  ProcessResult r;
  r.exitCode = runShell(command);
  r.out = fileText(capture + ".out");
  r.err = fileText(capture + ".err");
  std::filesystem::remove(capture + ".out");
  std::filesystem::remove(capture + ".err");
  return r;
}

/// A program started with fork/exec and left running: its stdout read as it
/// comes (or discarded), waited for or killed. A child still running when the
/// object goes is killed and reaped.
class ChildProcess {
 public:
  enum class Output { Pipe, Discard };

  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    kill();
    if (fd_ >= 0) close(fd_);
  }

  /// argv[0] is the program's path. stderr is discarded with Output::Discard
  /// and inherited otherwise.
  bool start(const std::vector<std::string>& argv, Output output = Output::Pipe) {
    int fds[2] = {-1, -1};
    if (output == Output::Pipe && pipe(fds) != 0) return false;
    pid_ = fork();
    if (pid_ == 0) {
      if (output == Output::Pipe) {
        dup2(fds[1], 1);
        close(fds[0]);
        close(fds[1]);
      } else {
        const int devnull = ::open("/dev/null", O_WRONLY);
        dup2(devnull, 1);
        dup2(devnull, 2);
      }
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    if (output == Output::Pipe) {
      close(fds[1]);
      fd_ = fds[0];
    }
    return pid_ > 0;
  }

  pid_t pid() const { return pid_; }

  /// Appends what arrives on the child's stdout within `timeoutMs`; false if
  /// nothing came (after a short pause when the child closed its output).
  bool readSome(int timeoutMs, std::string& into) {
    pollfd p{fd_, POLLIN, 0};
    if (fd_ < 0 || poll(&p, 1, timeoutMs) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) {
      usleep(10000);  // closed: nothing more will come
      return false;
    }
    into.append(buf, static_cast<std::size_t>(n));
    return true;
  }

  /// Waits up to `seconds` for the child to exit: its exit code, or -1 on
  /// timeout or when a signal ended it.
  int waitExit(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (pid_ > 0 && std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return exitCodeOf(status);
      }
      usleep(50000);
    }
    return -1;
  }

  /// Kills the child with SIGKILL and reaps it: true when the signal ended it
  /// (false when it had already exited, or none was running).
  bool kill() {
    if (pid_ <= 0) return false;
    ::kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFSIGNALED(status);
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace squashpose::test
