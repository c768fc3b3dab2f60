#pragma once
// Reading a FIFO the way a pipe's reader does, for tests of outputs written
// into one, without hanging when the output never arrives (a FIFO renamed
// over is gone to its writer): the FIFO is opened read-write, which never
// waits for a writer, and read until `bytes` came or `seconds` passed.
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <filesystem>
#include <future>
#include <string>

namespace squashpose::test {

inline std::future<std::string> readFifo(const std::filesystem::path& fifo, std::size_t bytes, int seconds = 10) {
  const int fd = ::open(fifo.c_str(), O_RDWR | O_CLOEXEC);
  return std::async(std::launch::async, [fd, bytes, seconds] {
    std::string out;
    if (fd < 0) return out;
    char buffer[65536];
    pollfd p{fd, POLLIN, 0};
    while (out.size() < bytes && ::poll(&p, 1, seconds * 1000) > 0) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n <= 0) break;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
    return out;
  });
}

}  // namespace squashpose::test
