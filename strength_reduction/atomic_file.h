// Files written whole or not at all: the output of both solvers goes through this.
//
// write_file_atomically(path, write) opens path + ".tmp", lets `write` fill it, and renames it
// over `path`; a process killed at any instant leaves at `path` either what was there before or
// the whole new file, never a part (a rename is atomic; a killed process never tears a system
// call). Throws OutputError naming the path and the reason (strerror) when the file cannot be
// written or renamed; the temporary file is then removed.
//
// OutputError: a result that cannot be written (no space, no permission, an I/O error). Every
// program reports it in one line, "PROGRAM: cannot write PATH: REASON", and exits with
// kExitOutputError (docs/input_validation.md, Exit codes); what it wrote before stays whole.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace slope {

constexpr int kExitOutputError = 5;

struct OutputError : std::runtime_error {
  OutputError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason), path_(path) {}
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

// The reason of the last failed system call: strerror(errno), or "I/O error" without one.
inline std::string io_error_reason(int err = errno) {
  return err != 0 ? std::string(std::strerror(err)) : std::string("I/O error");
}

template <typename Write>
void write_file_atomically(const std::string& path, Write&& write, bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
    errno = 0;
    bool thrown = false;  // a writer that checks its stream (deal.II's) throws on the failure
    try {
      if (f) write(static_cast<std::ostream&>(f));
    } catch (const std::exception&) {
      thrown = true;
    }
    f.close();
    if (thrown || !f) {
      const std::string reason = io_error_reason();
      std::remove(tmp.c_str());
      throw OutputError(path, reason);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = io_error_reason();
    std::remove(tmp.c_str());
    throw OutputError(path, reason);
  }
}

}  // namespace slope
