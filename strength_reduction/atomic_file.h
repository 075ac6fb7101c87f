// Files written whole or not at all: the output of both solvers goes through this.
//
// write_file_atomically(path, write) opens path + ".tmp", lets `write` fill it, and renames it
// over `path`; a process killed at any instant leaves at `path` either what was there before or
// the whole new file, never a part (a rename is atomic; a killed process never tears a system
// call). Throws std::runtime_error naming the path when the file cannot be written or renamed;
// the temporary file is then removed.
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace slope {

template <typename Write>
void write_file_atomically(const std::string& path, Write&& write, bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
    if (f) write(static_cast<std::ostream&>(f));
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": cannot write");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp);
  }
}

}  // namespace slope
